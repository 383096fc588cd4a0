// Validation of BODIES, EXTERNAL LOADS, TURBINES, ROD TYPES and RODS.
#include <map>

#include "cabledyn_core/deck/records.hpp"
#include "cabledyn_core/deck/validate_internal.hpp"

namespace cabledyn::deck::detail {
namespace {

template <class T>
void check_ids(Validation& v, const std::vector<T>& items, const char* object) {
  std::map<int, int> first_line;
  for (const T& item : items) {
    if (item.id < 1) v.error(item.line, std::string(object) + " id " + std::to_string(item.id) + " must be >= 1");
    const auto [it, fresh] = first_line.emplace(item.id, item.line);
    if (!fresh)
      v.error(item.line, std::string("duplicate ") + object + " id " + std::to_string(item.id) +
                             " (first defined on deck line " + std::to_string(it->second) + ")");
  }
}

void validate_bodies(Validation& v) {
  check_ids(v, v.deck.bodies, "BODY");
  for (const Body& body : v.deck.bodies) {
    const std::string label = "BODY " + std::to_string(body.id);
    check_coordinates(v, body.line, label, body.position);
    const std::pair<const char*, double> magnitudes[] = {
        {"Mass", body.mass}, {"Vol", body.volume}, {"C33", body.c33}, {"C44", body.c44}, {"C55", body.c55},
        {"CdA", body.cda}, {"Ixx", body.inertia[0]}, {"Iyy", body.inertia[1]}, {"Izz", body.inertia[2]}};
    for (const auto& [name, value] : magnitudes)
      if (std::fabs(value) > 1e15)
        v.error(body.line, label + " " + name + " " + num(value) + " must be at most 1e15 in magnitude");
    if (std::fabs(body.ca) > 1e3) v.error(body.line, label + " Ca " + num(body.ca) + " must be at most 1e3 in magnitude");
    for (std::size_t k = 0; k < 3; ++k)
      if (std::fabs(body.attitude_deg[k]) > 1e6)
        v.error(body.line, label + " attitude " + num(body.attitude_deg[k]) + " deg is beyond 1e6 in magnitude");
    if (std::fabs(body.center_of_gravity[0]) > 1e6 || std::fabs(body.center_of_gravity[1]) > 1e6 ||
        std::fabs(body.center_of_gravity[2]) > 1e6)
      v.error(body.line, label + " CG is beyond 1e6 m in magnitude");
    const bool non_negative = body.volume >= 0.0 && body.cda >= 0.0 && body.ca >= 0.0;
    switch (body.kind) {
      case BodyKind::kPoint3:
        if (!(body.mass > 0.0) || !non_negative)
          v.error(body.line, "Point3 " + label + " requires Mass > 0, and Vol, CdA, Ca >= 0");
        break;
      case BodyKind::kRigid6:
        if (!(body.mass > 0.0 && body.has_inertia && body.inertia[0] > 0.0 && body.inertia[1] > 0.0 &&
              body.inertia[2] > 0.0))
          v.error(body.line, "Rigid6 " + label + " requires Mass/Ixx/Iyy/Izz > 0" +
                                 std::string(body.has_inertia ? "" : " (a Rigid6 row needs the trailing Ixx Iyy Izz: 18 columns)"));
        if (!non_negative) v.error(body.line, "Rigid6 " + label + " requires Vol, CdA, Ca >= 0");
        break;
      case BodyKind::kCoupled:
      case BodyKind::kCoupledPinned:
      case BodyKind::kFixed:
        if (!(body.mass >= 0.0 && body.inertia[0] >= 0.0 && body.inertia[1] >= 0.0 && body.inertia[2] >= 0.0) ||
            !non_negative)
          v.error(body.line, std::string(body.kind == BodyKind::kFixed ? "Fixed " : "Coupled ") + label +
                                 " requires Mass, Ixx, Iyy, Izz, Vol, CdA, Ca >= 0");
        break;
    }
  }
}

void validate_external_loads(Validation& v) {
  int expected = 1;
  for (const ExternalLoad& load : v.deck.external_loads) {
    if (load.id != expected)
      v.error(load.line, "EXTERNAL LOADS IDs must run 1, 2, 3, ... in row order (this row has ID " +
                             std::to_string(load.id) + ", expected " + std::to_string(expected) + ")");
    ++expected;
    const Body* body = find_body(v.deck, load.body_id);
    if (!body && !v.dropped.body(load.body_id))
      v.error(load.line, "EXTERNAL LOADS references undefined BODY id " + std::to_string(load.body_id));
    if (body && body->kind == BodyKind::kPoint3)
      v.error(load.line, "EXTERNAL LOADS apply to Rigid6 bodies only (BODY " + std::to_string(body->id) + " is Point3)");
    for (std::size_t k = 0; k < 3; ++k) {
      if (load.linear_damping[k] < 0.0 || load.quadratic_damping[k] < 0.0) {
        v.error(load.line, "EXTERNAL LOADS Blin and Bquad must be non-negative");
        break;
      }
      if (std::fabs(load.force[k]) > 1e15 || load.linear_damping[k] > 1e15 || load.quadratic_damping[k] > 1e15) {
        v.error(load.line, "EXTERNAL LOADS values must be at most 1e15 in magnitude");
        break;
      }
    }
  }
}

void validate_turbines(Validation& v) {
  check_ids(v, v.deck.turbines, "TURBINE");
  for (const Turbine& turbine : v.deck.turbines) {
    check_coordinates(v, turbine.line, "TURBINE " + std::to_string(turbine.id), turbine.position);
    for (const double value : turbine.platform_init)
      if (std::fabs(value) > 1e6) {
        v.error(turbine.line, "TURBINE " + std::to_string(turbine.id) + " platform offset " + num(value) +
                                  " is beyond 1e6 in magnitude");
        break;
      }
  }
}

void validate_rods(Validation& v) {
  std::map<std::string, int> names;
  for (const RodType& type : v.deck.rod_types) {
    const std::string label = "ROD TYPES " + quoted(type.name);
    if (const auto [it, fresh] = names.emplace(to_upper(type.name), type.line); !fresh)
      v.error(type.line, "duplicate ROD TYPES name " + quoted(type.name) + " (first defined on deck line " +
                             std::to_string(it->second) + ")");
    if (!(type.diameter > 0.0 && type.diameter <= 1e3))
      v.error(type.line, label + " Diam " + num(type.diameter) + " must be > 0 and at most 1e3 m");
    if (!(type.mass_per_length > 0.0 && type.mass_per_length <= 1e15))
      v.error(type.line, label + " Mass " + num(type.mass_per_length) + " must be > 0");
    const std::pair<const char*, double> coefficients[] = {{"Cd", type.cd},         {"Ca", type.ca},
                                                           {"CdEnd", type.cd_end},  {"CaEnd", type.ca_end},
                                                           {"CdAx", type.cd_axial}, {"CaAx", type.ca_axial}};
    for (const auto& [name, value] : coefficients)
      if (!(value >= 0.0 && value <= 1e3))
        v.error(type.line, label + " " + name + " " + num(value) + " must be >= 0 and at most 1e3");
  }
  check_ids(v, v.deck.rods, "ROD");
  for (const Rod& rod : v.deck.rods) {
    const std::string label = "ROD " + std::to_string(rod.id);
    if (!find_rod_type(v.deck, rod.type_name) && !v.dropped.rod_type(to_upper(rod.type_name)))
      v.error(rod.line, label + " references undefined ROD TYPES name " + quoted(rod.type_name));
    if ((rod.kind == RodKind::kBody || rod.kind == RodKind::kBodyPinned) && !find_body(v.deck, rod.body_id) &&
        !v.dropped.body(rod.body_id))
      v.error(rod.line, label + " references undefined BODY id " + std::to_string(rod.body_id));
    check_coordinates(v, rod.line, label + " End A", rod.end_a);
    check_coordinates(v, rod.line, label + " End B", rod.end_b);
    if (rod.num_segs < 0 || rod.num_segs > 1000000)
      v.error(rod.line, label + " NumSegs " + std::to_string(rod.num_segs) +
                            " must be from 0 (a zero-length rod) to 1000000");
    if (rod.num_segs > 0 && rod.end_a == rod.end_b)
      v.error(rod.line, "ROD endpoints must define a positive length (" + label + ")");
  }
}

}  // namespace

void validate_objects(Validation& v) {
  validate_bodies(v);
  validate_external_loads(v);
  validate_turbines(v);
  validate_rods(v);
}

}  // namespace cabledyn::deck::detail
