// Implicit generalised-alpha stepping of one bending cable (EI > 0) with both end positions
// prescribed and their tangents pinned, on rotational springs or Rigid (spec "End connections
// (Hermite lines)": a Rigid tangent m = s d(t) with s free and the exact rates of d). spec: "Time integration" (the force-blended form, alpha_force_blend
// True by default; the constant-acceleration predictor under the balance test, else Newmark, a
// failed constant-acceleration attempt re-solved from Newmark; the backtracking line search;
// the frozen force scale and the per-DOF norm; the accepted state one Newton correction beyond
// the tolerance), "Adaptive step subdivision" (n = 4, 16, ... substeps with the quintic
// prescribed trajectory, its chord, turn and |m| triggers).
//
// Modified Newton (modified_newton) and the previous step's factor on the constant-
// acceleration branch (quarter-contraction rule, at most three iterations, 0.3 of the
// tolerance, the doubling back-off up to 32 steps) as the spec's "Time integration" gives them.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/dynamics/generalised_alpha.hpp"
#include "cabledyn_core/dynamics/tension_line_stepper.hpp"
#include "cabledyn_core/line/hermite_line.hpp"
#include "cabledyn_core/math/band_lu.hpp"
#include "cabledyn_core/math/band_matrix.hpp"

namespace cabledyn::dynamics {

/// The committed state of a bending cable: q, v, a (6 n each) and the converged force
/// r_n = f_int - f_ext at that state, which the force blend reuses in the next step; on a
/// line with seabed friction the anchors of its friction springs (2 n, x and y per node;
/// line/hermite_friction), empty otherwise.
struct HermiteLineState {
  Eigen::VectorXd q, v, a, force;
  Eigen::VectorXd friction_anchors;
};

/// tensile_safety: off, warn (commit and report the worst event) or error (reject the step).
enum class TensileSafety { kOff, kWarn, kError };

/// The worst compression event the tensile audit saw in warn mode.
struct TensileEvent {
  bool occurred{false};
  double time{0.0};        ///< s, end of the step
  int centre_element{-1};  ///< 0-based
  double mean_force{0.0};  ///< N, the three-element mean
  double threshold{0.0};   ///< N
};

struct HermiteStepperSettings {
  NewtonSettings newton;          ///< dynamic_solver: tolerances, iterations, backtracks
  bool force_blend{true};         ///< alpha_force_blend
  int max_substeps{1024};         ///< recovery_max_substeps (4 .. 65536)
  TensileSafety tensile_safety{TensileSafety::kOff};
  double tensile_strain_tolerance{2e-6};
  /// END CONNECTIONS; their directions are the constant d of an end that does not turn (a
  /// turning end passes its EndDirections to initialize/step/advance).
  line::HermiteEndConnections connections;
  /// modified_newton: reuse the factorised tangent within a step while each iterate cuts the
  /// residual to a quarter of the previous one (rebuilt otherwise; the tolerance is the same).
  bool modified_newton{false};
  /// Start a constant-acceleration step on the previous step's factor, and let a step whose
  /// predictor already meets the tolerance take its last correction on it (standalone runs; a
  /// coupled aggregate factorises every step, because the factor is not checkpointed).
  bool reuse_factor_across_steps{true};
};

/// The quintic (C^2) trajectory through position, velocity and acceleration at both ends of an
/// interval of length T, evaluated at tau in [0, T]: the prescribed motion inside a subdivided
/// interval (spec "Adaptive step subdivision").
EndMotion quintic_motion(const EndMotion& start, const EndMotion& end, double T, double tau);
/// The same quintic on a unit direction and its rates, renormalised (d, d', d'' of the unit
/// vector along the quintic of the components).
line::EndDirection quintic_direction(const line::EndDirection& start, const line::EndDirection& end, double T,
                                     double tau);

/// What a step with subdivision did.
struct HermiteAdvanceReport {
  bool converged{false};
  int iterations{0};    ///< Newton iterations over all attempts
  int substeps{1};      ///< the subdivision that completed the interval (1: none)
  double residual_norm{0.0};
};

class HermiteLineStepper {
 public:
  /// fluid: the field of the drag, fluid inertia and added mass and the free surface of the
  /// buoyancy recovery (null: none of them, the submerged weight on the whole line).
  HermiteLineStepper(const line::HermiteLine& line, GeneralisedAlpha scheme,
                     HermiteStepperSettings settings, const env::FluidField* fluid = nullptr);

  /// Sets the end nodes to the prescribed motion, evaluates the force and solves the initial
  /// acceleration M_ff a_f = -(r_f + M_fp a_p) at time t. On a line with friction, anchors of
  /// the wrong size (none yet) start at rest on the nodes of state.q.
  /// directions: the restrained ends' reference directions at t (null: the settings' constant
  /// ones). A Rigid end's tangent is put on its ray.
  void initialize(HermiteLineState& state, const EndMotions& ends, double t,
                  const line::EndDirections* directions = nullptr);

  /// Replaces the fluid (a host-sampled field switched on before the first step; not null:
  /// pass still water). Call initialize() again before stepping.
  void set_fluid(const env::FluidField* fluid) noexcept {
    fluid_ = fluid;
    load_options_.fluid = fluid;
  }

  /// One attempt at t -> t + dt with the ends at their t + dt motion. Writes the last iterate
  /// into next, and on convergence next's friction anchors return-mapped from committed's
  /// (spec "Seabed contact"). No allocation.
  StepOutcome step(const HermiteLineState& committed, double t, double dt,
                   const EndMotions& ends_next, HermiteLineState& next,
                   const line::EndDirections* directions_next = nullptr);

  /// The step with adaptive subdivision: a failed step, or one that changes an element chord
  /// by more than 20 % of its length, turns a nodal tangent by more than 15 deg or shrinks |m|
  /// below 0.01, is re-advanced as n = 4, 16, ... substeps up to max_substeps with the ends on
  /// the quintic trajectory. state is replaced only by a completed interval.
  HermiteAdvanceReport advance(HermiteLineState& state, double t, double dt,
                               const EndMotions& ends_start, const EndMotions& ends_next,
                               const line::EndDirections* directions_start = nullptr,
                               const line::EndDirections* directions_next = nullptr);

  /// The force the line exerts on its two end supports, -(M a + r) at the end position DOFs
  /// (with inertia), [A; B], N. M is the end elements' mass (structural and added) evaluated
  /// at state.q and time t, so the result is a function of the state alone (a restored state
  /// gives it bit for bit): the step's own mass was held at the step's start.
  Eigen::Matrix<double, 6, 1> end_reactions(const HermiteLineState& state, double t) const;
  /// The line-end forces without the end nodes' inertia: -r at the end position DOFs.
  Eigen::Matrix<double, 6, 1> end_forces(const HermiteLineState& state) const;

  /// The connection moments the line exerts on the objects holding End A and End B, [A; B]
  /// (N m; with the end inertia; zero at a pinned end).
  Eigen::Matrix<double, 6, 1> end_moments(const HermiteLineState& state) const;
  const line::HermiteDofMap& dof_map() const noexcept { return dofs_; }

  /// Kinetic energy 1/2 v^T M v of the structural mass (J).
  double kinetic_energy(const HermiteLineState& state) const;

  const line::HermiteLine& line() const noexcept { return line_; }
  long subdivided_intervals() const noexcept { return subdivided_intervals_; }
  /// The worst compression the tensile audit reported in warn mode (the run summary's).
  const TensileEvent& worst_tensile_event() const noexcept { return worst_tensile_; }
  /// Tangent factorisations since construction (the benchmark's figure).
  long factorisations() const noexcept { return factorisations_; }
  int largest_subdivision() const noexcept { return largest_subdivision_; }

 private:
  void set_ends(HermiteLineState& state, const EndMotions& ends) const;
  // r + M a on the six DOFs of end 0 (A) or 1 (B).
  Eigen::Matrix<double, 6, 1> end_node_reaction(const HermiteLineState& state, int end) const;
  void multiply_step_mass(const Eigen::VectorXd& x, Eigen::VectorXd& out) const;
  void begin_step(const HermiteLineState& committed, double t);
  double force_scale(const HermiteLineState& committed, const Eigen::VectorXd& inertia) const;
  double residual_norm(const Eigen::VectorXd& reduced, double scale) const;
  void use_directions(const line::EndDirections* directions);
  void place_rigid_tangents(HermiteLineState& state, const HermiteLineState& committed, double dt,
                            bool predictor, double a_weight) const;
  bool needs_subdivision(const HermiteLineState& from, const HermiteLineState& to) const;
  StepOutcome solve_step(const HermiteLineState& committed, double t, double dt, const EndMotions& ends_next,
                         HermiteLineState& next);
  StepOutcome attempt(const HermiteLineState& committed, double t, double dt,
                      const EndMotions& ends_next, bool constant_acceleration, HermiteLineState& next,
                      bool start_on_previous_factor);

  const line::HermiteLine& line_;
  GeneralisedAlpha scheme_;
  HermiteStepperSettings settings_;
  line::HermiteDofMap dofs_;            // free coordinates (end positions held; Rigid tangents reduced)
  std::vector<int> map_;                // dofs_.index() as a vector
  std::vector<double> tributary_;       // per node, m
  std::vector<double> free_scale_;      // per free coordinate: 1 (position) or its tributary length
  line::EndDirections directions_;      // the restrained ends' directions at the step's end
  int free_{0};
  math::BandMatrix tangent_;
  math::BandLu lu_;
  Eigen::VectorXd g_, g_free_, correction_, inertia_, mixed_a_, trial_q_, a_work_, v_work_, force_work_;
  line::HermiteStaticOptions load_options_;
  const env::FluidField* fluid_{nullptr};
  std::vector<line::Mat12> step_mass_;  // structural + added mass, held over a step
  long factorisations_{0};
  TensileEvent worst_tensile_;
  void audit_tension(const HermiteLineState& state, double t);
  bool holding_interval_mass_{false};
  HermiteLineState next_work_, substep_current_, substep_trial_;  // advance()'s workspace  // inside advance(): step() keeps the interval's mass
  double factored_dt_{0.0};  // the dt the factors in lu_ were built for (0: none usable)
  int last_attempt_factorisations_{0};  // fresh factorisations of the last attempt
  int fresh_step_factorisations_{1};    // ... of the last step that started on a fresh factor
  int consecutive_unprofitable_{0};     // steps in a row whose reuse saved nothing
  int backoff_left_{0};                 // steps still to factorise fresh
  long subdivided_intervals_{0};
  int largest_subdivision_{1};
};

}  // namespace cabledyn::dynamics
