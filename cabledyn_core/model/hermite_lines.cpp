// The model's bending cables (EI > 0): cubic-Hermite lines held at both ends by held points
// (Fixed, Coupled, Vessel, Body<N>), beside the EI = 0 lines, their tangents pinned, on a
// rotational spring or Rigid (END CONNECTIONS; the direction turns with a body or vessel that
// holds the end). Statics through statics/hermite_cable_statics (still water), dynamics through
// dynamics/hermite_line_stepper, stepped into a trial state and committed with every other
// line (model.cpp: all commit or none). docs/theory_hermite_cable.md, "The model route".
#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/line/hermite_friction.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_runtime.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"

namespace cabledyn::model {
namespace {

std::string cable_name(int id) { return "line " + std::to_string(id); }

// The dynamics always see a fluid: still water when the deck has no sea, so that drag, fluid
// inertia and added mass act (a null fluid would switch them off).
const env::StillWater kStillWater;

void zero_state(dynamics::HermiteLineState& state, int n) {
  state.q = Eigen::VectorXd::Zero(n);
  state.v = Eigen::VectorXd::Zero(n);
  state.a = Eigen::VectorXd::Zero(n);
  state.force = Eigen::VectorXd::Zero(n);
}

// Node centreline values (3 per node) of a 6-per-node Hermite vector.
void node_positions(const Eigen::VectorXd& x, Eigen::VectorXd& out) {
  const Eigen::Index nodes = x.size() / 6;
  out.resize(3 * nodes);
  for (Eigen::Index i = 0; i < nodes; ++i) out.segment<3>(3 * i) = x.segment<3>(6 * i);
}

// The END CONNECTIONS with their directions in global axes (as the object holding each end
// has them at that time).
line::HermiteEndConnections global_connections(line::HermiteEndConnections connections,
                                               const line::EndDirections& directions) {
  connections.a.direction = directions.a.direction;
  connections.b.direction = directions.b.direction;
  return connections;
}

}  // namespace

int Model::hermite_line_index(int id) const {
  for (std::size_t k = 0; k < spec_.hermite_lines.size(); ++k)
    if (spec_.hermite_lines[k].id == id) return static_cast<int>(k);
  return -1;
}

line::EndDirections Model::hermite_end_directions(const HermiteRuntime& runtime, double t) const {
  auto direction = [&](int point_index, const line::HermiteEndConnection& connection) {
    line::EndDirection out;
    out.direction = connection.direction.normalized();
    const PointSpec& point = spec_.points[point_index];
    const object::RigidMotion* holder = nullptr;
    object::RigidMotion motion;
    if (point.kind == PointKind::kBody) {
      motion = spec_.bodies[body_of_point_[point_index]].motion->at(t);
      holder = &motion;
    } else if ((point.kind == PointKind::kCoupled || point.kind == PointKind::kVessel) && spec_.vessel &&
               !host_motion_.active()) {
      motion = spec_.vessel->at(t);
      holder = &motion;
    }
    if (holder) {
      // d = R d0, d' = omega x d, d'' = alpha x d + omega x d' (spec "Prescribed vessel motion").
      out.direction = holder->rotation * out.direction;
      out.rate = holder->omega.cross(out.direction);
      out.acceleration = holder->alpha.cross(out.direction) + holder->omega.cross(out.rate);
    }
    return out;
  };
  return {direction(runtime.point_a, runtime.spec.connections.a), direction(runtime.point_b, runtime.spec.connections.b)};
}

void Model::build_hermite_lines() {
  const dynamics::GeneralisedAlpha scheme = dynamics::GeneralisedAlpha::from_rho_inf(spec_.rho_inf);
  dynamics::HermiteStepperSettings settings;
  settings.newton = spec_.newton;
  settings.force_blend = spec_.hermite.force_blend;
  settings.max_substeps = spec_.hermite.max_substeps;
  settings.tensile_safety = spec_.hermite.tensile_safety;
  settings.tensile_strain_tolerance = spec_.hermite.tensile_strain_tolerance;
  settings.modified_newton = spec_.hermite.modified_newton;
  settings.reuse_factor_across_steps = spec_.hermite.reuse_factor_across_steps;
  const env::FluidField* fluid = spec_.sea ? spec_.sea.get() : (spec_.current ? &*spec_.current : nullptr);
  if (!fluid) fluid = &kStillWater;
  for (const HermiteLineSpec& cable : spec_.hermite_lines) {
    const std::string name = cable_name(cable.id);
    if (line_index(cable.id) >= 0)
      throw InputError(name, "id", "is used by an EI = 0 line and a finite-EI line", std::to_string(cable.id));
    auto runtime = std::make_unique<HermiteRuntime>();
    runtime->spec = cable;
    runtime->point_a = point_index(cable.end_a_point);
    runtime->point_b = point_index(cable.end_b_point);
    if (runtime->point_a < 0)
      throw InputError(name, "End A", "refers to a point that does not exist", std::to_string(cable.end_a_point));
    if (runtime->point_b < 0)
      throw InputError(name, "End B", "refers to a point that does not exist", std::to_string(cable.end_b_point));
    if (runtime->point_a == runtime->point_b)
      throw InputError(name, "ends", "must be two different points", std::to_string(cable.end_a_point));
    for (const int end : {runtime->point_a, runtime->point_b})
      if (spec_.points[end].kind == PointKind::kFree)
        throw InputError(name, end == runtime->point_a ? "End A" : "End B",
                         "a finite-EI line must end on a held point (Fixed, Coupled, Vessel or Body); a "
                         "Free/Connect end is not supported yet",
                         std::to_string(spec_.points[end].id));
    runtime->line = std::make_unique<line::HermiteLine>(name, cable.sections, spec_.environment,
                                                        spec_.hermite.quadrature,
                                                        line::HermiteAttachmentSet{cable.attachments, 1.0});
    // The friction springs start at rest on the still-water statics; in a current they would
    // need the statics' capped springs from the laid shape (not built for finite-EI lines).
    if (runtime->line->has_friction() && spec_.current)
      throw InputError(name, "seabed friction", "on a finite-EI line in a current is not supported yet");
    // The connections with their directions at t = 0 in global axes (a turning end passes its
    // directions at every step).
    runtime->scheme = scheme;
    runtime->stepper_settings = settings;
    runtime->stepper_settings.connections =
        global_connections(cable.connections, hermite_end_directions(*runtime, 0.0));
    runtime->fluid = fluid;
    runtime->stepper = std::make_unique<dynamics::HermiteLineStepper>(*runtime->line, runtime->scheme,
                                                                      runtime->stepper_settings, runtime->fluid);
    zero_state(runtime->committed, runtime->line->dof_count());
    zero_state(runtime->trial, runtime->line->dof_count());
    HermiteLineResult result;
    result.id = cable.id;
    result.line = runtime->line.get();
    result.state = &runtime->committed;
    hermite_.push_back(std::move(runtime));
    hermite_results_.push_back(std::move(result));
  }
}

void Model::solve_hermite_statics() {
  statics::HermiteCableStaticsSettings settings;
  settings.dynamic_tolerance = spec_.newton.relative_tolerance;
  settings.route = spec_.hermite.sequenced_statics ? statics::HermiteStaticsRoute::kSequenced
                                                   : statics::HermiteStaticsRoute::kContinuation;
  // tensile_safety True: the statics split a compressed state before rejecting it (step 4).
  settings.reject_compression = spec_.hermite.tensile_safety == dynamics::TensileSafety::kError;
  settings.tensile_strain_tolerance = spec_.hermite.tensile_strain_tolerance;
  settings.adaptive_mesh = spec_.hermite.adaptive_mesh;
  for (std::size_t k = 0; k < hermite_.size(); ++k) {
    HermiteRuntime& runtime = *hermite_[k];
    const std::string name = cable_name(runtime.spec.id);
    const dynamics::EndMotion a = point_motion(runtime.point_a, 0.0), b = point_motion(runtime.point_b, 0.0);
    if (a.position.z() < b.position.z())
      throw InputError(name, "End A", "fairlead (NodeA) must not be below End B anchor (NodeB)",
                       format_value(a.position.z()));
    settings.connections = global_connections(runtime.spec.connections, hermite_end_directions(runtime, 0.0));
    statics::HermiteCableStatics result =
        statics::solve_hermite_cable_statics(*runtime.line, a.position, b.position, settings, messages_);
    // A refined (graded, split, ...) mesh is the line's mesh from now on: its stepper, states
    // and results are rebuilt on it, so outputs number its nodes (docs/outputs.md).
    if (result.mesh) {
      runtime.line = std::move(result.mesh);
      runtime.stepper = std::make_unique<dynamics::HermiteLineStepper>(*runtime.line, runtime.scheme,
                                                                       runtime.stepper_settings, runtime.fluid);
      zero_state(runtime.committed, runtime.line->dof_count());
      zero_state(runtime.trial, runtime.line->dof_count());
      hermite_results_[k].line = runtime.line.get();
    }
    // A line too short for its span hangs as a bar stretched far beyond any cable's strain:
    // refused by name rather than handed to the dynamics (maxStrain, 0 disables).
    if (spec_.hermite.max_strain > 0.0) {
      const std::vector<double> force = runtime.line->element_mean_axial_force(result.q);
      for (std::size_t e = 0; e < force.size(); ++e) {
        const double strain = force[e] / runtime.line->elements()[e].params.axial_stiffness;
        if (strain > spec_.hermite.max_strain)
          throw AdmissibilityError(name, "static strain of element " + std::to_string(e + 1),
                                   "exceeds maxStrain " + format_value(spec_.hermite.max_strain) +
                                       ": the line (unstretched " + format_value(runtime.line->unstretched_length()) +
                                       " m) is too short for its span (chord " +
                                       format_value((b.position - a.position).norm()) + " m)",
                                   format_value(strain));
      }
    }
    // The spec's tensile audit of the accepted state (tensile_safety): error mode rejects a
    // compressed static state by name, warn mode reports it.
    if (spec_.hermite.tensile_safety != dynamics::TensileSafety::kOff) {
      const line::HermiteLine::TensileAudit audit =
          runtime.line->tensile_audit(result.q, spec_.hermite.tensile_strain_tolerance);
      if (audit.compressed) {
        const std::string text = "element " + std::to_string(audit.centre_element + 1) +
                                 " three-element mean axial force " + format_value(audit.mean_force) +
                                 " N is below the tensile_strain_tolerance threshold " +
                                 format_value(audit.threshold) + " N";
        if (spec_.hermite.tensile_safety == dynamics::TensileSafety::kError)
          throw AdmissibilityError(name, "static tensile audit", text + " (tensile_safety True)");
        if (messages_) messages_->warning(name + ": static tensile audit: " + text);
      }
    }
    runtime.committed.q = result.q;
    runtime.committed.v.setZero();
    runtime.committed.a.setZero();
    runtime.committed.force.setZero();
    // Without a current the friction springs start at rest on the static nodes (spec "Seabed
    // contact"); a deck current on a finite-EI line is refused (model/deck_to_spec.cpp).
    runtime.committed.friction_anchors.resize(0);
    if (runtime.line->has_friction())
      line::hermite_rest_anchors(*runtime.line, result.q, runtime.committed.friction_anchors);
    runtime.end_force << result.end_a_force, result.end_b_force;
    runtime.end_moment << result.end_a_moment, result.end_b_moment;
    runtime.dynamic = false;
    HermiteLineResult& out = hermite_results_[k];
    node_positions(result.q, out.static_positions);
    out.static_stages = result.stages;
    out.static_iterations = result.iterations;
    out.grounded_nodes = result.grounded_nodes;
    out.static_residual = result.residual_norm;
    out.largest_fold = result.largest_fold;
    out.most_compressive_mean = result.most_compressive_mean;
    out.static_seed = result.seed;
    if (messages_)
      messages_->info(name + ": finite-EI static equilibrium from the " + result.seed + " seed (" +
                      std::to_string(result.stages) + " continuation stages, " + std::to_string(result.iterations) +
                      " iterations, residual " + format_value(result.residual_norm) + ")");
    const line::HermiteAttachmentLoads& attachments = runtime.line->attachments();
    if (messages_ && !attachments.empty())
      messages_->info(name + ": " + std::to_string(runtime.spec.attachments.size()) + " attachments on " +
                      std::to_string(attachments.nodes().size()) +
                      " nodes; largest distance between an attachment and its node " +
                      format_value(attachments.largest_offset()) + " m");
  }
}

void Model::start_hermite_dynamics() {
  for (auto& runtime : hermite_) {
    const line::EndDirections directions = hermite_end_directions(*runtime, time_);
    runtime->stepper->initialize(runtime->committed,
                                 {point_motion(runtime->point_a, time_), point_motion(runtime->point_b, time_)}, time_,
                                 &directions);
    runtime->end_force = runtime->stepper->end_forces(runtime->committed);
    runtime->end_moment = runtime->stepper->end_moments(runtime->committed);
    runtime->dynamic = true;
  }
}

void Model::step_hermite_lines(double t, double dt) {
  for (auto& runtime : hermite_) {
    runtime->trial.q = runtime->committed.q;
    runtime->trial.v = runtime->committed.v;
    runtime->trial.a = runtime->committed.a;
    runtime->trial.force = runtime->committed.force;
    runtime->trial.friction_anchors = runtime->committed.friction_anchors;
    const dynamics::EndMotions start{point_motion(runtime->point_a, t), point_motion(runtime->point_b, t)};
    const dynamics::EndMotions next{point_motion(runtime->point_a, t + dt), point_motion(runtime->point_b, t + dt)};
    const line::EndDirections directions_start = hermite_end_directions(*runtime, t);
    const line::EndDirections directions_next = hermite_end_directions(*runtime, t + dt);
    const dynamics::HermiteAdvanceReport report =
        runtime->stepper->advance(runtime->trial, t, dt, start, next, &directions_start, &directions_next);
    last_iterations_ += report.iterations;
    last_max_iterations_ = std::max(last_max_iterations_, report.iterations);
    // Nothing is committed yet: a failed cable stops the step before any line commits.
    if (!report.converged)
      throw ConvergenceError(cable_name(runtime->spec.id) + " at t = " + format_value(t + dt), "dynamic step",
                             "did not converge even with " + std::to_string(report.substeps) +
                                 " substeps (recovery_max_substeps); residual",
                             format_value(report.residual_norm));
    runtime->trial_end_force = runtime->stepper->end_forces(runtime->trial);
    runtime->trial_end_moment = runtime->stepper->end_moments(runtime->trial);
  }
}

void Model::commit_hermite_lines() {
  for (auto& runtime : hermite_) {
    std::swap(runtime->committed, runtime->trial);
    runtime->end_force = runtime->trial_end_force;
    runtime->end_moment = runtime->trial_end_moment;
  }
}

void Model::refresh_hermite_results() {
  for (std::size_t k = 0; k < hermite_.size(); ++k) {
    HermiteRuntime& runtime = *hermite_[k];
    HermiteLineResult& out = hermite_results_[k];
    const line::HermiteLine& line = *runtime.line;
    out.state = &runtime.committed;
    node_positions(runtime.committed.q, out.positions);
    node_positions(runtime.committed.v, out.velocities);
    node_positions(runtime.committed.a, out.accelerations);
    out.end_force = runtime.end_force;
    out.element_tension = line.element_mean_axial_force(runtime.committed.q);
    out.node_curvature = line.node_curvature(runtime.committed.q);
    const auto& elements = line.elements();
    const int nodes = line.node_count();
    out.node_bend_moment.resize(nodes);
    for (int i = 0; i < nodes; ++i) {
      const double left = i > 0 ? elements[i - 1].params.bending_stiffness : elements[i].params.bending_stiffness;
      const double right = i < line.element_count() ? elements[i].params.bending_stiffness : left;
      out.node_bend_moment[i] = 0.5 * (left + right) * out.node_curvature[i];
    }
    // At a restrained end the bending moment is the connection moment (spec: they are equal at
    // equilibrium; the connection moment is the weak-form one, exact on any mesh).
    if (runtime.spec.connections.a.restrained()) out.node_bend_moment[0] = runtime.end_moment.head<3>().norm();
    if (runtime.spec.connections.b.restrained()) out.node_bend_moment[nodes - 1] = runtime.end_moment.tail<3>().norm();
    point_results_[runtime.point_a].force += out.end_force.head<3>();
    point_results_[runtime.point_b].force += out.end_force.tail<3>();
  }
}

Eigen::Matrix<double, 6, 1> Model::hermite_end_reactions(int k) const {
  const HermiteRuntime& runtime = *hermite_.at(k);
  return runtime.stepper->end_reactions(runtime.committed, time_);
}

Model::HermiteMemory Model::hermite_memory(int k) const {
  const HermiteRuntime& runtime = *hermite_.at(k);
  return {runtime.committed, runtime.end_force, runtime.end_moment};
}

void Model::set_hermite_memory(int k, const HermiteMemory& memory) {
  HermiteRuntime& runtime = *hermite_.at(k);
  runtime.committed = memory.state;
  runtime.end_force = memory.end_force;
  runtime.end_moment = memory.end_moment;
}

HermiteRunStats Model::hermite_stats() const {
  HermiteRunStats stats;
  for (const auto& runtime : hermite_) {
    const dynamics::HermiteLineStepper& stepper = *runtime->stepper;
    stats.subdivided_intervals += stepper.subdivided_intervals();
    stats.largest_subdivision = std::max(stats.largest_subdivision, stepper.largest_subdivision());
    stats.factorisations += stepper.factorisations();
    const dynamics::TensileEvent& event = stepper.worst_tensile_event();
    if (event.occurred && (!stats.worst_tensile.occurred ||
                           event.mean_force - event.threshold < stats.worst_tensile.mean_force - stats.worst_tensile.threshold)) {
      stats.worst_tensile = event;
      stats.tensile_line = runtime->spec.id;
    }
  }
  return stats;
}

}  // namespace cabledyn::model
