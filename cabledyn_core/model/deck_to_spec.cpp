#include "cabledyn_core/model/deck_to_spec.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <variant>

#include "cabledyn_core/deck/control_file.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/records.hpp"
#include "cabledyn_core/env/bathymetry_file.hpp"
#include "cabledyn_core/env/airy_wave.hpp"
#include "cabledyn_core/env/sea_state.hpp"
#include "cabledyn_core/math/euler_angles.hpp"
#include "cabledyn_core/deck/motion_file.hpp"
#include "cabledyn_core/model/sea_from_deck.hpp"
#include "cabledyn_core/model/turbines.hpp"
#include "cabledyn_core/model/vessel_files.hpp"
#include "cabledyn_core/object/vessel_rao.hpp"
#include "cabledyn_core/object/vessel_record.hpp"

namespace cabledyn::model {
namespace {

constexpr const char* kLaterPoints = "points, bodies and rods issue";
constexpr const char* kLaterBending = "bending-cable issue";

deck::Diagnostic unsupported(int line, const std::string& feature, const std::string& later) {
  return {line, feature + " is not supported yet in this build (it arrives with the " + later + ")", "", "deck"};
}

// A construct the deck accepts (MoorDyn reads it) that CableDyn does not solve at all.
deck::Diagnostic refused(int line, const std::string& text) { return {line, text, "", "deck"}; }

std::string number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

Eigen::Vector3d vec(const deck::Vec3& v) { return {v[0], v[1], v[2]}; }

const deck::LineType& line_type(const deck::Deck& deck, const std::string& name, int line) {
  const deck::LineType* type = deck::find_line_type(deck, name);
  if (!type) throw deck::DeckError(deck.file_name, {line, "unknown LineType \"" + name + "\"", "", "deck"});
  return *type;
}

// BODIES: a Coupled/Vessel body is held at the deck's pose standalone (the host drives it
// through the C ABI), a Fixed body always; a Rigid6 body is free (docs/bodies_vessels.md "Free
// Rigid6 bodies"), with the EXTERNAL LOADS rows on it. Body<N> points ride on any of them.
void add_bodies(const deck::Deck& deck, ModelSpec& spec) {
  const deck::Options& o = deck.options;
  for (const deck::Body& body : deck.bodies) {
    if (body.kind != deck::BodyKind::kCoupled && body.kind != deck::BodyKind::kFixed &&
        body.kind != deck::BodyKind::kRigid6)
      continue;
    const math::Rigid6Angles angles =
        math::rigid6_angles_from_degrees(body.attitude_deg[0], body.attitude_deg[1], body.attitude_deg[2]);
    BodySpec out;
    out.id = body.id;
    const Eigen::Matrix3d rotation = math::rigid6_rotation(angles);
    out.motion = std::make_shared<object::HeldPose>(vec(body.position), rotation);
    out.deck_line = body.line;
    if (body.kind == deck::BodyKind::kRigid6) {
      FreeBodySpec free;
      object::RigidBodyParams& p = free.params;
      p.mass = body.mass;
      p.inertia = vec(body.inertia);
      // A CableDyn row has its CG at the reference point; a MoorDyn row gives the offset.
      if (body.form == deck::BodyRowForm::kMoorDyn) p.center_of_gravity = vec(body.center_of_gravity);
      p.volume = body.volume;
      p.c33 = body.c33;
      p.c44 = body.c44;
      p.c55 = body.c55;
      p.drag_area = body.cda;
      p.added_mass_coefficient = body.ca;
      p.sphere_wetting = o.body_wetting.value == deck::BodyWetting::kSphere;
      p.fluid_inertia = o.body_hydro.value == deck::BodyHydrodynamics::kMorison;
      p.reference_position = vec(body.position);
      p.reference_rotation = rotation;
      for (const deck::ExternalLoad& load : deck.external_loads) {
        if (load.body_id != body.id) continue;
        p.external.push_back({load.frame == deck::ExternalLoad::Frame::kLocal, vec(load.force),
                              vec(load.linear_damping), vec(load.quadratic_damping)});
      }
      free.staggered_requested = o.body_scheme.value == deck::BodyScheme::kStaggered;
      free.substeps = o.body_substep.value == deck::BodySubstep::kAccuracy;
      free.at_deck_pose = o.body_ic.value == deck::BodyInitialCondition::kDeck;
      out.free = std::move(free);
    }
    spec.bodies.push_back(out);
  }
}

// TURBINES: each turbine a prescribed body (model/turbines: its PtfmInit pose, or its
// motionFile rows); its Turbine<J> points ride on it at their turbine-local offsets.
void add_turbines(const deck::Deck& deck, ModelSpec& spec) {
  if (deck.turbines.empty()) return;
  for (BodySpec& body : turbine_bodies(deck, deck::read_turbine_motion_file(deck))) spec.bodies.push_back(std::move(body));
  for (const deck::Point& point : deck.points) {
    if (point.kind != deck::PointKind::kTurbine) continue;
    for (PointSpec& out : spec.points)
      if (out.id == point.id) {
        out.kind = PointKind::kBody;  // position: the turbine-local offset
        out.body = turbine_body_id(point.object_id);
      }
  }
}

// vesselMotion / vesselRAO: the standalone vessel carrying every Coupled/Vessel point.
void add_vessel(const deck::Deck& deck, ModelSpec& spec) {
  const deck::Options& o = deck.options;
  spec.vessel_reference = vec(o.vessel_ref.value);
  const auto at_line = [&](int line, const std::string& message) {
    return deck::DeckError(deck.file_name, {line, message, "", "deck"});
  };
  if (o.vessel_motion.value) {
    auto record = std::make_shared<object::VesselRecord>([&] {
      try {
        return object::VesselRecord(read_vessel_motion_file(o.vessel_motion.value->resolved), spec.vessel_reference,
                                    "vesselMotion " + o.vessel_motion.value->resolved);
      } catch (const InputError& error) {
        throw at_line(o.vessel_motion.line, error.what());
      }
    }());
    const double t_max = o.t_max.value.value_or(0.0);
    const double tolerance = 100 * 2.220446049250313e-16 * std::max(1.0, t_max);
    if (record->first_time() > tolerance || record->last_time() < t_max - tolerance)
      throw at_line(o.vessel_motion.line, "the vesselMotion record spans [" + number(record->first_time()) + ", " +
                                              number(record->last_time()) + "] s and must cover [0, TMax = " +
                                              number(t_max) + "] s");
    spec.vessel = std::move(record);
  }
  if (o.vessel_rao.value) {
    const object::RaoTable table = read_vessel_rao_file(o.vessel_rao.value->resolved);
    const auto* sea = dynamic_cast<const env::SeaState*>(spec.sea.get());
    const auto* waves = sea ? dynamic_cast<const env::LinearWaveField*>(sea->waves()) : nullptr;
    if (!waves)
      throw at_line(o.vessel_rao.line, "vesselRAO needs linear deck waves (waves airy, jonswap or a spectral train); "
                                       "this deck has none, or stream-function waves");
    std::vector<object::RaoWave> components;
    for (std::size_t i = 0; i < waves->components().size(); ++i) {
      const env::WaveComponent& c = waves->components()[i];
      components.push_back({c.amplitude, c.omega, c.phase, c.heading, waves->wavenumber(i)});
    }
    try {
      spec.vessel = std::make_shared<object::RaoVesselMotion>(table, components, spec.vessel_reference, sea->ramp());
    } catch (const InputError& error) {
      throw at_line(o.vessel_rao.line, error.what());
    }
  }
}

// A line is a bending cable when every section's line type has EI > 0; a line mixing EI = 0
// and EI > 0 sections is refused (unsupported_features).
bool all_sections_bending(const deck::Deck& deck, const deck::Line& line) {
  for (const deck::LineSection& section : line.sections) {
    const deck::LineType* type = deck::find_line_type(deck, section.type_name);
    if (!type || !(type->ei > 0.0)) return false;
  }
  return !line.sections.empty();
}

bool any_section_bending(const deck::Deck& deck, const deck::Line& line) {
  for (const deck::LineSection& section : line.sections) {
    const deck::LineType* type = deck::find_line_type(deck, section.type_name);
    if (type && type->ei > 0.0) return true;
  }
  return false;
}

// The Point3 body a Body<N> point belongs to, or null.
const deck::Body* point3_body_of(const deck::Deck& deck, const deck::Point& point) {
  if (point.kind != deck::PointKind::kBody) return nullptr;
  const deck::Body* body = deck::find_body(deck, point.object_id);
  return body && body->kind == deck::BodyKind::kPoint3 ? body : nullptr;
}

bool held_point(const deck::Deck& deck, int id) {
  const deck::Point* point = nullptr;
  for (const deck::Point& candidate : deck.points)
    if (candidate.id == id) point = &candidate;
  if (!point) return true;  // an unknown id is the validator's and the model's error
  if (point->kind == deck::PointKind::kBody) return !point3_body_of(deck, *point);  // a Point3 buoy moves
  return point->kind == deck::PointKind::kFixed || point->kind == deck::PointKind::kCoupled;
}

// What a deck with bending cables asks for that their route does not run yet.
void refuse_unbuilt_bending(const deck::Deck& deck, std::vector<deck::Diagnostic>& out) {
  bool any = false;
  for (const deck::Line& line : deck.lines) {
    if (!any_section_bending(deck, line)) continue;
    any = true;
    const std::string name = "LINE " + std::to_string(line.id);
    if (!all_sections_bending(deck, line)) {
      out.push_back(refused(line.line, name + " mixes EI = 0 and EI > 0 sections; a line is either a tension "
                                              "line (every line type EI = 0) or a bending cable (every line type "
                                              "EI > 0)"));
      continue;
    }
    // As in the original (its multibody march): a cable's End A is driven by a held point or
    // an object and its End B is held, so neither end may sit on a point the lines move.
    for (const bool end_b : {false, true}) {
      const deck::LineEnd& end = end_b ? line.end_b : line.end_a;
      if (end.kind == deck::LineEnd::Kind::kPoint && !held_point(deck, end.id))
        out.push_back(refused(line.line, "a finite-EI " + name + " with End " + (end_b ? "B" : "A") + " on POINT " +
                                             std::to_string(end.id) +
                                             ", a Free/Connect point or a Point3 buoy, cannot be run: a bending "
                                             "cable's ends are held points or objects (join it to an EI = 0 line at "
                                             "a Fixed, Coupled or body point instead)"));
    }
  }
  if (!any) return;
  const deck::Options& o = deck.options;
  if (o.current.value.kind != deck::CurrentSpec::Kind::kNone)
    out.push_back(unsupported(o.current.line, "the static equilibrium of a finite-EI line in a current (OPTION current)",
                              kLaterBending));
  if (o.currents.value != 0)
    out.push_back(unsupported(o.currents.line, "the static equilibrium of a finite-EI line in a current (Currents 1)",
                              kLaterBending));
  // Friction runs in the dynamics (springs at rest on the still-water statics); in a current
  // the statics would need the capped springs from the laid shape, which are not built.
  const bool in_current = o.current.value.kind != deck::CurrentSpec::Kind::kNone || o.currents.value != 0;
  if (in_current && (o.friction_mu.value > 0.0 || o.friction_mu_axial.value.value_or(0.0) > 0.0 ||
                     o.friction_mu_lateral.value.value_or(0.0) > 0.0))
    out.push_back(unsupported(std::max({o.friction_mu.line, o.friction_mu_axial.line, o.friction_mu_lateral.line}),
                              "seabed friction on a finite-EI line in a current", kLaterBending));
}

dynamics::TensileSafety tensile_safety(deck::TensileSafety mode) {
  switch (mode) {
    case deck::TensileSafety::kWarn: return dynamics::TensileSafety::kWarn;
    case deck::TensileSafety::kError: return dynamics::TensileSafety::kError;
    case deck::TensileSafety::kOff: break;
  }
  return dynamics::TensileSafety::kOff;
}

// The solver's line type of a deck line type, with EQUIVALENT BUOYANCY applied (it rewrites
// Diam and MassDenInAir with the final rhoW and g).
line::TensionLineType solver_line_type(const deck::Deck& deck, const deck::LineType& type) {
  line::TensionLineType solver_type;
  solver_type.name = type.name;
  solver_type.diameter = type.diameter;
  solver_type.mass_per_length = type.mass_per_length;
  solver_type.axial_stiffness = std::get<deck::LinearStiffness>(type.ea).ea;
  solver_type.axial_damping = std::get<deck::LinearDamping>(type.ba).value;
  solver_type.cd_normal = type.cd_normal;
  solver_type.cd_tangential = type.cd_tangential;
  solver_type.ca_normal = type.ca_normal;
  solver_type.ca_tangential = type.ca_tangential;
  for (const deck::EquivalentBuoyancy& equivalent : deck.equivalent_buoyancy) {
    if (deck::find_line_type(deck, equivalent.type_name) == &type) {
      solver_type.diameter = equivalent.diameter;
      solver_type.mass_per_length = line::dry_mass_from_submerged_weight(
          equivalent.submerged_weight, equivalent.diameter, deck.options.water_density.value,
          deck.options.gravity.value);
    }
  }
  return solver_type;
}

// A free Rigid6 body steps with its EI = 0 lines held on its points and with finite-EI cables
// pinned to it at End A (their End B held: spec "Mixed topologies"); what it cannot carry yet is
// refused by name: a restrained END CONNECTION on it (it needs the monolithic body scheme, which
// is not built), a cable whose End B is on it, and a line from it to a Free/Connect point (the
// free-point junction does not see the body).
void refuse_unbuilt_free_body_lines(const deck::Deck& deck, std::vector<deck::Diagnostic>& out) {
  const auto on_free_body = [&](const deck::LineEnd& end) {
    const deck::Point* point = nullptr;
    for (const deck::Point& candidate : deck.points)
      if (candidate.id == end.id) point = &candidate;
    if (!point || point->kind != deck::PointKind::kBody) return 0;
    const deck::Body* body = deck::find_body(deck, point->object_id);
    return body && body->kind == deck::BodyKind::kRigid6 ? body->id : 0;
  };
  const auto on_free_point = [&](const deck::LineEnd& end) {
    for (const deck::Point& candidate : deck.points)
      if (candidate.id == end.id)
        return candidate.kind == deck::PointKind::kFree || candidate.kind == deck::PointKind::kConnect ||
               point3_body_of(deck, candidate) != nullptr;
    return false;
  };
  for (const deck::Line& line : deck.lines) {
    if (line.end_a.kind != deck::LineEnd::Kind::kPoint || line.end_b.kind != deck::LineEnd::Kind::kPoint) continue;
    const int body = std::max(on_free_body(line.end_a), on_free_body(line.end_b));
    if (body == 0) continue;
    const std::string name = "LINE " + std::to_string(line.id) + " on the free Rigid6 BODY " + std::to_string(body);
    if (any_section_bending(deck, line)) {
      if (on_free_body(line.end_b))
        out.push_back(refused(line.line, "a finite-EI " + name + " at End B cannot be run: a cable's End A is driven "
                                                                 "by its object and its End B is held (put the body at "
                                                                 "NodeA)"));
      for (const deck::EndConnection& row : deck.end_connections)
        if (row.line_id == line.id && row.end == deck::LineEndSide::kA && on_free_body(line.end_a) &&
            row.bending.kind != deck::BendingRestraint::Kind::kPinned)
          out.push_back(unsupported(row.line, "a clamped or rotational-spring END CONNECTION of the finite-EI " + name +
                                                  " (it needs the monolithic body scheme, which is not built; a "
                                                  "pinned End A runs)",
                                    kLaterPoints));
    } else if (on_free_point(line.end_a) || on_free_point(line.end_b))
      out.push_back(unsupported(line.line, name + " to a Free/Connect point", kLaterPoints));
  }
}

}  // namespace

std::vector<deck::Diagnostic> unsupported_features(const deck::Deck& deck) {
  std::vector<deck::Diagnostic> out;
  const auto first_line = [](const auto& rows) { return rows.empty() ? 0 : rows.front().line; };
  // Coupled/Vessel bodies are prescribed (held at their deck pose standalone), Rigid6 bodies
  // are free (the staggered body scheme); a Point3 body is its one attachment point made a free
  // point with the body's Mass/Vol/CdA/Ca (docs/points.md "Point3 buoys").
  for (const deck::Body& body : deck.bodies)
    if (body.kind == deck::BodyKind::kPoint3 && body.c33 != 0.0)
      out.push_back(refused(body.line, "BODIES Point3 BODY " + std::to_string(body.id) + " has C33 = " +
                                           number(body.c33) +
                                           " N/m: a Point3 buoy carries weight, buoyancy, drag and added mass, not "
                                           "a heave restoring; set C33 to 0 (or make it a Rigid6 body)"));
  if (!deck.rods.empty()) out.push_back(unsupported(first_line(deck.rods), "RODS", kLaterPoints));
  for (const deck::ExternalLoad& load : deck.external_loads) {
    const deck::Body* body = deck::find_body(deck, load.body_id);
    if (body && body->kind != deck::BodyKind::kRigid6)
      out.push_back(refused(load.line, "EXTERNAL LOADS " + std::to_string(load.id) + " on " + load.object_as_written +
                                           ": external loads apply to free Rigid6 bodies only"));
  }
  // A Point3 body is a free point (no BodySpec), so its Body<N> channels would read "not
  // defined": say what it is instead.
  for (const deck::OutputChannel& channel : deck.outputs) {
    const std::string& name = channel.name;
    std::size_t end = 4;
    while (end < name.size() && std::isdigit(static_cast<unsigned char>(name[end]))) ++end;
    if (end == 4 || end > 12 || !deck::iequals(name.substr(0, 4), "body")) continue;
    const int id = std::stoi(name.substr(4, end - 4));
    const deck::Body* body = deck::find_body(deck, id);
    if (body && body->kind == deck::BodyKind::kPoint3)
      out.push_back(refused(channel.line, "OUTPUTS channel \"" + channel.name + "\": BODY " + std::to_string(id) +
                                              " is a Point3 buoy, a free point; ask for the Point<P> channels of its "
                                              "attachment point"));
  }
  refuse_unbuilt_free_body_lines(deck, out);
  // TURBINES run standalone (add_turbines); the coupled faces refuse them by name
  // (capi::refuse_host_owned_features: FAST.Farm coupling is a later issue).
  // ATTACHMENTS run on the finite-EI lines (model/hermite_lines.cpp; validation refuses them
  // on EI = 0 lines and on lines without a Fixed End B).
  // END CONNECTIONS: pinned, rotational-spring and Rigid ends run (model/hermite_lines.cpp);
  // the torsion columns do not (no torsion model).
  for (const deck::EndConnection& row : deck.end_connections) {
    const std::string where = "END CONNECTIONS LINE " + std::to_string(row.line_id) + " End " +
                              (row.end == deck::LineEndSide::kA ? "A" : "B");
    if (row.torsion)
      out.push_back(unsupported(row.line, where + " torsion columns (no torsion model)", "torsion issue"));
  }
  if (!deck.syrope_ic.empty()) out.push_back(unsupported(first_line(deck.syrope_ic), "SYROPE IC", "constitutive-laws issue"));
  for (const deck::Body& body : deck.bodies)
    if (body.kind == deck::BodyKind::kCoupledPinned)
      out.push_back(unsupported(body.line, "a CoupledPinned BODY (" + std::to_string(body.id) + ")", kLaterPoints));
  bool has_free_points = false;
  for (const deck::Point& point : deck.points) {
    const bool free = point.kind == deck::PointKind::kFree || point.kind == deck::PointKind::kConnect;
    has_free_points = has_free_points || free;
    const deck::Body* body = point.kind == deck::PointKind::kBody ? deck::find_body(deck, point.object_id) : nullptr;
    const bool built_body = body && (body->kind == deck::BodyKind::kCoupled || body->kind == deck::BodyKind::kFixed ||
                                     body->kind == deck::BodyKind::kRigid6 || body->kind == deck::BodyKind::kPoint3);
    const bool turbine = point.kind == deck::PointKind::kTurbine && deck::find_turbine(deck, point.object_id);
    if (point.kind != deck::PointKind::kFixed && point.kind != deck::PointKind::kCoupled && !free && !built_body &&
        !turbine)
      out.push_back(unsupported(point.line, "POINTS type \"" + point.type_as_written + "\"", kLaterPoints));
  }
  for (const deck::LineType& type : deck.line_types) {
    if (!std::holds_alternative<deck::LinearStiffness>(type.ea))
      out.push_back(unsupported(type.line, "EA \"" + type.ea_as_written + "\" of line type " + type.name,
                                "constitutive-laws issue"));
    if (!std::holds_alternative<deck::LinearDamping>(type.ba))
      out.push_back(unsupported(type.line, "BA \"" + type.ba_as_written + "\" of line type " + type.name,
                                "constitutive-laws issue"));
  }
  for (const deck::LineType& type : deck.line_types)
    if (type.viv && type.viv->lift_coefficient > 0.0)
      out.push_back(refused(type.line, "LINE TYPES " + type.name + " lift coefficient Cl = " +
                                           number(type.viv->lift_coefficient) +
                                           " (MoorDyn's vortex-induced vibration) is not modelled by CableDyn; "
                                           "set Cl to 0 or drop the column"));
  for (const deck::Line& line : deck.lines) {
    if (line.end_a.kind == deck::LineEnd::Kind::kRodEnd || line.end_b.kind == deck::LineEnd::Kind::kRodEnd)
      out.push_back(unsupported(line.line, "a line attached to a rod end", kLaterPoints));
    if (!line.outputs.moordyn_flags.empty())
      out.push_back(refused(line.line, "LINES Outputs flag(s) \"" + line.outputs.moordyn_flags + "\" of LINE " +
                                           std::to_string(line.id) +
                                           " (MoorDyn's per-line file columns) are not written by CableDyn; use p, "
                                           "t, r or OUTPUTS channels"));
    int index = 0;
    for (const deck::LineSection& section : line.sections) {
      ++index;
      const deck::LineType* type = deck::find_line_type(deck, section.type_name);
      if (type && type->ei == 0.0 && deck::is_net_buoyant(deck, *type))
        out.push_back(refused(section.line, "LINE " + std::to_string(line.id) + " section " + std::to_string(index) +
                                                " (line type \"" + type->name +
                                                "\") is net-buoyant (dry mass <= displaced water mass); give it "
                                                "EI > 0 (a finite-EI lazy-wave section)"));
    }
  }
  refuse_unbuilt_bending(deck, out);
  const deck::Options& o = deck.options;
  if (!(o.gravity.value > 0.0) && !deck.lines.empty())
    out.push_back(refused(o.gravity.line, "OPTION g = 0 (no gravity) cannot be run: the EI = 0 static solve "
                                          "hangs each line under its weight"));
  if (o.water_depth.value && o.bathymetry_file.value)
    out.push_back(unsupported(std::max(o.water_depth.line, o.bathymetry_file.line),
                              "WtrDpth beside a bathymetry file (MoorDyn's wave depth over a 3-D seafloor)",
                              "sea-state issue"));
  if (o.water_kin.value.kind == deck::WaterKinSpec::Kind::kSeaState)
    out.push_back(refused(o.water_kin.line,
                          "WaterKin SEASTATE is coupled-only: in OpenFAST the CableDyn module samples SeaState at "
                          "the line nodes, and a C-ABI host gives the node fluid with "
                          "CableDyn_EnableNodeFluidFields / CableDyn_UpdateNodeFluidFields"));
  if (o.vessel_motion.value && o.vessel_rao.value)
    out.push_back(refused(o.vessel_rao.line, "OPTIONS vesselMotion and vesselRAO are mutually exclusive"));
  if ((o.vessel_motion.value || o.vessel_rao.value) && o.motion_file.value)
    out.push_back(refused(o.motion_file.line, "OPTIONS motionFile and vesselMotion/vesselRAO are mutually exclusive"));
  // vesselMotion/vesselRAO beside Free/Connect points and FAILURE rows: the vessel carries the
  // Coupled/Vessel points, the free and reserve points join the line system (docs/bodies_vessels.md).
  if (o.n_modes.value > 0) out.push_back(unsupported(o.n_modes.line, "nModes", "modal-analysis issue"));
  return out;
}

ModelSpec deck_to_spec(const deck::Deck& deck, std::vector<MotionSample> motion) {
  const std::vector<deck::Diagnostic> refused = unsupported_features(deck);
  if (!refused.empty()) throw deck::DeckError(deck.file_name, refused.front());

  const deck::Options& o = deck.options;
  ModelSpec spec;
  spec.name = deck.file_name;
  spec.environment.gravity = o.gravity.value;
  spec.environment.water_density = o.water_density.value;
  spec.environment.water_depth = o.water_depth.value;
  spec.environment.seabed_stiffness = o.seabed_stiffness.value;
  spec.environment.seabed_damping = o.seabed_damping.value;
  spec.environment.friction.mu_axial = o.friction_mu_axial.value.value_or(o.friction_mu.value);
  spec.environment.friction.mu_lateral = o.friction_mu_lateral.value.value_or(o.friction_mu.value);
  if (o.bathymetry_file.value) {
    try {
      spec.environment.bathymetry = std::make_shared<env::BathymetryGrid>(
          env::read_bathymetry_file(o.bathymetry_file.value->resolved).grid);
    } catch (const InputError& error) {
      throw deck::DeckError(deck.file_name, {o.bathymetry_file.line, error.what(), "", "deck"});
    }
  }
  spec.rho_inf = o.rho_inf.value;
  spec.newton.relative_tolerance = o.dynamic_solver.value.relative_tolerance;
  spec.newton.absolute_tolerance = o.dynamic_solver.value.absolute_tolerance;
  spec.newton.max_iterations = o.dynamic_solver.value.max_iterations;
  spec.newton.max_backtracks = o.dynamic_solver.value.backtracks;
  spec.clock.dt = o.dt_m.value;
  spec.clock.t_max = o.t_max.value;

  spec.current = current_from_deck(deck);

  for (const deck::Point& point : deck.points) {
    PointSpec out;
    out.id = point.id;
    out.kind = point.kind == deck::PointKind::kFixed ? PointKind::kFixed : PointKind::kCoupled;
    if (point.kind == deck::PointKind::kFree || point.kind == deck::PointKind::kConnect) {
      out.kind = PointKind::kFree;
      out.params = {point.mass, point.volume, point.cda, point.ca};
    }
    out.position = vec(point.position);
    if (const deck::Body* buoy = point3_body_of(deck, point)) {
      // A Point3 buoy: a free point at the body's reference plus the point's offset (a Point3
      // body has no attitude), with the body's properties.
      out.kind = PointKind::kFree;
      out.params = {buoy->mass, buoy->volume, buoy->cda, buoy->ca};
      out.position = vec(buoy->position) + vec(point.position);
    } else if (point.kind == deck::PointKind::kBody) {
      out.kind = PointKind::kBody;  // position: the offset in the body's frame
      out.body = point.object_id;
    }
    out.deck_line = point.line;
    spec.points.push_back(out);
  }
  spec.points_at_deck_position = o.body_ic.value == deck::BodyInitialCondition::kDeck;
  // bodyScheme chooses the free points' scheme on every deck (docs/points.md "Which scheme
  // runs": the spec's rule putting motionFile, FAILURE and coupled decks on the staggered scheme
  // is not applied yet, for the accuracy measured there).
  spec.point_scheme = o.body_scheme.value == deck::BodyScheme::kStaggered ? PointScheme::kStaggered
                                                                          : PointScheme::kMonolithic;

  for (const deck::Line& row : deck.lines) {
    if (all_sections_bending(deck, row)) {
      HermiteLineSpec cable;
      cable.id = row.id;
      cable.end_a_point = row.end_a.id;
      cable.end_b_point = row.end_b.id;
      cable.write_positions = row.outputs.positions;
      cable.write_tensions = row.outputs.tensions;
      cable.deck_line = row.line;
      for (const deck::LineSection& section : row.sections) {
        const deck::LineType& type = line_type(deck, section.type_name, section.line);
        cable.sections.push_back({solver_line_type(deck, type), type.ei, section.length, section.num_segs, {}});
      }
      for (const deck::EndConnection& connection : deck.end_connections) {
        if (connection.line_id != cable.id) continue;
        line::HermiteEndConnection& end = connection.end == deck::LineEndSide::kA ? cable.connections.a : cable.connections.b;
        switch (connection.bending.kind) {
          case deck::BendingRestraint::Kind::kPinned: end.kind = line::HermiteEndKind::kPinned; break;
          case deck::BendingRestraint::Kind::kSpring: end.kind = line::HermiteEndKind::kSpring; break;
          case deck::BendingRestraint::Kind::kRigid: end.kind = line::HermiteEndKind::kRigid; break;
        }
        end.stiffness = connection.bending.stiffness;
        end.direction = vec(connection.direction);
      }
      for (const deck::Attachment& a : deck.attachments) {
        if (a.line_id != cable.id) continue;
        for (int k = 0; k < a.count; ++k)
          cable.attachments.push_back({a.first + k * a.pitch, a.mass, a.volume, a.cda, a.ca, a.cdax});
      }
      spec.hermite_lines.push_back(std::move(cable));
      continue;
    }
    LineSpec line;
    line.id = row.id;
    line.end_a_point = row.end_a.id;
    line.end_b_point = row.end_b.id;
    line.write_positions = row.outputs.positions;
    line.write_tensions = row.outputs.tensions;
    line.deck_line = row.line;
    for (const deck::LineSection& section : row.sections) {
      const deck::LineType& type = line_type(deck, section.type_name, section.line);
      line.sections.push_back({solver_line_type(deck, type), section.length, section.num_segs});
    }
    spec.lines.push_back(std::move(line));
  }
  spec.hermite.quadrature = {o.axial_quadrature_order.value, o.bending_quadrature_order.value};
  spec.hermite.force_blend = o.alpha_force_blend.value;
  spec.hermite.max_substeps = o.recovery_max_substeps.value;
  spec.hermite.tensile_safety = tensile_safety(o.tensile_safety.value);
  spec.hermite.tensile_strain_tolerance = o.tensile_strain_tolerance.value;
  spec.hermite.max_strain = o.max_strain.value;
  spec.hermite.modified_newton = o.modified_newton.value;
  spec.hermite.sequenced_statics = o.cable_statics.value == deck::CableStatics::kSequenced;
  spec.hermite.adaptive_mesh = o.adaptive_mesh.value;
  // A current from a WaterKin file reaches the statics too; the Hermite statics in a current
  // is not built (the option rows are refused by unsupported_features).
  if (spec.current && !spec.hermite_lines.empty())
    throw deck::DeckError(deck.file_name, unsupported(o.water_kin.line,
                                                      "the static equilibrium of a finite-EI line in a current "
                                                      "(the WaterKin file's current table)",
                                                      kLaterBending));
  spec.sea = sea_from_deck(deck);
  spec.motion = std::move(motion);
  add_bodies(deck, spec);
  add_turbines(deck, spec);
  add_vessel(deck, spec);
  for (const deck::Failure& row : deck.failures)
    spec.failures.push_back({row.id, row.point_id, row.line_ids, row.fail_time, row.fail_tension, row.line});
  // CONTROL channels; standalone their commands come from the controlFile (model/line_control).
  for (const deck::Control& control : deck.controls) spec.controls.push_back({control.channel, control.line_ids, control.line});
  for (const deck::ControlRow& row : deck::read_control_file(deck))
    spec.control_samples.push_back({row.time, row.channel, row.delta_length, row.delta_rate, row.line});
  if (o.control_file.value) spec.control_file = "controlFile " + o.control_file.value->resolved;
  return spec;
}

}  // namespace cabledyn::model
