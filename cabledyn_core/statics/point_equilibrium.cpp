#include "cabledyn_core/statics/point_equilibrium.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::statics {
namespace {

constexpr double kGrowth = 2.0;

int largest_entry(const Eigen::VectorXd& r) {
  int k = 0;
  r.cwiseAbs().maxCoeff(&k);
  return k;
}

// The Newton step, or where even the difference Jacobian is singular a step along the net
// force scaled by the lines' axial stiffness (a dead-band step): a point hanging at the end of
// a line whose chord is within w L^2 / 2EA of its unstretched length, or on a slack line, sits
// where its force does not change with its position, and the line tightens just beyond.
struct Step {
  Eigen::VectorXd x;
  bool dead_band{false};
};

Step newton_step(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& residual, double stiffness) {
  const Eigen::FullPivLU<Eigen::MatrixXd> lu = jacobian.fullPivLu();
  if (lu.rank() < jacobian.rows() && stiffness > 0.0) return {residual / stiffness, true};
  return {lu.solve(-residual), false};
}

struct Iterate {
  Eigen::VectorXd x;
  PointSystemEvaluation eval;
};

// The evaluation with the Jacobian the solver uses: analytic, or central differences. A
// singular analytic Jacobian also takes differences: a line whose chord is exactly its
// unstretched length has a slack element whose condensed stiffness vanishes along the chord,
// although the line tightens at once on one side (a point hanging straight down at the end of
// its line), and the one-sided stiffness only shows in a difference.
PointSystemEvaluation evaluate_with_jacobian(PointSystem& system, const Eigen::VectorXd& x, bool& used_difference) {
  PointSystemEvaluation eval = system.evaluate(x);
  if (eval.analytic && eval.jacobian.size() > 0 && eval.jacobian.fullPivLu().rank() < eval.jacobian.rows())
    eval.analytic = false;
  if (!eval.analytic) {
    eval.jacobian = difference_jacobian(system, x, 1e-6 * system.length_scale());
    used_difference = true;
  }
  return eval;
}

// The trust-region iteration of the spec. Returns true when converged; x and eval then hold
// the accepted state.
bool trust_region(PointSystem& system, Iterate& it, const PointEquilibriumSettings& settings,
                  int& iterations, bool& used_difference, std::string& reason) {
  const auto converged = [&](const PointSystemEvaluation& e) {
    return e.residual.lpNorm<Eigen::Infinity>() <= settings.tolerance * e.force_scale;
  };
  if (converged(it.eval)) return true;
  Step step = newton_step(it.eval.jacobian, it.eval.residual, system.stiffness_scale());
  double radius = step.x.norm();  // the first trust radius is the first Newton step
  // Consecutive dead-band steps double: the point crosses a slack band of any width in a few
  // steps, and the first step past it is taken by the valley rule.
  double dead_band_growth = 1.0;
  for (; iterations < settings.trust_region_iterations; ++iterations) {
    // A zero step (a residual in the Jacobian's null space) would be "accepted" by the valley
    // rule forever without moving.
    if (!step.x.allFinite() || step.x.norm() == 0.0) {
      reason = "the Jacobian is singular";
      return false;
    }
    Eigen::VectorXd trial_step = step.dead_band ? Eigen::VectorXd(dead_band_growth * step.x) : step.x;
    if (trial_step.norm() > radius) trial_step *= radius / trial_step.norm();
    const Eigen::VectorXd x_trial = it.x + trial_step;
    bool accepted = false;
    PointSystemEvaluation trial;
    Step next_step;
    try {
      trial = evaluate_with_jacobian(system, x_trial, used_difference);
      next_step = newton_step(trial.jacobian, trial.residual, system.stiffness_scale());
      const double current = it.eval.residual.norm(), reached = trial.residual.norm();
      const bool lower = reached < current;
      // Through a dead band the force stays as it was: moving along it is progress.
      const bool level = step.dead_band && reached <= current;
      const bool valley = next_step.x.allFinite() && next_step.x.norm() <= 0.5 * trial_step.norm();
      accepted = trial.residual.allFinite() && (lower || level || valley);
    } catch (const Error& error) {
      reason = error.what();
    }
    if (accepted) {
      system.accept();  // the differences (residual_at) left the trial of x_trial in place
      it.x = x_trial;
      it.eval = std::move(trial);
      if (converged(it.eval)) {
        ++iterations;
        return true;
      }
      dead_band_growth = step.dead_band && next_step.dead_band ? 2.0 * dead_band_growth : 1.0;
      radius = std::max(radius, kGrowth * trial_step.norm());
      step = next_step;
    } else {
      if (step.dead_band) dead_band_growth = 1.0;
      radius = 0.5 * trial_step.norm();
      if (radius <= 1e-14 * (1.0 + it.x.lpNorm<Eigen::Infinity>())) {
        reason = "the trust radius collapsed (" + (reason.empty() ? std::string("no step lowers the residual") : reason) + ")";
        return false;
      }
    }
  }
  reason = "the trust region did not converge in " + std::to_string(settings.trust_region_iterations) + " iterations";
  return false;
}

}  // namespace

Eigen::MatrixXd difference_jacobian(PointSystem& system, const Eigen::VectorXd& x, double h) {
  const int n = static_cast<int>(x.size());
  Eigen::MatrixXd jacobian(n, n);
  Eigen::VectorXd probe = x;
  for (int k = 0; k < n; ++k) {
    probe[k] = x[k] + h;
    const Eigen::VectorXd plus = system.residual_at(probe);
    probe[k] = x[k] - h;
    const Eigen::VectorXd minus = system.residual_at(probe);
    probe[k] = x[k];
    jacobian.col(k) = (plus - minus) / (2.0 * h);
  }
  return jacobian;
}

PointEquilibriumResult solve_point_equilibrium(PointSystem& system, const Eigen::VectorXd& x0,
                                               const PointEquilibriumSettings& settings) {
  PointEquilibriumResult result;
  bool used_difference = false;
  Iterate it{x0, evaluate_with_jacobian(system, x0, used_difference)};
  system.accept();
  int iterations = 0;
  std::string reason;
  bool ok = false;
  if (settings.trust_region_iterations > 0) {
    ok = trust_region(system, it, settings, iterations, used_difference, reason);
    result.solver = "trust-region Newton";
  } else {
    reason = "the trust region was skipped";
  }
  if (!ok && settings.use_kinsol) {
    // KINSOL's tolerance is absolute: the force scale of the start may be far from that of the
    // balance (an overstretched first guess), so a pass ending above the relative tolerance at
    // its own scale is repeated from there.
    std::string kinsol_reason;
    for (int pass = 0; pass < 3 && !ok; ++pass) {
      Eigen::VectorXd x = it.x;
      int kinsol_iterations = 0;
      kinsol_reason.clear();
      const double tolerance = settings.tolerance * it.eval.force_scale;
      const bool converged = solve_point_equilibrium_kinsol(system, x, tolerance, settings.kinsol_iterations,
                                                            kinsol_iterations, kinsol_reason);
      iterations += kinsol_iterations;
      if (!converged) break;
      it.x = x;
      it.eval = evaluate_with_jacobian(system, x, used_difference);
      system.accept();
      result.solver = "KINSOL";
      ok = it.eval.residual.lpNorm<Eigen::Infinity>() <= settings.tolerance * it.eval.force_scale;
    }
    reason += "; KINSOL: " + (kinsol_reason.empty() ? std::string("converged") : kinsol_reason);
  }
  result.x = it.x;
  result.residual_norm = it.eval.residual.lpNorm<Eigen::Infinity>();
  result.force_scale = it.eval.force_scale;
  result.iterations = iterations;
  result.difference_jacobian = used_difference;
  const int worst = largest_entry(it.eval.residual);
  if (!ok && result.residual_norm > settings.fail_tolerance * result.force_scale) {
    throw ConvergenceError(system.object_name(worst), "static force balance",
                           "was not found: residual " + format_value(result.residual_norm) +
                               " N against a force scale of " + format_value(result.force_scale) + " N (" +
                               reason + ")");
  }
  // Stability: the symmetric part of the stiffness -dR/dx is positive semi-definite.
  const Eigen::MatrixXd stiffness = -0.5 * (it.eval.jacobian + it.eval.jacobian.transpose());
  const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(stiffness).eigenvalues();
  result.min_stiffness_eigenvalue = eigenvalues.minCoeff();
  const double magnitude = std::max(eigenvalues.cwiseAbs().maxCoeff(), 1e-300);
  if (result.min_stiffness_eigenvalue < -1e-8 * magnitude) {
    throw AdmissibilityError(system.object_name(worst), "static force balance",
                             "is unstable: the stiffness has a negative eigenvalue",
                             format_value(result.min_stiffness_eigenvalue) + " N/m");
  }
  return result;
}

}  // namespace cabledyn::statics
