#include "cabledyn_core/statics/hermite_static_route.hpp"

#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/band_cholesky.hpp"
#include "cabledyn_core/math/band_matrix.hpp"
#include "cabledyn_core/statics/hermite_minimiser.hpp"

namespace cabledyn::statics::detail {
namespace {

using Eigen::Vector3d;

// A stage moving any node further than this fraction of the line is retried at a smaller step.
constexpr double kLargestStageJump = 0.05;
// Residual floors accepted after the polish (spec step 3): off and on the seabed.
constexpr double kFloorSuspended = 1e-6;
constexpr double kFloorGrounded = 1e-5;
// The audit's fold limit L0 kappa (spec step 4).
constexpr double kFoldLimit = 0.7;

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
// Returns the error text, empty when clear.
std::string self_contact(const line::HermiteLine& line, const Eigen::VectorXd& q, double& gap_out) {
  const auto& arc = line.node_arc_length();
  const auto& elements = line.elements();
  auto diameter = [&](int node) { return elements[std::min(node, line.element_count() - 1)].diameter; };
  for (int i = 0; i < line.node_count(); ++i)
    for (int j = i + 1; j < line.node_count(); ++j) {
      const double reach = 0.5 * (diameter(i) + diameter(j));
      if (arc[j] - arc[i] <= 4.0 * reach) continue;
      const double gap = (q.segment<3>(6 * i) - q.segment<3>(6 * j)).norm();
      if (gap < reach) {
        gap_out = gap;
        return "is in self-contact: nodes " + std::to_string(i) + " and " + std::to_string(j) +
               " are closer than their diameters";
      }
    }
  return {};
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

template <class E>
RouteAttempt failed(RouteFailure failure, E error, Eigen::VectorXd last, int iterations) {
  RouteAttempt attempt;
  attempt.failure = failure;
  attempt.reason = error.what();
  attempt.error = std::make_exception_ptr(std::move(error));
  attempt.last_state = std::move(last);
  attempt.iterations = iterations;
  return attempt;
}

}  // namespace

const char* failure_name(RouteFailure failure) {
  switch (failure) {
    case RouteFailure::kNone: return "converged";
    case RouteFailure::kContinuation: return "the continuation in EI stalled";
    case RouteFailure::kBudget: return "the continuation ran out of its iteration budget";
    case RouteFailure::kPolish: return "the polish did not converge";
    case RouteFailure::kFold: return "an element is folded (L0 kappa > 0.7)";
    case RouteFailure::kUnstable: return "the equilibrium is unstable";
    case RouteFailure::kSelfContact: return "the equilibrium is in self-contact";
    case RouteFailure::kElement: return "an element refused the state";
  }
  return "failed";
}

std::vector<double> three_element_means(const line::HermiteLine& line, const std::vector<double>& element_force) {
  const auto& elements = line.elements();
  const int count = line.element_count();
  std::vector<double> means(count, 0.0);
  for (int e = 0; e < count; ++e) {
    double sum = 0.0, length = 0.0;
    for (int k = std::max(0, e - 1); k <= std::min(count - 1, e + 1); ++k) {
      sum += element_force[k] * elements[k].params.unstretched_length;
      length += elements[k].params.unstretched_length;
    }
    means[e] = sum / length;
  }
  return means;
}

RouteAttempt run_route(const line::HermiteLine& line, const Vector3d& r_a, const Vector3d& r_b,
                       const HermiteCableStaticsSettings& settings, const RouteStart& start) {
  HermiteCableStatics out;
  if (start.state) {
    out.q = *start.state;
    out.seed = "given state";
  } else {
    out.q = hermite_catenary_seed(line, r_a, r_b, &out.seed);
  }
  const line::HermiteDofMap map(line.node_count(), true, true, settings.connections, line.name());
  map.project(out.q);  // a Rigid end's tangent on its ray from the start
  const double static_tolerance = std::min(1e-6, settings.dynamic_tolerance);

  // Step 2: lambda from a bending length of a quarter of the shortest element up to 1; a given
  // state is polished at full EI.
  double lambda = 1.0;
  if (!start.state)
    for (const auto& element : line.elements()) {
      const double quarter = 0.25 * element.params.unstretched_length;
      const double w = std::abs(element.submerged_weight);
      if (w > 0.0) lambda = std::min(lambda, quarter * quarter * quarter * w / element.params.bending_stiffness);
    }
  HermiteMinimiserSettings stage_settings;
  line::HermiteStaticOptions options;
  options.buoyancy_recovery = true;  // the deck waterline z = 0 (spec "Buoyancy and wetting")
  double growth = settings.continuation_growth;
  double accepted_lambda = 0.0;  // the last stage that converged (0: none yet)
  bool first = !start.state;
  try {
    while (true) {
      options.bending_factor = lambda;
      const bool last_stage = lambda >= 1.0;
      stage_settings.tolerance = last_stage ? static_tolerance : kFloorSuspended;
      stage_settings.max_iterations = settings.max_stage_iterations;
      if (start.iteration_budget > 0) {
        const long left = start.iteration_budget - out.iterations;
        if (left <= 0)
          return failed(RouteFailure::kBudget,
                        ConvergenceError(line.name(), "static equilibrium",
                                         "the continuation in EI ran out of its iteration budget (" +
                                             std::to_string(start.iteration_budget) + " iterations on " +
                                             std::to_string(line.element_count()) + " elements) at lambda = " +
                                             format_value(lambda)),
                        out.q, out.iterations);
        stage_settings.max_iterations = static_cast<int>(std::min<long>(stage_settings.max_iterations, left));
      }
      Eigen::VectorXd trial = out.q;
      const HermiteMinimiserResult stage = minimise_hermite_energy(line, trial, map, options, stage_settings);
      out.iterations += stage.iterations;
      ++out.stages;
      out.residual_norm = stage.residual_norm;
      const bool jumped =
          !first && !start.state && largest_node_move(line, trial, out.q) > kLargestStageJump * line.unstretched_length();
      const double floor = count_grounded(line, trial) > 0 ? kFloorGrounded : kFloorSuspended;
      const bool acceptable = stage.converged || (last_stage && stage.residual_norm <= floor);
      if (acceptable && !jumped) {
        out.q = trial;
        if (last_stage) {
          out.accepted_tolerance = stage.converged ? static_tolerance : floor;
          if (!stage.converged)
            out.notes.push_back(line.name() + ": static residual floor " + format_value(stage.residual_norm) +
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
      const bool budget_spent = start.iteration_budget > 0 && out.iterations >= start.iteration_budget;
      const RouteFailure failure =
          budget_spent ? RouteFailure::kBudget : (last_stage ? RouteFailure::kPolish : RouteFailure::kContinuation);
      const std::string what = start.state ? "the polish at full EI did not converge"
                                           : "the continuation in EI stalled at lambda = " + format_value(lambda);
      return failed(failure,
                    ConvergenceError(line.name(), "static equilibrium",
                                     what + " with residual " + format_value(stage.residual_norm) + " on " +
                                         std::to_string(line.element_count()) + " elements",
                                     format_value(stage.residual_norm)),
                    out.q, out.iterations);
    }
  } catch (const AdmissibilityError& error) {
    return failed(RouteFailure::kElement, error, out.q, out.iterations);
  }

  out.node_curvature = line.node_curvature(out.q);
  out.element_mean_axial_force = line.element_mean_axial_force(out.q);
  for (int e = 0; e < line.element_count(); ++e) {
    const double L0 = line.elements()[e].params.unstretched_length;
    out.largest_fold = std::max(out.largest_fold,
                                L0 * line::hermite_peak_curvature(line.element_dofs(out.q, e), L0).value);
  }
  if (start.audit) {
    // Step 4: the physical-branch audit.
    if (!tangent_positive_definite(line, out.q, map, options))
      return failed(RouteFailure::kUnstable,
                    AdmissibilityError(line.name(), "static equilibrium",
                                       "is unstable: the tangent is not positive definite", ""),
                    out.q, out.iterations);
    if (out.largest_fold > kFoldLimit)
      return failed(RouteFailure::kFold,
                    AdmissibilityError(line.name(), "static equilibrium",
                                       "is folded: an element turns by L0 kappa above 0.7 on " +
                                           std::to_string(line.element_count()) + " elements",
                                       format_value(out.largest_fold)),
                    out.q, out.iterations);
    double gap = 0.0;
    const std::string contact = self_contact(line, out.q, gap);
    if (!contact.empty())
      return failed(RouteFailure::kSelfContact,
                    AdmissibilityError(line.name(), "static equilibrium", contact, format_value(gap)), out.q,
                    out.iterations);
  }

  const std::vector<double> means = three_element_means(line, out.element_mean_axial_force);
  out.most_compressive_mean = *std::min_element(means.begin(), means.end());
  out.grounded_nodes = count_grounded(line, out.q);

  Eigen::VectorXd residual(line.dof_count());
  options.bending_factor = 1.0;
  line.evaluate_static(out.q, options, residual, nullptr, map);
  const int last = line.node_count() - 1;
  out.end_a_force = -residual.segment<3>(0);
  out.end_b_force = -residual.segment<3>(6 * last);
  out.end_a_moment = map.connection_moment(out.q, residual, 0);
  out.end_b_moment = map.connection_moment(out.q, residual, 1);
  RouteAttempt attempt;
  attempt.iterations = out.iterations;
  attempt.solution = std::move(out);
  return attempt;
}

}  // namespace cabledyn::statics::detail
