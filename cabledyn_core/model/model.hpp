// A model of EI = 0 lines held between Fixed, Coupled and Vessel points and joined at Free and
// Connect points (line systems, docs/points.md): built from a ModelSpec, solved to its static
// equilibrium (the free points at their force balance), then advanced in time with the coupled
// points on their prescribed motion and the free points as junctions of the monolithic scheme.
// Every step is atomic: the whole model commits or nothing does.
// spec: "Static equilibrium" (the same initialiser for statics and the dynamic initial
// condition), "Time integration", "Attached objects and line ends", "Rigid-body initial
// condition", "Rigid-body time integration", "Tension and coupled loads".
// The line-system parts live in model/line_system_statics.cpp and line_system_dynamics.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/base/message_sink.hpp"
#include "cabledyn_core/dynamics/hermite_line_stepper.hpp"
#include "cabledyn_core/dynamics/tension_line_stepper.hpp"
#include "cabledyn_core/env/host_fluid.hpp"
#include "cabledyn_core/line/tension_line.hpp"
#include "cabledyn_core/model/host_motion.hpp"
#include "cabledyn_core/model/line_control.hpp"
#include "cabledyn_core/model/model_spec.hpp"
#include "cabledyn_core/model/prescribed_motion.hpp"
#include "cabledyn_core/statics/tension_line_statics.hpp"

namespace cabledyn::statics {
struct LineEndStatics;
}

namespace cabledyn::model {

/// What the model exposes of one line after statics or a committed step.
struct LineResult {
  int id{0};
  const line::TensionLine* line{nullptr};
  const dynamics::TensionLineState* state{nullptr};
  std::vector<double> element_tension;                 ///< N, one per element
  Eigen::Matrix<double, 6, 1> end_force;                ///< force on End A, on End B (N), no end inertia
  std::string static_seed, static_stage;
  /// Node positions of the static equilibrium (the t = 0 reference of the TDP excursion).
  Eigen::VectorXd static_positions;
};

/// What the model exposes of one bending cable (EI > 0) after statics or a committed step.
/// The node vectors hold the centreline positions r_i and their rates (3 per node, End A
/// first), extracted from the 6-per-node Hermite state.
struct HermiteLineResult {
  int id{0};
  const line::HermiteLine* line{nullptr};
  const dynamics::HermiteLineState* state{nullptr};
  Eigen::VectorXd positions, velocities, accelerations;  ///< 3 n
  std::vector<double> element_tension;  ///< N, element-mean axial force EA(|r'| - 1)
  std::vector<double> node_curvature;   ///< 1/m, the larger one-sided value at each node
  std::vector<double> node_bend_moment; ///< N m, EI kappa (EI: the mean of the node's elements)
  Eigen::Matrix<double, 6, 1> end_force;  ///< force on End A, on End B (N), no end inertia
  Eigen::VectorXd static_positions;       ///< 3 n, the static equilibrium (TDP reference)
  /// The static solve (the statics JSON and the console).
  int static_stages{0}, static_iterations{0}, grounded_nodes{0};
  double static_residual{0.0}, largest_fold{0.0}, most_compressive_mean{0.0};
  std::string static_seed;
};

/// What the bending cables' dynamics did over a run: adaptive subdivision (spec "Adaptive step
/// subdivision") and the tensile audit's worst event in warn mode.
struct HermiteRunStats {
  long subdivided_intervals{0};
  int largest_subdivision{1};
  long factorisations{0};
  int tensile_line{0};  ///< deck id of the line of the worst event (0: none)
  dynamics::TensileEvent worst_tensile;
};

struct PointResult {
  int id{0};
  PointKind kind{PointKind::kFixed};
  dynamics::EndMotion motion;                            ///< at the current time (free: its state)
  Eigen::Vector3d force{Eigen::Vector3d::Zero()};        ///< resultant of attached line-end forces, N
};

/// The resultant load of a prescribed body's points: the sum of the line-end forces on them and
/// their moment about the body's reference point, at the current time.
struct BodyResult {
  int id{0};
  object::RigidMotion motion;                       ///< the body's pose and rates now
  Eigen::Vector3d force{Eigen::Vector3d::Zero()};   ///< N
  Eigen::Vector3d moment{Eigen::Vector3d::Zero()};  ///< N m, about motion.position
};

/// The load the lines return to a prescribed object (a Coupled/Vessel point or a prescribed
/// body) with its analytic derivatives, the lines' interior DOFs statically condensed (spec
/// "Tension and coupled loads"). Rows: force (N), then moment about the reference point (N m;
/// zero for a point). Columns: the object's translation, then its small rotation about the
/// reference point (global axes; zero for a point), for position (d_dq), velocity / angular
/// velocity (d_dv) and acceleration / angular acceleration (d_da, with the line end mass and
/// added mass). model/coupled_loads.cpp.
struct CoupledLoad {
  Eigen::Matrix<double, 6, 1> load{Eigen::Matrix<double, 6, 1>::Zero()};
  Eigen::Matrix<double, 6, 6> d_dq{Eigen::Matrix<double, 6, 6>::Zero()};
  Eigen::Matrix<double, 6, 6> d_dv{Eigen::Matrix<double, 6, 6>::Zero()};
  Eigen::Matrix<double, 6, 6> d_da{Eigen::Matrix<double, 6, 6>::Zero()};
};

/// How the free points' static force balance was found (empty solver: no free points).
struct PointStaticsReport {
  std::string solver;
  int iterations{0};
  double residual_norm{0.0}, force_scale{0.0};
  bool difference_jacobian{false};
};

/// What the junction scheme did over a run.
struct JunctionStats {
  long steps{0};
  long iterations{0};
  long stiffness_refreshes{0};
  long subdivided_intervals{0};
  int deepest_halving{0};
};

/// A FAILURE row that fired (docs/line_failure.md): when, why, and the line ends it moved onto
/// its reserve point with their end tension at that instant.
struct FailureEvent {
  int id{0};             ///< FailID
  int point{0};          ///< id of the point the ends detached from
  int reserve_point{0};  ///< id of the reserve point that now holds them
  double time{0.0};      ///< s, the committed time at which it fired
  bool by_tension{false};  ///< fired by FailTen (else by FailTime)
  struct End {
    int line{0};
    bool end_b{false};
    double tension{0.0};  ///< N, |end force| at the instant of the failure
  };
  std::vector<End> ends;  ///< empty when earlier rows had detached every listed line
};

/// The console line of an event: the original's "CableDyn: FAILURE <id> triggered at t = ... s,
/// detaching line end(s) onto reserve point <p>" with each line, end and tension.
std::string failure_event_text(const FailureEvent& event);

class Model {
 public:
  /// Builds the lines. Throws InputError naming the line or point for a reference to a point
  /// that does not exist, an End A below its End B, or a motion that misses a coupled point.
  explicit Model(ModelSpec spec, MessageSink* messages = nullptr);
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  /// Static equilibrium of every line with the points at their t = 0 position.
  /// Throws ConvergenceError naming the line when a line has no admissible equilibrium.
  void solve_statics();

  /// Initial accelerations at t = 0 (after solve_statics()).
  void start_dynamics();

  /// One step t -> t + dt with every coupled point on its prescribed motion at t + dt; all
  /// lines commit together. Throws ConvergenceError naming the line and time if a line's
  /// step does not converge even after halving (nothing is committed then).
  void advance(double dt);

  double time() const noexcept { return time_; }
  const ModelSpec& spec() const noexcept { return spec_; }
  const std::vector<LineResult>& lines() const noexcept { return line_results_; }
  /// The bending cables (EI > 0), beside the EI = 0 lines of lines(); model/hermite_lines.cpp.
  const std::vector<HermiteLineResult>& hermite_lines() const noexcept { return hermite_results_; }
  int hermite_line_index(int id) const;
  HermiteRunStats hermite_stats() const;
  const std::vector<PointResult>& points() const noexcept { return point_results_; }
  const std::vector<BodyResult>& bodies() const noexcept { return body_results_; }
  /// The coupled load of a held (Fixed/Coupled/Vessel/Body) point or of a prescribed body at
  /// the committed state. Throws InputError for an unknown id or a free point.
  CoupledLoad point_coupled_load(int point_id);
  CoupledLoad body_coupled_load(int body_id);
  /// Index of the line / point with this deck id, or -1.
  int line_index(int id) const;
  int point_index(int id) const;
  /// Recovery statistics summed over the lines (the run summary).
  dynamics::RecoveryStats recovery_stats() const;
  /// Newton iterations of the last step, summed over the lines (and the junction iterations).
  int last_step_iterations() const noexcept { return last_iterations_; }
  const PointStaticsReport& point_statics_report() const noexcept { return point_statics_; }
  const JunctionStats& junction_stats() const noexcept { return junction_stats_; }
  /// The FAILURE rows that fired so far, in firing order (model/line_failure.cpp).
  const std::vector<FailureEvent>& failure_events() const noexcept { return failure_events_; }

  // ---- Host coupling and checkpoints (the C ABI). The logic is in model/host_motion.*,
  // model/model_checkpoint.* and model/coupled_derivatives.*; these members give it access.
  /// Host-set point motion; once activated it replaces the spec's positions and motionFile
  /// for every point (statics use the committed motion, advance() steps to the targets).
  HostMotion& host_motion() noexcept { return host_motion_; }
  const HostMotion& host_motion() const noexcept { return host_motion_; }
  /// When on, a step whose recovery could not converge commits its best iterate (the C ABI's
  /// soft non-convergence) instead of throwing; last_step_converged() tells which happened.
  void set_commit_unconverged(bool on) noexcept { commit_unconverged_ = on; }
  bool last_step_converged() const noexcept { return last_converged_; }
  /// Largest Newton iteration count of one line in the last step.
  int last_step_max_iterations() const noexcept { return last_max_iterations_; }
  /// Line k's committed state, its stepper and the fluid its dynamics read (null: still
  /// water). A caller that changes the state calls refresh() (or start_dynamics()) after it.
  dynamics::TensionLineState& committed_state(int k);
  dynamics::TensionLineStepper& stepper(int k);
  const env::FluidField* dynamic_fluid() const noexcept;
  /// Makes `fluid` (a host-sampled field, env/host_fluid.hpp) the fluid every line's dynamics
  /// read, in place of the deck's sea and current; the statics are not re-solved. Only at
  /// t = 0 (before the first advance()); call start_dynamics() after it. Throws InputError
  /// naming the model otherwise, or for a null field.
  void use_dynamic_fluid(std::shared_ptr<const env::FluidField> fluid);
  /// The same for a host-sampled field, which the model then also keeps as its host field:
  /// its held samples are committed state (the checkpoint carries them).
  void use_dynamic_fluid(std::shared_ptr<env::HostFluidField> fluid);
  /// The host-sampled field the lines read, or null.
  const env::HostFluidField* host_fluid() const noexcept { return host_fluid_.get(); }
  env::HostFluidField* host_fluid() noexcept { return host_fluid_.get(); }
  /// Restores the model time of a checkpoint (the committed state is set line by line).
  void set_time(double t) noexcept { time_ = t; }
  /// Re-evaluates lines() and points() from the committed state (after a restore: the host's
  /// committed CONTROL commands are taken back from the lines' committed End-A lengths).
  void refresh();
  /// The CONTROL channels (model/line_control): a host sets their targets before advance().
  LineControl& line_control() noexcept { return control_; }
  const LineControl& line_control() const noexcept { return control_; }
  // ---- A host's changes to a built EI = 0 line (model/line_host_changes.cpp; MoorDyn's
  // SetLineUnstretchedLength/Vel and SetLineConstantEA; docs/line_control.md "Whole-line length").
  /// From the model time t_s = time() on, line k's whole unstretched length follows
  /// L(t) = length + rate (t - t_s), every element scaled from its meshed length (its mass,
  /// weight and hydrodynamic lengths following, BA kept): the committed state takes L(t_s) and
  /// the rate at once, and each step takes the law at its two ends, blended at its alpha level.
  /// Throws InputError naming the line for a line on a CONTROL channel, a non-positive or
  /// non-finite length or a non-finite rate (nothing changes then).
  void set_line_length_law(int k, double length, double rate);
  /// From now on every element of line k has this EA (BA keeps its resolution); NaN puts back
  /// each element's section EA. Throws InputError naming the line for a value <= 0 or infinite.
  void set_line_axial_stiffness(int k, double axial_stiffness);
  /// The junction scheme's committed state (model/model_checkpoint): each free point's motion
  /// (free points in POINTS order) and the memory a step reads, the refresh counters and each
  /// system line's cached condensed end stiffness with the dt it was formed at.
  struct JunctionMemory {
    std::vector<dynamics::EndMotion> free_points;
    int steps_since_refresh{0}, last_iterations{0};
    long steps{0};
    std::vector<Eigen::Matrix<double, 6, 6>> end_stiffness;
    std::vector<double> end_stiffness_dt;
  };
  JunctionMemory junction_memory() const;
  /// Sets it back (sizes checked by the caller against junction_memory()).
  void set_junction_memory(const JunctionMemory& memory);
  /// The FAILURE rows' state (model_checkpoint): per row whether and when it fired and, per
  /// listed line, the end tension it detached at (NaN: not detached by this row).
  struct FailureRecord {
    bool fired{false};
    bool by_tension{false};
    double time{0.0};
    std::vector<double> tensions;
  };
  std::vector<FailureRecord> failure_records() const;
  /// Bending cable k's committed state with the end forces and connection moments evaluated
  /// at it (model_checkpoint): what its results and the next step read.
  struct HermiteMemory {
    dynamics::HermiteLineState state;
    Eigen::Matrix<double, 6, 1> end_force{Eigen::Matrix<double, 6, 1>::Zero()};
    Eigen::Matrix<double, 6, 1> end_moment{Eigen::Matrix<double, 6, 1>::Zero()};
  };
  HermiteMemory hermite_memory(int k) const;
  /// The force bending cable k exerts on its end supports with its end nodes' inertia,
  /// [A; B], N, at the committed state (HermiteLineStepper::end_reactions); the C ABI's
  /// coupled load. HermiteLineResult::end_force is the same without the inertia.
  Eigen::Matrix<double, 6, 1> hermite_end_reactions(int k) const;
  /// Sets it back (sizes checked by the caller against hermite_memory()); refresh() after it.
  void set_hermite_memory(int k, const HermiteMemory& memory);
  /// The host's fluid at the points (C ABI CableDyn_UpdatePointFluidFields): with density > 0
  /// it replaces the deck's fluid for the Free/Connect points' drag, fluid inertia and added
  /// mass (object::evaluate_host_point_load); one sample per point, points() order.
  struct HostPointFluid {
    double density{0.0};  ///< kg/m^3; 0: off, the deck's fluid acts
    std::vector<env::FluidSample> samples;
  };
  const HostPointFluid& host_point_fluid() const noexcept { return host_point_fluid_; }
  /// Throws InputError for a sample count other than points().size() or a negative density.
  void set_host_point_fluid(HostPointFluid fluid);
  /// Resets the line ends to the deck's and replays the fired rows in firing order (the free
  /// points' and lines' committed states are the caller's to set after it).
  void set_failure_records(const std::vector<FailureRecord>& records);
  /// A host's detachment (MoorDyn's BreakLine; model/line_failure.cpp, docs/line_failure.md
  /// "Host detachment"): line `line`'s end on point `point` moved, at `time`, onto the new
  /// massless free point `reserve_point` (ids).
  struct HostDetachment {
    int point{0};
    int line{0};
    int reserve_point{0};
    double time{0.0};
    double tension{0.0};    ///< N, |end force| at the detachment (the new point's force floor)
    int attachment_slot{-1};  ///< where the end sat among a free point's attachments (-1: not free)
  };
  /// Detaches EI = 0 line line_id's end on point point_id now: a new massless, volume-less free
  /// point is appended to points() at that point's current motion and takes the end, joining the
  /// junction scheme from the next step. Returns the new point's id. Throws InputError naming the
  /// point and the line for an unknown id, a bending cable, a line not attached to that point,
  /// or a model with FAILURE rows (their replay owns the topology); nothing changes then.
  int detach_line_end(int point_id, int line_id);
  const std::vector<HostDetachment>& host_detachments() const noexcept { return host_detachments_; }
  /// Undoes every host detachment (newest first) and replays these in order (a restore; the
  /// states are the caller's to set after it). Throws InputError as detach_line_end does.
  void set_host_detachments(const std::vector<HostDetachment>& detachments);
  // ---- Free Rigid6 bodies (model/rigid_body_statics.cpp, rigid_body_dynamics.cpp;
  // docs/bodies_vessels.md "Free Rigid6 bodies").
  /// The free bodies' committed motion, in BODIES order of the free ones (model_checkpoint,
  /// format 6); set_free_body_motions() puts it back (sizes checked), refresh() after it.
  std::vector<object::RigidMotion> free_body_motions() const;
  void set_free_body_motions(const std::vector<object::RigidMotion>& motions);
  /// True when the model has a free body (the driver's "Rigid6 dynamic" route).
  bool has_free_bodies() const noexcept { return !free_bodies_.empty(); }
  /// Sub-steps of the last advance() (1: not divided) and the largest over the run.
  int last_body_substeps() const noexcept { return last_body_substeps_; }

 private:
  struct LineRuntime;
  struct HermiteRuntime;
  struct FreePoint;
  struct SystemState;
  dynamics::EndMotions end_motions(const LineRuntime& line, double t) const;
  dynamics::EndMotion point_motion(int point_index, double t) const;
  // The commanded End-A element of a line at t (not controlled: a default ElementLength).
  line::ElementLength control_element(const LineRuntime& line, double t) const;
  // A system line's end motions at t: its free points' from `points` (free-point order), the
  // held ends' prescribed motion, its commanded End-A element.
  dynamics::EndMotions system_line_ends(const LineRuntime& line, const std::vector<dynamics::EndMotion>& points,
                                        double t) const;
  void refresh_results();
  // model/coupled_loads.cpp: the load on the points in `points` (indices) about `reference`.
  CoupledLoad coupled_load_of(const std::vector<int>& points, const Eigen::Vector3d& reference, bool with_rotation);
  // model/hermite_lines.cpp: build, statics, dynamics (a trial step, then a commit), results.
  void build_hermite_lines();
  void solve_hermite_statics();
  void start_hermite_dynamics();
  void step_hermite_lines(double t, double dt);
  void commit_hermite_lines();
  void refresh_hermite_results();
  // A restrained end's reference direction at t: d0 turned with the holding body or vessel.
  line::EndDirections hermite_end_directions(const HermiteRuntime& runtime, double t) const;
  // model/line_system_statics.cpp
  void solve_free_point_statics();
  // Commits line l's shape re-solved by a point or body equilibrium (at rest, with its friction
  // anchors and its static report); `moved` names what moved its ends ("free points").
  void commit_resolved_line(int l, const statics::LineEndStatics& trial, const std::string& moved);
  // model/line_system_dynamics.cpp
  void start_free_point_dynamics();
  // The external load on free point k at (q, v, t): the deck's fluid, or the host's.
  object::PointLoad free_point_load(int k, const Eigen::Vector3d& q, const Eigen::Vector3d& v, double t) const;
  void advance_line_system(double t, double dt);
  bool system_attempt(const SystemState& start, double t, double dt, SystemState& result, double& worst_ratio,
                      int& worst_point);
  bool system_interval(const SystemState& start, double t, double dt, int depth, SystemState& result,
                       double& worst_ratio, int& worst_point);
  // Commits a completed line-system step (either scheme): the points, then the system lines.
  void commit_line_system(const SystemState& result, double t, double dt);
  // model/line_system_staggered.cpp: the staggered scheme (bodyScheme staggered; motionFile,
  // FAILURE and the coupled routes), implicit-Euler points around the line step.
  void advance_staggered_points(double t, double dt);
  bool staggered_attempt(const SystemState& start, double t, double dt, SystemState& result,
                         int& failed_line, dynamics::StepOutcome& failed_outcome);
  bool staggered_interval(const SystemState& start, double t, double dt, int depth, SystemState& result,
                          int& failed_line, dynamics::StepOutcome& failed_outcome);
  // model/line_failure.cpp
  struct FailureRuntime;
  struct InitialTopology;
  void build_failures();
  void check_failures();
  void fire_failure(std::size_t row, bool by_tension, double time, const std::vector<double>* replay_tensions);
  void undo_last_host_detachment();
  int detach(int point_id, int line_id, const HostDetachment* replay);
  // One step of advance() (a free body's sub-step when it divides dt).
  void advance_step(double dt);
  // ---- Free Rigid6 bodies: statics, the staggered step (predictor before the lines, the
  // corrector after them), the sub-step rule and the body results.
  struct FreeBody;
  void build_free_bodies();
  void solve_free_body_statics();
  void start_free_body_dynamics();
  int free_body_substeps(double dt) const;
  void predict_free_bodies(double t, double dt);
  void correct_free_bodies(double t, double dt);
  object::RigidMotion body_motion(int body, double t) const;
  void refresh_free_body_results();
  std::vector<FreeBody> free_bodies_;
  std::vector<int> free_body_of_body_;  // index into spec_.bodies -> free body index, or -1
  int last_body_substeps_{1};

  ModelSpec spec_;
  std::shared_ptr<env::HostFluidField> host_fluid_;  // spec_.sea when a host samples the fluid
  MessageSink* messages_;
  PrescribedMotion motion_;
  std::vector<std::unique_ptr<LineRuntime>> lines_;
  std::vector<LineResult> line_results_;
  std::vector<std::unique_ptr<HermiteRuntime>> hermite_;
  std::vector<HermiteLineResult> hermite_results_;
  std::vector<PointResult> point_results_;
  std::vector<BodyResult> body_results_;
  std::vector<int> body_of_point_;  // point index -> index into spec_.bodies, or -1
  std::vector<FreePoint> free_points_;
  std::vector<int> free_of_point_;   // point index -> free point index, or -1
  std::vector<int> system_lines_;    // lines with an end on a free point
  PointStaticsReport point_statics_;
  JunctionStats junction_stats_;
  int steps_since_refresh_{0};
  int last_junction_iterations_{0};
  double time_{0.0};
  int last_iterations_{0};
  HostMotion host_motion_;
  HostPointFluid host_point_fluid_;
  LineControl control_;
  bool commit_unconverged_{false};
  bool last_converged_{true};
  int last_max_iterations_{0};
  std::vector<FailureRuntime> failures_;
  std::vector<FailureEvent> failure_events_;
  std::unique_ptr<InitialTopology> initial_topology_;  // the deck's line ends, for replay
  std::vector<HostDetachment> host_detachments_;
};

}  // namespace cabledyn::model
