#include "cabledyn_core/model/deck_to_spec.hpp"

#include <algorithm>
#include <variant>

#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/env/bathymetry_file.hpp"
#include "cabledyn_core/model/sea_from_deck.hpp"

namespace cabledyn::model {
namespace {

constexpr const char* kLaterPoints = "points, bodies and rods issue";
constexpr const char* kLaterBending = "bending-cable issue";

deck::Diagnostic unsupported(int line, const std::string& feature, const std::string& later) {
  return {line, feature + " is not supported yet in this build (it arrives with the " + later + ")", "", "deck"};
}

Eigen::Vector3d vec(const deck::Vec3& v) { return {v[0], v[1], v[2]}; }

const deck::LineType& line_type(const deck::Deck& deck, const std::string& name, int line) {
  const deck::LineType* type = deck::find_line_type(deck, name);
  if (!type) throw deck::DeckError(deck.file_name, {line, "unknown LineType \"" + name + "\"", "", "deck"});
  return *type;
}

}  // namespace

std::vector<deck::Diagnostic> unsupported_features(const deck::Deck& deck) {
  std::vector<deck::Diagnostic> out;
  const auto first_line = [](const auto& rows) { return rows.empty() ? 0 : rows.front().line; };
  if (!deck.bodies.empty()) out.push_back(unsupported(first_line(deck.bodies), "BODIES", kLaterPoints));
  if (!deck.rods.empty()) out.push_back(unsupported(first_line(deck.rods), "RODS", kLaterPoints));
  if (!deck.external_loads.empty())
    out.push_back(unsupported(first_line(deck.external_loads), "EXTERNAL LOADS", kLaterPoints));
  if (!deck.turbines.empty()) out.push_back(unsupported(first_line(deck.turbines), "TURBINES", "OpenFAST issue"));
  if (!deck.failures.empty()) out.push_back(unsupported(first_line(deck.failures), "FAILURE", kLaterPoints));
  if (!deck.controls.empty()) out.push_back(unsupported(first_line(deck.controls), "CONTROL", "OpenFAST issue"));
  if (!deck.attachments.empty()) out.push_back(unsupported(first_line(deck.attachments), "ATTACHMENTS", kLaterBending));
  if (!deck.end_connections.empty())
    out.push_back(unsupported(first_line(deck.end_connections), "END CONNECTIONS", kLaterBending));
  if (!deck.syrope_ic.empty()) out.push_back(unsupported(first_line(deck.syrope_ic), "SYROPE IC", "constitutive-laws issue"));
  for (const deck::Point& point : deck.points) {
    if (point.kind != deck::PointKind::kFixed && point.kind != deck::PointKind::kCoupled)
      out.push_back(unsupported(point.line, "POINTS type \"" + point.type_as_written + "\"", kLaterPoints));
  }
  for (const deck::LineType& type : deck.line_types) {
    if (type.ei != 0.0) out.push_back(unsupported(type.line, "a finite-EI line type (" + type.name + ")", kLaterBending));
    if (!std::holds_alternative<deck::LinearStiffness>(type.ea))
      out.push_back(unsupported(type.line, "EA \"" + type.ea_as_written + "\" of line type " + type.name,
                                "constitutive-laws issue"));
    if (!std::holds_alternative<deck::LinearDamping>(type.ba))
      out.push_back(unsupported(type.line, "BA \"" + type.ba_as_written + "\" of line type " + type.name,
                                "constitutive-laws issue"));
  }
  for (const deck::Line& line : deck.lines)
    if (line.end_a.kind == deck::LineEnd::Kind::kRodEnd || line.end_b.kind == deck::LineEnd::Kind::kRodEnd)
      out.push_back(unsupported(line.line, "a line attached to a rod end", kLaterPoints));
  const deck::Options& o = deck.options;
  if (o.water_kin.value.kind == deck::WaterKinSpec::Kind::kSeaState)
    out.push_back(unsupported(o.water_kin.line, "WaterKin SEASTATE (host-sampled fields)", "C ABI issue"));
  if (o.vessel_motion.value) out.push_back(unsupported(o.vessel_motion.line, "vesselMotion", kLaterPoints));
  if (o.vessel_rao.value) out.push_back(unsupported(o.vessel_rao.line, "vesselRAO", kLaterPoints));
  if (o.n_modes.value > 0) out.push_back(unsupported(o.n_modes.line, "nModes", "modal-analysis issue"));
  for (const deck::Line& line : deck.lines)
    if (line.outputs.range_graph) out.push_back(unsupported(line.line, "the range-graph output flag r", "outputs"));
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

  for (const deck::Point& point : deck.points)
    spec.points.push_back({point.id,
                           point.kind == deck::PointKind::kFixed ? PointKind::kFixed : PointKind::kCoupled,
                           vec(point.position), point.line});

  for (const deck::Line& row : deck.lines) {
    LineSpec line;
    line.id = row.id;
    line.end_a_point = row.end_a.id;
    line.end_b_point = row.end_b.id;
    line.write_positions = row.outputs.positions;
    line.write_tensions = row.outputs.tensions;
    line.deck_line = row.line;
    for (const deck::LineSection& section : row.sections) {
      const deck::LineType& type = line_type(deck, section.type_name, section.line);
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
      // EQUIVALENT BUOYANCY rewrites Diam and MassDenInAir with the final rhoW and g.
      for (const deck::EquivalentBuoyancy& equivalent : deck.equivalent_buoyancy) {
        if (deck::find_line_type(deck, equivalent.type_name) == &type) {
          solver_type.diameter = equivalent.diameter;
          solver_type.mass_per_length = line::dry_mass_from_submerged_weight(
              equivalent.submerged_weight, equivalent.diameter, o.water_density.value, o.gravity.value);
        }
      }
      line.sections.push_back({solver_type, section.length, section.num_segs});
    }
    spec.lines.push_back(std::move(line));
  }
  spec.sea = sea_from_deck(deck);
  spec.motion = std::move(motion);
  return spec;
}

}  // namespace cabledyn::model
