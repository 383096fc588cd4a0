// Implicit generalised-alpha stepping of one EI = 0 line with both ends prescribed.
// spec: "Time integration" (EI = 0 parts: Newmark predictor, Armijo line search on
// 1/2 ||G||^2, the two near-tolerance acceptance rules, the initial acceleration, step
// recovery by halving), "Tension and coupled loads".
//
// The stepper owns only workspace (sized once, so a step allocates nothing); the committed
// state is the caller's TensionLineState, which a step never modifies unless it succeeds.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/dynamics/generalised_alpha.hpp"
#include "cabledyn_core/env/fluid_field.hpp"
#include "cabledyn_core/line/tension_line.hpp"
#include "cabledyn_core/math/band_lu.hpp"
#include "cabledyn_core/math/band_matrix.hpp"

namespace cabledyn::dynamics {

/// Motion of one prescribed end (global frame).
struct EndMotion {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};
  Eigen::Vector3d acceleration{Eigen::Vector3d::Zero()};
};

/// Both ends: a is End A (node 0), b is End B (the last node). end_a_element: the commanded
/// unstretched length and rate of the End-A element at the same time (CONTROL; EI = 0 lines).
struct EndMotions {
  EndMotion a, b;
  line::ElementLength end_a_element{};
};

/// Linear interpolation of both ends' position, velocity and acceleration (s in [0, 1]), and
/// of the End-A element's commanded length and rate when both motions command it.
EndMotions interpolate(const EndMotions& start, const EndMotions& end, double s);

/// The committed state of a line: positions, velocities, accelerations of every node, and the
/// anchors of the seabed friction springs. Everything a restart needs (dynamics/line_state_io).
struct TensionLineState {
  Eigen::VectorXd q, v, a;
  /// Horizontal anchor (x, y) of every node's friction spring (2 n); empty when the line has
  /// no seabed friction. Rolled back with the rest of the state by a failed or halved step.
  Eigen::VectorXd friction_anchors{};
  /// The End-A element's commanded length and rate at this state (not controlled: meshed).
  /// A step blends it with the commanded one at the alpha level; outside a step the model
  /// keeps the line's own End-A length equal to its committed state's.
  line::ElementLength end_a_element{};
};

/// The End-A element at a step's alpha level: the committed length (the line's own when the
/// committed state is not controlled) and the commanded next one blended with alpha_f, the
/// rates likewise, as the positions and velocities are. Not controlled when next is not.
line::ElementLength alpha_level_element(const line::TensionLine& line, const GeneralisedAlpha& scheme,
                                        const line::ElementLength& committed, const line::ElementLength& next);

/// Copies every vector of a state into one of the same sizes (no allocation then).
void assign_state(const TensionLineState& from, TensionLineState& to);

struct NewtonSettings {
  double relative_tolerance{1e-8};
  double absolute_tolerance{1e-14};
  int max_iterations{30};
  int max_backtracks{12};
};

/// How one attempt at one step ended.
struct StepOutcome {
  bool converged{false};
  bool near_tolerance{false};  ///< accepted by one of the two near-tolerance rules
  int iterations{0};
  double residual_norm{0.0};   ///< final ||G_f||_inf, N
  double force_scale{0.0};     ///< the scale the relative tolerance refers to, N
};

/// How a step with recovery ended.
struct AdvanceReport {
  bool converged{false};
  int iterations{0};        ///< Newton iterations over all attempts
  int max_depth{0};         ///< deepest halving used (0: the full step converged)
  double residual_norm{0.0};
  double force_scale{0.0};
};

/// Throws ConvergenceError naming the line, the interval and the last residual unless the
/// report says the interval converged (the named error that ends a run whose recovery failed).
void require_converged(const AdvanceReport& report, const std::string& line_name, double t,
                       double dt);

/// What recovery did over a run: the run summary's figures.
struct RecoveryStats {
  long steps{0};                 ///< calls of advance()
  long subdivided_intervals{0};  ///< intervals that needed halving
  int deepest_halving{0};        ///< largest halving depth used (1: dt/2, ..., 6: dt/64)
  long unconverged_intervals{0};  ///< intervals even halving could not complete
};

/// Reaction of the line at its two ends, -(M a + f_int - f_ext) at the end DOFs (the force the
/// line exerts on whatever holds the ends), and its derivatives with the interior condensed.
struct EndLoads {
  Eigen::Matrix<double, 6, 1> force{Eigen::Matrix<double, 6, 1>::Zero()};  ///< [A; B], N
  Eigen::Matrix<double, 6, 6> d_dq{Eigen::Matrix<double, 6, 6>::Zero()};   ///< N/m
  Eigen::Matrix<double, 6, 6> d_dv{Eigen::Matrix<double, 6, 6>::Zero()};   ///< N s/m
  Eigen::Matrix<double, 6, 6> d_da{Eigen::Matrix<double, 6, 6>::Zero()};   ///< kg
};

class TensionLineStepper {
 public:
  /// fluid may be null (still water). hydrodynamics false removes all fluid loads (a vacuum).
  TensionLineStepper(const line::TensionLine& line, GeneralisedAlpha scheme,
                     NewtonSettings settings, const env::FluidField* fluid, bool hydrodynamics);

  /// Sets the end nodes to the prescribed motion and solves the initial acceleration
  /// M_ff a_f = f_f - M_fp a_p at time t. A line with friction whose state has no anchors gets
  /// them at its node positions (springs at rest, spec: statics without current); anchors
  /// given (from the statics in a current) are kept. Throws ConvergenceError naming the line
  /// if the mass matrix cannot be factorised, InputError if the anchors have the wrong size.
  void initialize(TensionLineState& state, const EndMotions& ends, double t);

  /// Replaces the fluid the dynamics read (a host-sampled field switched on before the first
  /// step); null is still water. Call initialize() again before stepping.
  void set_fluid(const env::FluidField* fluid) noexcept { fluid_ = fluid; }

  /// One attempt at the step t -> t + dt with the ends at their t + dt motion. Writes the
  /// result into next (always: the last iterate when it did not converge), its friction
  /// anchors return-mapped at that state. No allocation.
  StepOutcome step(const TensionLineState& committed, double t, double dt,
                   const EndMotions& ends_next, TensionLineState& next);

  /// The step t -> t + dt with recovery: a stalled step is re-advanced as two half steps,
  /// recursively down to dt/64, with the end motion interpolated linearly between the
  /// interval's start and target. If the halves do not complete the interval, the full step
  /// is re-run and its last iterate returned unconverged. state is replaced only by a
  /// completed interval (or that last iterate); no partly subdivided state is returned.
  AdvanceReport advance(TensionLineState& state, double t, double dt,
                        const EndMotions& ends_start, const EndMotions& ends_next);

  /// Reaction at both ends of the state at time t (inertia included).
  Eigen::Matrix<double, 6, 1> end_reactions(const TensionLineState& state, double t);

  /// The line-end forces without the end nodes' inertia (FairTen and AnchTen are their
  /// magnitudes), and each element's tension; see docs/conventions.md "Tension".
  void tensions(const TensionLineState& state, double t, Eigen::Matrix<double, 6, 1>& end_force,
                std::vector<double>& element_tension);

  /// End reactions with their analytic derivatives, interior DOFs statically condensed:
  /// d/dq from the stiffness, d/dv from the damping, d/da = -(M_cc - M_cf M_ff^-1 M_fc).
  /// Allocates (it is not a step operation).
  EndLoads end_loads_with_derivatives(const TensionLineState& state, double t);

  const RecoveryStats& recovery_stats() const noexcept { return stats_; }
  const line::TensionLine& line() const noexcept { return line_; }
  const GeneralisedAlpha& scheme() const noexcept { return scheme_; }

 private:
  void set_ends(const EndMotions& ends, TensionLineState& state) const;
  void sample_fluid(const Eigen::VectorXd& q, double t);
  /// residual_ at a state (no tangent), the fluid sampled at its positions at time t.
  void evaluate_residual(const line::LineKinematicsView& state, const Eigen::VectorXd& anchors,
                         const line::ElementLength& end_a_element, double t,
                         std::span<double> element_tension);
  /// The friction of an evaluation with these anchors (none if the line has no friction).
  line::FrictionEvaluation friction_of(const Eigen::VectorXd& anchors) const;
  AdvanceReport advance_interval(const TensionLineState& start, double t, double dt,
                                 const EndMotions& ends_start, const EndMotions& ends_next,
                                 int depth, TensionLineState& result);
  double free_residual_norm() const;

  static constexpr int kMaxHalvingDepth = 6;  // down to dt/64

  const line::TensionLine& line_;
  GeneralisedAlpha scheme_;
  NewtonSettings settings_;
  const env::FluidField* fluid_;
  bool hydrodynamics_;
  std::vector<int> interior_map_;
  int free_dofs_;

  // Workspace, sized once.
  math::BandMatrix tangent_;
  math::BandLu lu_;
  line::LineKinematics alpha_;  // the alpha-level state handed to the line
  Eigen::VectorXd q_next_, v_next_, a_next_, residual_, rhs_, delta_, q_trial_;
  std::vector<env::FluidSample> fluid_samples_;
  std::vector<double> element_tension_;
  std::array<TensionLineState, kMaxHalvingDepth + 2> halving_buffers_;
  RecoveryStats stats_;
};

}  // namespace cabledyn::dynamics
