#include "cabledyn_core/model/model.hpp"

#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/model/model_runtime.hpp"

namespace cabledyn::model {

namespace {

std::string line_name(int id) { return "line " + std::to_string(id); }

}  // namespace

Model::Model(ModelSpec spec, MessageSink* messages)
    : spec_(std::move(spec)), messages_(messages), motion_(spec_.motion) {
  env::validate(spec_.environment);
  const dynamics::GeneralisedAlpha scheme = dynamics::GeneralisedAlpha::from_rho_inf(spec_.rho_inf);

  for (const PointSpec& point : spec_.points) {
    for (int k = 0; k < 3; ++k) require_finite(point.position[k], "point " + std::to_string(point.id), "position");
    const bool driven = (point.kind == PointKind::kCoupled || point.kind == PointKind::kVessel) && !spec_.vessel;
    if (!motion_.empty() && driven && !motion_.has_point(point.id))
      throw InputError("motionFile", "", "must provide every Coupled/Vessel point at every dtM time (point " +
                                             std::to_string(point.id) + " has no rows)");
    PointResult result;
    result.id = point.id;
    result.kind = point.kind;
    result.motion.position = point.position;
    point_results_.push_back(result);
  }
  if (spec_.vessel && !motion_.empty())
    throw InputError("motionFile", "", "and a vessel motion (vesselMotion / vesselRAO) are mutually exclusive");
  // Prescribed bodies and the points they carry.
  for (const BodySpec& body : spec_.bodies) {
    if (!body.motion) throw InputError("body " + std::to_string(body.id), "motion", "is missing");
    BodyResult result;
    result.id = body.id;
    body_results_.push_back(result);
  }
  body_of_point_.assign(spec_.points.size(), -1);
  for (std::size_t k = 0; k < spec_.points.size(); ++k) {
    if (spec_.points[k].kind != PointKind::kBody) continue;
    for (std::size_t b = 0; b < spec_.bodies.size(); ++b)
      if (spec_.bodies[b].id == spec_.points[k].body) body_of_point_[k] = static_cast<int>(b);
    if (body_of_point_[k] < 0)
      throw InputError("point " + std::to_string(spec_.points[k].id), "Body", "refers to a body that does not exist",
                       std::to_string(spec_.points[k].body));
  }
  build_free_bodies();  // Rigid6 bodies (model/rigid_body_dynamics.cpp)
  for (const MotionSample& sample : spec_.motion) {
    const int index = point_index(sample.point);
    if (index < 0 || (spec_.points[index].kind != PointKind::kCoupled && spec_.points[index].kind != PointKind::kVessel))
      throw InputError("motionFile", "", "references point id " + std::to_string(sample.point) +
                                             ", which is not Coupled/Vessel");
  }

  for (const LineSpec& line_spec : spec_.lines) {
    auto runtime = std::make_unique<LineRuntime>();
    runtime->spec = line_spec;
    runtime->index = static_cast<int>(lines_.size());
    runtime->point_a = point_index(line_spec.end_a_point);
    runtime->point_b = point_index(line_spec.end_b_point);
    const std::string name = line_name(line_spec.id);
    if (runtime->point_a < 0)
      throw InputError(name, "End A", "refers to a point that does not exist", std::to_string(line_spec.end_a_point));
    if (runtime->point_b < 0)
      throw InputError(name, "End B", "refers to a point that does not exist", std::to_string(line_spec.end_b_point));
    runtime->line = std::make_unique<line::TensionLine>(name, line_spec.sections, spec_.environment);
    runtime->stepper = std::make_unique<dynamics::TensionLineStepper>(
        *runtime->line, scheme, spec_.newton,
        spec_.sea ? spec_.sea.get() : (spec_.current ? &*spec_.current : nullptr), true);
    const int n = runtime->line->dof_count();
    for (auto* state : {&runtime->committed, &runtime->trial}) {
      state->q = Eigen::VectorXd::Zero(n);
      state->v = Eigen::VectorXd::Zero(n);
      state->a = Eigen::VectorXd::Zero(n);
    }
    lines_.push_back(std::move(runtime));
  }

  // Free and Connect points, and the lines that meet at them (the line system).
  free_of_point_.assign(spec_.points.size(), -1);
  for (std::size_t k = 0; k < spec_.points.size(); ++k) {
    const PointSpec& point = spec_.points[k];
    if (point.kind != PointKind::kFree) continue;
    FreePoint free;
    free.point = static_cast<int>(k);
    free.name = "point " + std::to_string(point.id);
    free.params = point.params;
    object::validate(free.params, free.name);
    free.committed.position = point.position;
    free_of_point_[k] = static_cast<int>(free_points_.size());
    free_points_.push_back(free);
  }
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    const LineRuntime& runtime = *lines_[l];
    const int free_a = free_of_point_[runtime.point_a], free_b = free_of_point_[runtime.point_b];
    if (free_a >= 0) free_points_[free_a].attachments.push_back({static_cast<int>(l), false});
    if (free_b >= 0) free_points_[free_b].attachments.push_back({static_cast<int>(l), true});
    if (free_a >= 0 || free_b >= 0) system_lines_.push_back(static_cast<int>(l));
    if (runtime.point_a == runtime.point_b)
      throw InputError(line_name(runtime.spec.id), "ends", "must be two different points",
                       std::to_string(runtime.spec.end_a_point));
  }
  for (const FreePoint& free : free_points_)
    if (free.attachments.empty())
      throw InputError(free.name, "attachments", "a Free/Connect point must have at least one line attached");
  // FAILURE rows and their reserve points (model/line_failure.cpp); the rule above is the deck's.
  build_failures();
  host_point_fluid_.samples.assign(point_results_.size(), env::FluidSample{});  // off until a host sets it

  build_hermite_lines();

  // CONTROL channels over the EI = 0 lines (a finite-EI line id is refused by name there).
  if (!spec_.controls.empty()) {
    std::vector<int> ids;
    std::vector<double> base_lengths;
    for (const auto& runtime : lines_) {
      ids.push_back(runtime->spec.id);
      base_lengths.push_back(runtime->line->end_a_base_length());
    }
    control_ = LineControl(spec_.controls, spec_.control_samples, spec_.control_file, ids, base_lengths);
  }

  for (const auto& runtime : lines_) {
    LineResult result;
    result.id = runtime->spec.id;
    result.line = runtime->line.get();
    result.state = &runtime->committed;
    result.element_tension.assign(runtime->line->element_count(), 0.0);
    result.end_force.setZero();
    line_results_.push_back(std::move(result));
  }
}

Model::~Model() = default;

int Model::line_index(int id) const {
  for (std::size_t k = 0; k < spec_.lines.size(); ++k)
    if (spec_.lines[k].id == id) return static_cast<int>(k);
  return -1;
}

int Model::point_index(int id) const {
  for (std::size_t k = 0; k < spec_.points.size(); ++k)
    if (spec_.points[k].id == id) return static_cast<int>(k);
  return -1;
}

dynamics::EndMotion Model::point_motion(int index, double t) const {
  const PointSpec& point = spec_.points[index];
  if (free_of_point_[index] >= 0) return free_points_[free_of_point_[index]].committed;
  // A reserve point not yet used sits on its failing point (docs/line_failure.md).
  const std::size_t first_reserve = spec_.points.size() - failures_.size();
  if (static_cast<std::size_t>(index) >= first_reserve) return point_motion(failures_[index - first_reserve].point, t);
  // A body point rides on its body; a host (the C ABI) drives the other held points.
  if (point.kind == PointKind::kBody) {
    const object::CarriedPoint carried = object::carry(body_motion(body_of_point_[index], t), point.position);
    return {carried.position, carried.velocity, carried.acceleration};
  }
  if (host_motion_.active()) return host_motion_.at(static_cast<std::size_t>(index), t, time_);
  const bool driven = point.kind == PointKind::kCoupled || point.kind == PointKind::kVessel;
  if (driven && spec_.vessel) {
    const object::CarriedPoint carried = object::carry(spec_.vessel->at(t), point.position - spec_.vessel_reference);
    return {carried.position, carried.velocity, carried.acceleration};
  }
  if (point.kind != PointKind::kFixed && !motion_.empty()) return motion_.at(point.id, t);
  return {point.position, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
}

dynamics::EndMotions Model::end_motions(const LineRuntime& runtime, double t) const {
  return {point_motion(runtime.point_a, t), point_motion(runtime.point_b, t), control_element(runtime, t)};
}

line::ElementLength Model::control_element(const LineRuntime& runtime, double t) const {
  return control_.empty() ? line::ElementLength{} : control_.element_of_line(runtime.index, t);
}

void Model::solve_statics() {
  time_ = 0.0;
  // The t = 0 commands shape the static equilibrium (a controlFile may start off zero).
  if (!control_.empty()) control_.require_positive_lengths(0.0);
  for (auto& runtime : lines_) {
    const line::ElementLength element = control_element(*runtime, 0.0);
    if (!element.controlled) continue;
    runtime->line->set_commanded_length(element);
    runtime->committed.end_a_element = runtime->trial.end_a_element = element;
  }
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    LineRuntime& runtime = *lines_[k];
    const dynamics::EndMotions ends = end_motions(runtime, 0.0);
    const std::string name = line_name(runtime.spec.id);
    // A line to a free point is solved with the point held at its deck position first (spec:
    // non-line objects are held while each line is solved); its ends may be in any order.
    const bool to_free_point = free_of_point_[runtime.point_a] >= 0 || free_of_point_[runtime.point_b] >= 0;
    if (!to_free_point && ends.a.position.z() < ends.b.position.z())
      throw InputError(name, "End A", "fairlead (NodeA) must not be below End B anchor (NodeB)",
                       format_value(ends.a.position.z()));
    const statics::StaticResult result = statics::solve_tension_line_statics(
        *runtime.line, ends.a.position, ends.b.position, spec_.current ? &*spec_.current : nullptr,
        {}, messages_);
    runtime.committed.q = result.q;
    runtime.committed.v.setZero();
    runtime.committed.a.setZero();
    // The friction springs start from the statics: at rest on their nodes, or holding the
    // static friction force in a current (spec "Seabed contact").
    runtime.committed.friction_anchors = result.friction_anchors;
    runtime.trial.friction_anchors = result.friction_anchors;
    line_results_[k].static_positions = result.q;
    line_results_[k].static_seed = result.seed;
    line_results_[k].static_stage = result.stage;
    if (messages_)
      messages_->info(name + ": static equilibrium from the " + result.seed + " seed (" + result.stage +
                      ", " + std::to_string(result.iterations) + " iterations)");
  }
  // The bodies first: a cable pinned to one is solved with its bending at the bodies' pose.
  if (!free_bodies_.empty()) solve_free_body_statics();
  solve_hermite_statics();
  if (!free_points_.empty() && !spec_.points_at_deck_position) solve_free_point_statics();
  refresh_results();
}

void Model::start_dynamics() {
  for (auto& runtime : lines_)
    runtime->stepper->initialize(runtime->committed, end_motions(*runtime, time_), time_);
  start_hermite_dynamics();
  if (!free_bodies_.empty()) start_free_body_dynamics();
  if (!free_points_.empty()) start_free_point_dynamics();
  refresh_results();
}

void Model::advance(double dt) {
  require_positive(dt, spec_.name, "time step");
  // A free body's explicit position update divides the step (omega dt_sub <= 0.4).
  last_body_substeps_ = free_bodies_.empty() ? 1 : free_body_substeps(dt);
  for (int k = 0; k < last_body_substeps_; ++k) advance_step(dt / last_body_substeps_);
}

void Model::advance_step(double dt) {
  const double t = time_;
  // CONTROL: the commands at t + dt are checked before anything steps (nothing commits on a
  // non-positive End-A element); the lines take them at each step's alpha level.
  if (!control_.empty()) {
    control_.begin_step(t, t + dt);
    control_.require_positive_lengths(t + dt);
    if (messages_)
      for (std::string& note : control_.large_command_notes(t + dt)) messages_->warning(std::move(note));
  }
  last_iterations_ = 0;
  last_max_iterations_ = 0;
  last_converged_ = true;
  if (!free_bodies_.empty()) predict_free_bodies(t, dt);  // the staggered predictor
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    auto& runtime = lines_[l];
    if (std::find(system_lines_.begin(), system_lines_.end(), static_cast<int>(l)) != system_lines_.end()) continue;
    dynamics::assign_state(runtime->committed, runtime->trial);
    const dynamics::AdvanceReport report = runtime->stepper->advance(
        runtime->trial, t, dt, end_motions(*runtime, t), end_motions(*runtime, t + dt));
    last_iterations_ += report.iterations;
    last_max_iterations_ = std::max(last_max_iterations_, report.iterations);
    last_converged_ = last_converged_ && report.converged;
    // Nothing commits unless every line converged: the committed states are untouched here.
    // A soft non-convergence commits its best iterate only if that iterate is finite.
    const dynamics::TensionLineState& best = runtime->trial;
    const bool finite = best.q.allFinite() && best.v.allFinite() && best.a.allFinite();
    if (!commit_unconverged_ || !finite) dynamics::require_converged(report, line_name(runtime->spec.id), t, dt);
  }
  // The bending cables step into their trial states (throwing before anything commits).
  step_hermite_lines(t, dt);
  // The line system commits its own lines and points, or throws before anything commits.
  if (!free_points_.empty()) advance_line_system(t, dt);
  if (!free_bodies_.empty()) correct_free_bodies(t, dt);  // the 6-DOF corrector at t + dt
  commit_hermite_lines();
  for (std::size_t l = 0; l < lines_.size(); ++l)
    if (std::find(system_lines_.begin(), system_lines_.end(), static_cast<int>(l)) == system_lines_.end())
      std::swap(lines_[l]->committed, lines_[l]->trial);
  time_ = t + dt;
  if (host_motion_.active()) host_motion_.commit();
  if (!control_.empty()) control_.commit();
  refresh_results();
  // FAILURE rows are tested on the committed state (docs/line_failure.md).
  if (!failures_.empty()) check_failures();
}

void Model::refresh() {
  // A restored state carries each controlled line's End-A length: the host's committed
  // commands follow it (a file's commands are a function of time).
  if (!control_.empty() && !control_.from_file()) {
    control_.discard_targets(time_);
    for (const auto& runtime : lines_) {
      const int channel = control_.channel_of_line(runtime->index);
      const line::ElementLength& element = runtime->committed.end_a_element;
      if (channel > 0 && element.controlled)
        control_.set_committed(channel, {element.length - runtime->line->end_a_base_length(), element.rate});
    }
  }
  refresh_results();
}

void Model::refresh_results() {
  // Outside a step a controlled line's own End-A (or whole-line) length is its committed
  // state's; an uncontrolled committed state puts a whole-line line back on its meshed lengths.
  for (auto& runtime : lines_) runtime->line->set_commanded_length(runtime->committed.end_a_element);
  for (auto& point : point_results_) point.force.setZero();
  for (std::size_t k = 0; k < point_results_.size(); ++k)
    point_results_[k].motion = point_motion(static_cast<int>(k), time_);
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    LineRuntime& runtime = *lines_[k];
    LineResult& result = line_results_[k];
    result.state = &runtime.committed;
    runtime.stepper->tensions(runtime.committed, time_, result.end_force, result.element_tension);
    point_results_[runtime.point_a].force += result.end_force.head<3>();
    point_results_[runtime.point_b].force += result.end_force.tail<3>();
  }
  refresh_hermite_results();
  // A body takes the line-end forces of its points and their moment about its reference.
  for (std::size_t b = 0; b < body_results_.size(); ++b) {
    BodyResult& body = body_results_[b];
    body.motion = body_motion(static_cast<int>(b), time_);
    std::vector<Eigen::Vector3d> positions, forces;
    for (std::size_t k = 0; k < point_results_.size(); ++k)
      if (body_of_point_[k] == static_cast<int>(b)) {
        positions.push_back(point_results_[k].motion.position);
        forces.push_back(point_results_[k].force);
      }
    const object::BodyLoad load = object::resultant_about(body.motion.position, positions, forces);
    body.force = load.force;
    body.moment = load.moment;
  }
  refresh_free_body_results();
}

// ---- Access for host coupling and checkpoints (model.hpp) ----
dynamics::TensionLineState& Model::committed_state(int k) { return lines_.at(k)->committed; }
dynamics::TensionLineStepper& Model::stepper(int k) { return *lines_.at(k)->stepper; }
void Model::use_dynamic_fluid(std::shared_ptr<const env::FluidField> fluid) {
  if (!fluid) throw InputError(spec_.name, "dynamic fluid", "is null");
  if (time_ != 0.0)
    throw InputError(spec_.name, "dynamic fluid", "can only be replaced before the first step (t = 0)",
                     format_value(time_));
  spec_.sea = std::move(fluid);
  for (auto& runtime : lines_) runtime->stepper->set_fluid(spec_.sea.get());
  for (auto& runtime : hermite_) {
    runtime->fluid = spec_.sea.get();  // a stepper rebuilt on a refined mesh reads it too
    if (runtime->stepper) runtime->stepper->set_fluid(spec_.sea.get());
  }
}

void Model::use_dynamic_fluid(std::shared_ptr<env::HostFluidField> fluid) {
  use_dynamic_fluid(std::shared_ptr<const env::FluidField>(fluid));
  host_fluid_ = std::move(fluid);
}

const env::FluidField* Model::dynamic_fluid() const noexcept {
  return spec_.sea ? spec_.sea.get() : (spec_.current ? &*spec_.current : nullptr);
}

Model::JunctionMemory Model::junction_memory() const {
  JunctionMemory memory;
  for (const FreePoint& p : free_points_) memory.free_points.push_back(p.committed);
  memory.steps_since_refresh = steps_since_refresh_;
  memory.last_iterations = last_junction_iterations_;
  memory.steps = junction_stats_.steps;
  for (const int l : system_lines_) {
    memory.end_stiffness.push_back(lines_[l]->end_stiffness);
    memory.end_stiffness_dt.push_back(lines_[l]->end_stiffness_dt);
  }
  return memory;
}

void Model::set_junction_memory(const JunctionMemory& memory) {
  for (std::size_t k = 0; k < free_points_.size(); ++k) free_points_[k].committed = memory.free_points.at(k);
  steps_since_refresh_ = memory.steps_since_refresh;
  last_junction_iterations_ = memory.last_iterations;
  junction_stats_.steps = memory.steps;
  for (std::size_t j = 0; j < system_lines_.size(); ++j) {
    lines_[system_lines_[j]]->end_stiffness = memory.end_stiffness.at(j);
    lines_[system_lines_[j]]->end_stiffness_dt = memory.end_stiffness_dt.at(j);
  }
}

void Model::set_host_point_fluid(HostPointFluid fluid) {
  if (fluid.samples.size() != point_results_.size())
    throw InputError(spec_.name, "host point fluid", "needs one sample per point (" +
                                                         std::to_string(point_results_.size()) + ")",
                     std::to_string(fluid.samples.size()));
  if (!(fluid.density >= 0.0) || !std::isfinite(fluid.density))
    throw InputError(spec_.name, "host point fluid density", "must be finite and >= 0", format_value(fluid.density));
  host_point_fluid_ = std::move(fluid);
}

dynamics::RecoveryStats Model::recovery_stats() const {
  dynamics::RecoveryStats total;
  for (const auto& runtime : lines_) {
    const dynamics::RecoveryStats& stats = runtime->stepper->recovery_stats();
    total.steps = std::max(total.steps, stats.steps);
    total.subdivided_intervals += stats.subdivided_intervals;
    total.unconverged_intervals += stats.unconverged_intervals;
    total.deepest_halving = std::max(total.deepest_halving, stats.deepest_halving);
  }
  total.steps = std::max(total.steps, junction_stats_.steps);
  total.subdivided_intervals += junction_stats_.subdivided_intervals;
  total.deepest_halving = std::max(total.deepest_halving, junction_stats_.deepest_halving);
  return total;
}

}  // namespace cabledyn::model
