// The static force balance of the free points of a line system. spec: "Static equilibrium"
// (Connect and Free points placed at their force balance) and "Rigid-body initial condition"
// with points as the only unknowns: a trust-region Newton iteration on the point positions
// whose first radius is the first Newton step; a step is accepted when it lowers the residual
// or when the Newton step from the trial point is at most half the current one (the
// curved-valley rule); convergence below 1e-9 of the largest weight or line force; the
// symmetric part of the stiffness -dR/dx must be positive semi-definite. KINSOL (SUNDIALS,
// statics/point_kinsol.cpp) is the fallback where the trust region fails.
//
// The solver knows nothing of lines or points: a PointSystem evaluates the residual (the
// line re-solves happen behind it) and its Jacobian.
#pragma once

#include <string>

#include <Eigen/Core>

namespace cabledyn::statics {

/// One evaluation of the system at x.
struct PointSystemEvaluation {
  Eigen::VectorXd residual;  ///< net force on every free point (3 per point), N
  /// dR/dx (N/m): analytic (the condensed line stiffness) unless analytic is false, when the
  /// solver takes central differences of residual_at() instead (a slack line).
  Eigen::MatrixXd jacobian;
  bool analytic{true};
  /// Largest weight or line force at x (N): the scale of the convergence test.
  double force_scale{0.0};
};

/// The problem the point-equilibrium solvers drive.
class PointSystem {
 public:
  virtual ~PointSystem() = default;
  virtual int size() const = 0;
  /// Residual and Jacobian at x, the lines re-solved from their accepted shapes; the result
  /// is kept as the trial that accept() commits. May throw an Error (then the trial fails).
  virtual PointSystemEvaluation evaluate(const Eigen::VectorXd& x) = 0;
  /// The residual alone at x (for differences), leaving the trial untouched.
  virtual Eigen::VectorXd residual_at(const Eigen::VectorXd& x) = 0;
  /// Makes the last evaluate() the accepted state (the lines' next warm starts).
  virtual void accept() = 0;
  /// Name of the object owning unknown k, e.g. "point 2".
  virtual std::string object_name(int k) const = 0;
  /// A length scale for the difference steps (m).
  virtual double length_scale() const = 0;
  /// The attached lines' axial stiffness (N/m): where the Jacobian is singular the solver steps
  /// along the residual by residual / stiffness_scale(). Zero disables that step.
  virtual double stiffness_scale() const { return 0.0; }
};

struct PointEquilibriumSettings {
  double tolerance{1e-9};       ///< relative to the largest weight or line force
  double fail_tolerance{1e-6};  ///< a residual above this fraction of the force fails by name
  int trust_region_iterations{200};  ///< 0 skips the trust region (tests force KINSOL)
  int kinsol_iterations{200};
  bool use_kinsol{true};
};

struct PointEquilibriumResult {
  Eigen::VectorXd x;
  double residual_norm{0.0};  ///< ||R||_inf, N
  double force_scale{0.0};
  int iterations{0};
  std::string solver;          ///< "trust-region Newton" or "KINSOL"
  bool difference_jacobian{false};  ///< a central-difference Jacobian was used
  double min_stiffness_eigenvalue{0.0};  ///< of the symmetric part of -dR/dx, N/m
};

/// Drives the system from x0 to its force balance. On success the system's accepted state is
/// the returned x. Throws ConvergenceError naming the object with the largest residual when
/// neither solver converges, AdmissibilityError naming it when the balance is unstable.
PointEquilibriumResult solve_point_equilibrium(PointSystem& system, const Eigen::VectorXd& x0,
                                               const PointEquilibriumSettings& settings = {});

/// Central-difference Jacobian of system.residual_at about x, step h per unknown.
Eigen::MatrixXd difference_jacobian(PointSystem& system, const Eigen::VectorXd& x, double h);

/// The KINSOL fallback: a line-search Newton with a dense Jacobian (analytic, or differences
/// where the evaluation says so). Returns false with the reason when KINSOL fails.
bool solve_point_equilibrium_kinsol(PointSystem& system, Eigen::VectorXd& x, double tolerance,
                                    int max_iterations, int& iterations, std::string& reason);

}  // namespace cabledyn::statics
