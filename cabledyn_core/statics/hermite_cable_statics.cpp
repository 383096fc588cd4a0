#include "cabledyn_core/statics/hermite_cable_statics.hpp"

#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/band_cholesky.hpp"
#include "cabledyn_core/math/band_matrix.hpp"
#include "cabledyn_core/math/catenary.hpp"
#include "cabledyn_core/math/root_finding.hpp"
#include "cabledyn_core/statics/hermite_minimiser.hpp"

namespace cabledyn::statics {
namespace {

using Eigen::Vector3d;

// A stage moving any node further than this fraction of the line is retried at a smaller step.
constexpr double kLargestStageJump = 0.05;
// Residual floors accepted after the polish (spec step 3): off and on the seabed.
constexpr double kFloorSuspended = 1e-6;
constexpr double kFloorGrounded = 1e-5;
// The audit's fold limit L0 kappa (spec step 4).
constexpr double kFoldLimit = 0.7;

bool end_b_on_seabed(const line::HermiteLine& line, const Vector3d& r_b) {
  const env::Environment& environment = line.environment();
  if (!environment.has_seabed()) return false;
  const double floor = environment.floor_at(r_b.x(), r_b.y()).z;
  return r_b.z() <= floor + 1e-6 * std::max(1.0, std::abs(floor));
}

double largest_node_move(const line::HermiteLine& line, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double move = 0.0;
  for (int i = 0; i < line.node_count(); ++i)
    move = std::max(move, (a.segment<3>(6 * i) - b.segment<3>(6 * i)).norm());
  return move;
}

int count_grounded(const line::HermiteLine& line, const Eigen::VectorXd& q) {
  const env::Environment& environment = line.environment();
  if (!environment.has_seabed()) return 0;
  int grounded = 0;
  for (int i = 0; i < line.node_count(); ++i) {
    const Vector3d x = q.segment<3>(6 * i);
    if (x.z() < environment.floor_at(x.x(), x.y()).z) ++grounded;
  }
  return grounded;
}

// Nodes further apart along the line than twice their combined diameter must not touch.
void require_no_self_contact(const line::HermiteLine& line, const Eigen::VectorXd& q) {
  const auto& arc = line.node_arc_length();
  const auto& elements = line.elements();
  auto diameter = [&](int node) {
    return elements[std::min(node, line.element_count() - 1)].diameter;
  };
  for (int i = 0; i < line.node_count(); ++i)
    for (int j = i + 1; j < line.node_count(); ++j) {
      const double reach = 0.5 * (diameter(i) + diameter(j));
      if (arc[j] - arc[i] <= 4.0 * reach) continue;
      const double gap = (q.segment<3>(6 * i) - q.segment<3>(6 * j)).norm();
      if (gap < reach)
        throw AdmissibilityError(line.name(), "static equilibrium",
                                 "is in self-contact: nodes " + std::to_string(i) + " and " +
                                     std::to_string(j) + " are closer than their diameters",
                                 format_value(gap));
    }
}

bool tangent_positive_definite(const line::HermiteLine& line, const Eigen::VectorXd& q,
                               const line::HermiteDofMap& map, const line::HermiteStaticOptions& options) {
  const int n = std::max(map.free_count(), 1);
  const int kd = std::max(line.bandwidth(map.index()), 1);
  math::BandMatrix tangent(n, kd, kd);
  Eigen::VectorXd residual(line.dof_count());
  line.evaluate_static(q, options, residual, &tangent, map);
  math::BandCholesky cholesky(n, kd);
  return cholesky.factorize(tangent).positive_definite;
}

// Re-solves of the seed with the sections split at the still waterline.
constexpr int kSeedWaterlinePasses = 8;

// The sections as catenary segments split where the profile (End B at height z_b) crosses
// z = 0: the submerged weight below, the dry weight w + rho g A above.
std::vector<math::CatenarySegment> split_at_waterline(const line::HermiteLine& line,
                                                      const math::CatenaryProfile& profile, double z_b) {
  const auto& elements = line.elements();
  const auto& arc = line.node_arc_length();
  auto height = [&](double s) { return z_b + profile.at(std::clamp(s, 0.0, profile.length())).z; };
  std::vector<math::CatenarySegment> out;
  auto add_piece = [&](double from, double to, const line::HermiteElementData& element) {
    if (!(to > from)) return;
    const bool dry = height(0.5 * (from + to)) > 0.0;
    const double w = element.submerged_weight + (dry ? element.buoyancy_per_length : 0.0);
    out.push_back({to - from, element.params.axial_stiffness, w});
  };
  int e = 0;
  while (e < line.element_count()) {
    int last = e;  // the section's last element
    while (last + 1 < line.element_count() && elements[last + 1].section == elements[e].section) ++last;
    double start = arc[e];
    for (int k = e; k <= last; ++k) {
      const double z0 = height(arc[k]), z1 = height(arc[k + 1]);
      if ((z0 > 0.0) == (z1 > 0.0)) continue;
      const math::RootResult root = math::find_bracketed_root(
          [&](double s) { return math::ValueAndSlope{height(s), NAN}; }, arc[k], arc[k + 1], NAN);
      add_piece(start, root.x, elements[e]);
      start = root.x;
    }
    add_piece(start, arc[last + 1], elements[e]);
    e = last + 1;
  }
  return out;
}

bool same_pieces(const std::vector<math::CatenarySegment>& a, const std::vector<math::CatenarySegment>& b,
                 double tolerance) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::abs(a[k].length - b[k].length) > tolerance || a[k].submerged_weight != b[k].submerged_weight)
      return false;
  return true;
}

}  // namespace

Eigen::VectorXd hermite_catenary_seed(const line::HermiteLine& line, const Vector3d& r_a,
                                      const Vector3d& r_b, std::string* seed_regime) {
  const auto& elements = line.elements();
  math::CatenaryProblem problem;
  problem.name = line.name();
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const line::HermiteElementData& element = elements[e];
    if (e == 0 || element.section != elements[e - 1].section)
      problem.segments.push_back({0.0, element.params.axial_stiffness, element.submerged_weight});
    problem.segments.back().length += element.params.unstretched_length;
  }
  // The chord's vertical plane, in the anchor frame: x from End B toward End A, z up.
  Vector3d horizontal(r_a.x() - r_b.x(), r_a.y() - r_b.y(), 0.0);
  problem.horizontal_span = horizontal.norm();
  horizontal = problem.horizontal_span > 0.0 ? Vector3d(horizontal / problem.horizontal_span)
                                             : Vector3d::UnitX();
  problem.vertical_rise = r_a.z() - r_b.z();
  problem.anchor_on_seabed = end_b_on_seabed(line, r_b);
  math::CatenarySolution solution = math::solve_catenary(problem);
  math::CatenaryProfile profile(problem, solution);
  // A line above the still waterline carries its dry weight there (the static solve recovers
  // that buoyancy): the sections are split where the profile crosses z = 0 and re-solved.
  for (int pass = 0; pass < kSeedWaterlinePasses; ++pass) {
    std::vector<math::CatenarySegment> split = split_at_waterline(line, profile, r_b.z());
    if (same_pieces(split, problem.segments, 1e-9 * line.unstretched_length())) break;  // wholly below: as it was
    problem.segments = std::move(split);
    solution = math::solve_catenary(problem);
    profile = math::CatenaryProfile(problem, solution);
  }
  if (seed_regime) *seed_regime = std::string("catenary (") + math::regime_name(solution.regime) + ")";

  Eigen::VectorXd q(line.dof_count());
  const auto& arc = line.node_arc_length();
  for (int i = 0; i < line.node_count(); ++i) {
    const double s = std::min(arc[i], profile.length());
    const math::CatenaryPoint point = profile.at(s);
    q.segment<3>(6 * i) = r_b + point.x * horizontal + point.z * Vector3d::UnitZ();
    const line::HermiteElementData& element = elements[std::min(i, line.element_count() - 1)];
    // Along the arc (End A toward End B) the line runs against its tension's pull toward End A.
    Vector3d direction = -(point.horizontal_tension * horizontal + point.vertical_tension * Vector3d::UnitZ());
    if (!(direction.norm() > 1e-12 * std::max(1.0, point.tension))) direction = -horizontal;
    q.segment<3>(6 * i + 3) =
        (1.0 + point.tension / element.params.axial_stiffness) * direction.normalized();
  }
  // The end positions exactly (the profile closes to round-off).
  q.segment<3>(0) = r_a;
  q.segment<3>(6 * (line.node_count() - 1)) = r_b;
  return q;
}

HermiteCableStatics solve_hermite_cable_statics(const line::HermiteLine& line, const Vector3d& r_a,
                                                const Vector3d& r_b,
                                                const HermiteCableStaticsSettings& settings,
                                                MessageSink* messages) {
  HermiteCableStatics out;
  out.q = hermite_catenary_seed(line, r_a, r_b, &out.seed);
  const line::HermiteDofMap map(line.node_count(), true, true, settings.connections, line.name());
  map.project(out.q);  // a Rigid end's tangent on its ray from the start
  const double static_tolerance = std::min(1e-6, settings.dynamic_tolerance);

  // Step 2: lambda from a bending length of a quarter of the shortest element up to 1.
  double lambda = 1.0;
  for (const auto& element : line.elements()) {
    const double quarter = 0.25 * element.params.unstretched_length;
    const double w = std::abs(element.submerged_weight);
    if (w > 0.0) lambda = std::min(lambda, quarter * quarter * quarter * w / element.params.bending_stiffness);
  }
  HermiteMinimiserSettings stage_settings;
  stage_settings.max_iterations = settings.max_stage_iterations;
  stage_settings.tolerance = kFloorSuspended;
  line::HermiteStaticOptions options;
  options.buoyancy_recovery = true;  // the deck waterline z = 0 (spec "Buoyancy and wetting")
  double growth = settings.continuation_growth;
  double accepted_lambda = 0.0;  // the last stage that converged (0: none yet)
  bool first = true;
  while (true) {
    options.bending_factor = lambda;
    const bool last_stage = lambda >= 1.0;
    stage_settings.tolerance = last_stage ? static_tolerance : kFloorSuspended;
    Eigen::VectorXd trial = out.q;
    const HermiteMinimiserResult stage = minimise_hermite_energy(line, trial, map, options, stage_settings);
    out.iterations += stage.iterations;
    ++out.stages;
    out.residual_norm = stage.residual_norm;
    const bool jumped = !first && largest_node_move(line, trial, out.q) > kLargestStageJump * line.unstretched_length();
    const double floor = count_grounded(line, trial) > 0 ? kFloorGrounded : kFloorSuspended;
    const bool acceptable = stage.converged || (last_stage && stage.residual_norm <= floor);
    if (acceptable && !jumped) {
      out.q = trial;
      if (last_stage) {
        out.accepted_tolerance = stage.converged ? static_tolerance : floor;
        if (!stage.converged && messages)
          messages->warning(line.name() + ": static residual floor " + format_value(stage.residual_norm) +
                            " above the static tolerance, accepted at " + format_value(floor));
        break;
      }
      first = false;
      accepted_lambda = lambda;
      lambda = std::min(1.0, lambda * growth);
      continue;
    }
    if (first && !last_stage) {
      // A first stage that does not converge is restarted at full EI (spec step 2).
      lambda = 1.0;
      first = false;
      continue;
    }
    if (accepted_lambda > 0.0 && growth > 1.2) {
      // Retry the stage at a smaller step from the last accepted lambda.
      growth = std::sqrt(growth);
      lambda = std::min(1.0, accepted_lambda * growth);
      continue;
    }
    throw ConvergenceError(line.name(), "static equilibrium",
                           "the continuation in EI stalled at lambda = " + format_value(lambda) +
                               " with residual " + format_value(stage.residual_norm),
                           format_value(stage.residual_norm));
  }

  // Step 4: the physical-branch audit.
  if (!tangent_positive_definite(line, out.q, map, options))
    throw AdmissibilityError(line.name(), "static equilibrium",
                             "is unstable: the tangent is not positive definite", "");
  for (int e = 0; e < line.element_count(); ++e) {
    const double L0 = line.elements()[e].params.unstretched_length;
    out.largest_fold = std::max(
        out.largest_fold, L0 * line::hermite_peak_curvature(line.element_dofs(out.q, e), L0).value);
  }
  if (out.largest_fold > kFoldLimit)
    throw AdmissibilityError(line.name(), "static equilibrium",
                             "is folded: an element turns by L0 kappa above 0.7", format_value(out.largest_fold));
  require_no_self_contact(line, out.q);

  out.node_curvature = line.node_curvature(out.q);
  out.element_mean_axial_force = line.element_mean_axial_force(out.q);
  out.most_compressive_mean = HUGE_VAL;
  const auto& elements = line.elements();
  for (int e = 0; e < line.element_count(); ++e) {
    double sum = 0.0, length = 0.0;
    for (int k = std::max(0, e - 1); k <= std::min(line.element_count() - 1, e + 1); ++k) {
      sum += out.element_mean_axial_force[k] * elements[k].params.unstretched_length;
      length += elements[k].params.unstretched_length;
    }
    out.most_compressive_mean = std::min(out.most_compressive_mean, sum / length);
  }
  out.grounded_nodes = count_grounded(line, out.q);

  Eigen::VectorXd residual(line.dof_count());
  line.evaluate_static(out.q, options, residual, nullptr, map);
  const int last = line.node_count() - 1;
  out.end_a_force = -residual.segment<3>(0);
  out.end_b_force = -residual.segment<3>(6 * last);
  out.end_a_moment = map.connection_moment(out.q, residual, 0);
  out.end_b_moment = map.connection_moment(out.q, residual, 1);
  if (messages)
    messages->info(line.name() + ": Hermite static equilibrium from the " + out.seed + " seed (" +
                   std::to_string(out.stages) + " stages, " + std::to_string(out.iterations) +
                   " iterations)");
  return out;
}

}  // namespace cabledyn::statics
