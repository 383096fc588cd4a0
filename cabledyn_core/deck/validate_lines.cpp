// Validation of LINE TYPES, POINTS, LINES and their SECTIONS.
#include <map>

#include "cabledyn_core/deck/records.hpp"
#include "cabledyn_core/deck/validate_internal.hpp"

namespace cabledyn::deck::detail {
namespace {

std::string type_label(const LineType& type) { return "LINE TYPES " + quoted(type.name); }

// Checks the constitutive forms of EA and BA and the EI they need.
void check_constitutive(Validation& v, const LineType& type) {
  const std::string label = type_label(type);
  const bool two_part_ba = std::holds_alternative<TwoPartDamping>(type.ba);
  if (const auto* ve = std::get_if<ViscoelasticStiffness>(&type.ea)) {
    if (!(ve->dynamic_ea > ve->static_ea))
      v.error(type.line, "the viscoelastic dynamic stiffness Ed (EA = Es|Ed) must be finite and exceed the static "
                         "Es (" + label + ": Es " + num(ve->static_ea) + ", Ed " + num(ve->dynamic_ea) + ")");
  }
  if (const auto* ld = std::get_if<LoadDependentStiffness>(&type.ea)) {
    if (!(ld->alpha_mbl > 0.0 && ld->vbeta > 0.0))
      v.error(type.line, label + " EA = Es|alphaMBL|vbeta needs alphaMBL > 0 and vbeta > 0 (alphaMBL " +
                             num(ld->alpha_mbl) + ", vbeta " + num(ld->vbeta) + ")");
  }
  const bool viscoelastic = std::holds_alternative<ViscoelasticStiffness>(type.ea) ||
                            std::holds_alternative<LoadDependentStiffness>(type.ea);
  if (viscoelastic && type.ei != 0.0)
    v.error(type.line, label + " is viscoelastic and requires EI = 0 (EI " + num(type.ei) + ")");
  if (std::holds_alternative<LinearStiffness>(type.ea) && two_part_ba)
    v.error(type.line, "a LINE TYPES BA entry cannot have more bar-separated values than its EA entry (" + label +
                           ": EA " + quoted(type.ea_as_written) + ", BA " + quoted(type.ba_as_written) + ")");
  if (viscoelastic && two_part_ba && std::get<TwoPartDamping>(type.ba).dynamic_part < 0.0)
    v.error(type.line, label + " BA = Bs|Bd needs Bd >= 0 (BA " + quoted(type.ba_as_written) + ")");
  if (const auto* syrope = std::get_if<SyropeStiffness>(&type.ea)) {
    if (!(syrope->alpha > 0.0 && syrope->beta > 0.0))
      v.error(type.line, "Syrope alpha and beta must be positive (" + label + ": alpha " + num(syrope->alpha) +
                             ", beta " + num(syrope->beta) + ")");
    if (!two_part_ba) {
      v.error(type.line, "the Syrope BA column needs two parts BA_s|BA_d (" + label + ": BA " +
                             quoted(type.ba_as_written) + ")");
    } else {
      const TwoPartDamping& ba = std::get<TwoPartDamping>(type.ba);
      if (!(ba.static_part >= 0.0 && ba.dynamic_part >= 0.0 && ba.static_part + ba.dynamic_part > 0.0))
        v.error(type.line, "the Syrope BA parts BA_s|BA_d must be >= 0 with a positive sum (" + label + ": BA " +
                               quoted(type.ba_as_written) + ")");
    }
    if (type.ei != 0.0) v.error(type.line, label + " is a Syrope type and requires EI = 0 (EI " + num(type.ei) + ")");
  }
  if (type.ei < 0.0) v.error(type.line, label + " EI " + num(type.ei) + " must be finite and >= 0");
  if (type.section_columns) {
    const SectionColumns& c = *type.section_columns;
    const bool zero = c.shear_stiffness == 0.0 && c.torsional_stiffness == 0.0 &&
                      c.rotary_inertia_transverse == 0.0 && c.rotary_inertia_axial == 0.0;
    const bool positive = c.shear_stiffness > 0.0 && c.torsional_stiffness > 0.0 &&
                          c.rotary_inertia_transverse > 0.0 && c.rotary_inertia_axial > 0.0;
    if (!zero && !positive)
      v.error(type.line, label + " GAs GJ Irt Irn must be all 0 or all > 0 (" + num(c.shear_stiffness) + " " +
                             num(c.torsional_stiffness) + " " + num(c.rotary_inertia_transverse) + " " +
                             num(c.rotary_inertia_axial) + ")");
  }
}

void check_range(Validation& v, const LineType& type, const char* what, double value, double low, double high,
                 const char* rule) {
  if (value < low || value > high)
    v.error(type.line, type_label(type) + " " + what + " " + num(value) + " must be " + rule);
}

// The admissible ranges, checked on the line types a section uses.
void check_used_ranges(Validation& v, const LineType& type) {
  check_range(v, type, "Diam", type.diameter, 1e-6, 1e3, "at least 1e-6 m and at most 1e3 m");
  check_range(v, type, "MassDenInAir", type.mass_per_length, -1e6, 1e6, "at most 1e6 kg/m in magnitude");
  const auto ea = [&](double value) { check_range(v, type, "EA", value, 1e-3, 1e15, "at least 1e-3 N and at most 1e15 N"); };
  if (const auto* linear = std::get_if<LinearStiffness>(&type.ea)) ea(linear->ea);
  if (const auto* ve = std::get_if<ViscoelasticStiffness>(&type.ea)) {
    ea(ve->static_ea);
    ea(ve->dynamic_ea);
  }
  if (const auto* ld = std::get_if<LoadDependentStiffness>(&type.ea)) ea(ld->static_ea);
  check_range(v, type, "EI", type.ei, 0.0, 1e15, "at most 1e15 N m^2");
  const auto ba = [&](double value) { check_range(v, type, "BA", value, -1e15, 1e15, "at most 1e15 in magnitude"); };
  if (const auto* linear = std::get_if<LinearDamping>(&type.ba)) ba(linear->value);
  if (const auto* two = std::get_if<TwoPartDamping>(&type.ba)) {
    ba(two->static_part);
    ba(two->dynamic_part);
  }
  const double coefficients[] = {type.cd_normal, type.cd_tangential, type.ca_normal, type.ca_tangential};
  for (const double c : coefficients) check_range(v, type, "drag or added-mass coefficient", c, 0.0, 1e3, "at most 1e3");
}

}  // namespace

bool is_finite_ei_line(const Deck& deck, const Line& line) {
  if (line.sections.empty()) return false;
  for (const LineSection& section : line.sections) {
    const LineType* type = find_line_type(deck, section.type_name);
    if (!type || !(type->ei > 0.0)) return false;
  }
  return true;
}

bool has_finite_ei_section(const Deck& deck, const Line& line) {
  for (const LineSection& section : line.sections) {
    const LineType* type = find_line_type(deck, section.type_name);
    if (type && type->ei > 0.0) return true;
  }
  return false;
}

const Point* end_point(const Deck& deck, const LineEnd& end) {
  return end.kind == LineEnd::Kind::kPoint ? find_point(deck, end.id) : nullptr;
}

bool has_dynamic_points(const Deck& deck) {
  for (const Point& point : deck.points)
    if (point.kind == PointKind::kConnect || point.kind == PointKind::kFree || point.kind == PointKind::kBody ||
        point.kind == PointKind::kRodEnd)
      return true;
  for (const Line& line : deck.lines)
    if (line.end_a.kind == LineEnd::Kind::kRodEnd || line.end_b.kind == LineEnd::Kind::kRodEnd) return true;
  return false;
}

const char* point_kind_name(PointKind kind) {
  switch (kind) {
    case PointKind::kFixed: return "Fixed";
    case PointKind::kCoupled: return "Coupled";
    case PointKind::kConnect: return "Connect";
    case PointKind::kFree: return "Free";
    case PointKind::kBody: return "Body";
    case PointKind::kRodEnd: return "Rod end";
    case PointKind::kTurbine: return "Turbine";
  }
  return "?";
}

void check_coordinates(Validation& v, int line, const std::string& object, const Vec3& position) {
  static const char* axes[] = {"X", "Y", "Z"};
  for (std::size_t k = 0; k < 3; ++k)
    if (std::fabs(position[k]) > 1e6)
      v.error(line, object + " coordinate " + axes[k] + " " + num(position[k]) + " is beyond 1e6 m in magnitude");
}

void validate_line_types(Validation& v) {
  std::map<std::string, int> first_line;
  for (const LineType& type : v.deck.line_types) {
    const auto [it, inserted] = first_line.emplace(to_upper(type.name), type.line);
    if (!inserted)
      v.error(type.line, "duplicate LINE TYPES name " + quoted(type.name) + " (first defined on deck line " +
                             std::to_string(it->second) + ")");
    check_constitutive(v, type);
    if (v.used_line_types.count(to_upper(type.name))) check_used_ranges(v, type);
  }
}

void validate_points(Validation& v) {
  std::map<int, int> first_line;
  std::map<std::pair<int, int>, int> rod_end_points;  // (rod, end) -> point id
  std::map<int, int> body_attachments;
  for (const Point& point : v.deck.points) {
    const std::string label = "POINT " + std::to_string(point.id);
    if (point.id < 1) v.error(point.line, "POINT id " + std::to_string(point.id) + " must be >= 1");
    const auto [it, inserted] = first_line.emplace(point.id, point.line);
    if (!inserted)
      v.error(point.line, "duplicate POINT id " + std::to_string(point.id) + " (first defined on deck line " +
                              std::to_string(it->second) + ")");
    check_coordinates(v, point.line, label, point.position);
    const std::pair<const char*, double> loads[] = {
        {"Mass", point.mass}, {"Vol", point.volume}, {"CdA", point.cda}, {"Ca", point.ca}};
    for (const auto& [name, value] : loads) {
      const double limit = std::string(name) == "Ca" ? 1e3 : 1e15;
      if (std::fabs(value) > limit)
        v.error(point.line, label + " " + name + " " + num(value) + " must be at most " + num(limit) + " in magnitude");
    }
    const bool free = point.kind == PointKind::kConnect || point.kind == PointKind::kFree;
    if (free) {
      for (const auto& [name, value] : loads)
        if (value < 0.0) v.error(point.line, label + " " + name + " " + num(value) + " must be >= 0");
    } else if (point.mass != 0.0 || point.volume != 0.0 || point.cda != 0.0 || point.ca != 0.0) {
      v.error(point.line, label + " of type " + point.type_as_written +
                              " must have zero Mass, Vol, CdA and Ca (only Connect and Free points carry them)");
    }
    if (point.kind == PointKind::kBody) {
      if (!find_body(v.deck, point.object_id) && !v.dropped.body(point.object_id))
        v.error(point.line, label + " references undefined BODY id " + std::to_string(point.object_id));
      ++body_attachments[point.object_id];
    }
    if (point.kind == PointKind::kRodEnd) {
      if (!find_rod(v.deck, point.object_id) && !v.dropped.rod(point.object_id))
        v.error(point.line, label + " references undefined ROD id " + std::to_string(point.object_id));
      const auto key = std::pair{point.object_id, point.rod_end == RodEndSide::kA ? 0 : 1};
      const auto [end, fresh] = rod_end_points.emplace(key, point.id);
      if (!fresh)
        v.error(point.line, "a ROD may have at most one Rod<N>A point and one Rod<N>B point (ROD " +
                                std::to_string(point.object_id) + " End " + (key.second == 0 ? "A" : "B") +
                                ": POINTS " + std::to_string(end->second) + " and " + std::to_string(point.id) + ")");
    }
  }
  for (const Body& body : v.deck.bodies) {
    if (body.kind != BodyKind::kPoint3) continue;
    const int count = body_attachments.count(body.id) ? body_attachments.at(body.id) : 0;
    if (count != 1)
      v.error(body.line, "Point3 BODY " + std::to_string(body.id) +
                             " currently supports exactly one Body<N> attachment point (found " +
                             std::to_string(count) + ")");
  }
}

void validate_lines(Validation& v) {
  const Deck& deck = v.deck;
  std::map<int, int> first_line;
  const bool dynamic_points = has_dynamic_points(deck);
  for (const Line& line : deck.lines) {
    const std::string label = "LINE " + std::to_string(line.id);
    if (line.id < 1) v.error(line.line, "LINE id " + std::to_string(line.id) + " must be >= 1");
    const auto [it, inserted] = first_line.emplace(line.id, line.line);
    if (!inserted)
      v.error(line.line, "duplicate LINE id " + std::to_string(line.id) + " (first defined on deck line " +
                             std::to_string(it->second) + ")");
    bool ends_known = true;
    for (const LineEnd* end : {&line.end_a, &line.end_b}) {
      if (end->kind == LineEnd::Kind::kPoint && !find_point(deck, end->id)) {
        ends_known = false;
        if (!v.dropped.point(end->id))
          v.error(line.line, label + " references undefined POINT id " + std::to_string(end->id));
      }
      if (end->kind == LineEnd::Kind::kRodEnd && !find_rod(deck, end->id)) {
        ends_known = false;
        if (!v.dropped.rod(end->id))
          v.error(line.line, label + " references undefined ROD id " + std::to_string(end->id) + " (" +
                                 end->as_written + ")");
      }
    }
    if (line.end_a.kind == line.end_b.kind && line.end_a.id == line.end_b.id &&
        (line.end_a.kind == LineEnd::Kind::kPoint || line.end_a.side == line.end_b.side))
      v.error(line.line, label + " End A and End B are the same attachment (" + line.end_a.as_written + ")");
    if (line.sections.empty())
      v.error(line.line, label + " has no SECTIONS rows (a 3- or 4-column LINES row needs at least one)");
    int index = 0;
    for (const LineSection& section : line.sections) {
      const std::string where = label + " section " + std::to_string(++index);
      const LineType* type = find_line_type(deck, section.type_name);
      if (!type && !v.dropped.line_type(to_upper(section.type_name)))
        v.error(section.line, where + " references undefined LINE TYPES name " + quoted(section.type_name));
      if (!(section.length > 0.0 && section.length <= 1e6))
        v.error(section.line, where + " Length " + num(section.length) + " must be > 0 and at most 1e6 m");
      if (section.num_segs < 1 || section.num_segs > 1000000)
        v.error(section.line, where + " NumSegs " + std::to_string(section.num_segs) + " must be from 1 to 1000000");
      else if (section.length > 0.0 && section.length / section.num_segs < 1e-6)
        v.error(section.line, where + " element length Length/NumSegs = " + num6(section.length / section.num_segs) +
                                  " m must be at least 1e-6 m");
      // A net-buoyant EI = 0 section is read (MoorDyn floats it) and refused by the model
      // builder when the deck is run (deck::is_net_buoyant).
    }
    if (!ends_known || dynamic_points) continue;
    const Point* a = end_point(deck, line.end_a);
    const Point* b = end_point(deck, line.end_b);
    if (!a || !b) continue;
    if (a->kind == PointKind::kTurbine && b->kind == PointKind::kTurbine) continue;  // FAST.Farm shared line
    const bool fairlead = a->kind == PointKind::kCoupled || a->kind == PointKind::kTurbine ||
                          a->kind == PointKind::kFixed;
    if (!fairlead)
      v.error(line.line, "LINE End A (NodeA) must be Coupled/Vessel/Body<N> or Fixed in a deck without dynamic "
                         "points (" + label + " End A is POINT " + std::to_string(a->id) + ", " +
                         point_kind_name(a->kind) + ")");
    if (b->kind != PointKind::kFixed)
      v.error(line.line, "LINE End B (NodeB) must be a Fixed (anchor) point in a deck without dynamic points (" +
                             label + " End B is POINT " + std::to_string(b->id) + ", " + point_kind_name(b->kind) + ")");
    if (fairlead && b->kind == PointKind::kFixed && a->kind != PointKind::kTurbine && a->position[2] < b->position[2])
      v.error(line.line, "LINE End A fairlead (NodeA) must not be below End B anchor (NodeB) (" + label +
                             ": End A z = " + num(a->position[2]) + " m, End B z = " + num(b->position[2]) + " m)");
  }
}

}  // namespace cabledyn::deck::detail
