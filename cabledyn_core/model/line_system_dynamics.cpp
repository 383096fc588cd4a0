// The monolithic junction scheme for the free points (spec "Rigid-body time integration",
// bodyScheme monolithic; the staggered scheme is model/line_system_staggered.cpp): a multilevel
// Newton on the end-of-step accelerations of the points.
// For a trial acceleration every attached line is stepped from its committed state with the
// end motion prescribed (the point's Newmark kinematics), and returns its reaction at the
// alpha level f_e = -R_E and its condensed dynamic end stiffness K_e = S_EE - S_EF S_FF^-1 S_FE;
// the junction Jacobian is the point's own part plus beta dt^2 K_e. Points keep the lines'
// generalised-alpha parameters. A step that does not converge in twelve iterations is retried
// as two half steps, to a depth of six, then stops naming the point with the largest residual.
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/model/model_runtime.hpp"

namespace cabledyn::model {
namespace {

constexpr int kMaxIterations = 12;
constexpr int kMaxDepth = 6;
constexpr int kRefreshEvery = 20;
constexpr double kTolerance = 1e-6;
constexpr double kPredictorTolerance = 1e-9;

struct JunctionLoads {
  statics::Vector6 force{statics::Vector6::Zero()};  // alpha-level reaction on End A, End B
  statics::Matrix6 stiffness{statics::Matrix6::Zero()};
  bool stiffness_ok{false};
};

// The alpha-level residual of a stepped line at its end rows, and optionally its effective
// tangent condensed onto the ends; the same state, loads and weights as the line step.
JunctionLoads junction_loads(const line::TensionLine& line, const dynamics::GeneralisedAlpha& s,
                             const env::FluidField* fluid, const dynamics::TensionLineState& committed,
                             const dynamics::TensionLineState& next, double t, double dt, bool with_stiffness) {
  const double t_alpha = t + (1.0 - s.alpha_f) * dt;
  const int n = line.dof_count();
  const Eigen::VectorXd q = (1.0 - s.alpha_f) * next.q + s.alpha_f * committed.q;
  const Eigen::VectorXd v = (1.0 - s.alpha_f) * next.v + s.alpha_f * committed.v;
  const Eigen::VectorXd a = (1.0 - s.alpha_m) * next.a + s.alpha_m * committed.a;
  std::vector<env::FluidSample> samples(line.node_count());
  if (fluid) line.sample_fluid(*fluid, q, t_alpha, samples);
  line::EvaluationOptions options;
  options.time = t_alpha;
  if (line.has_friction()) options.friction = {line::FrictionMode::kStickSlip, &committed.friction_anchors, nullptr};
  options.end_a_element = dynamics::alpha_level_element(line, s, committed.end_a_element, next.end_a_element);
  const std::vector<int> all = line.all_dofs_map();
  const int width = line.bandwidth(all);
  math::BandMatrix tangent(n, width, width);
  Eigen::VectorXd residual(n);
  line.evaluate({q, v, a}, samples, options, residual, with_stiffness ? &tangent : nullptr, all,
                {s.mass_weight(dt), s.stiffness_weight(), s.damping_weight(dt)}, {});
  JunctionLoads out;
  out.force << -residual.segment<3>(0), -residual.segment<3>(n - 3);
  if (with_stiffness) {
    const std::optional<statics::Matrix6> condensed = statics::condense_onto_ends(tangent);
    out.stiffness_ok = condensed.has_value();
    if (condensed) out.stiffness = *condensed;
  }
  return out;
}

// Newmark kinematics of a point from its end-of-step acceleration.
dynamics::EndMotion point_at(const dynamics::GeneralisedAlpha& s, const dynamics::EndMotion& start,
                             const Eigen::Vector3d& a_next, double dt) {
  dynamics::EndMotion out;
  out.acceleration = a_next;
  out.velocity = start.velocity + dt * ((1.0 - s.gamma) * start.acceleration + s.gamma * a_next);
  out.position = start.position + dt * start.velocity +
                 dt * dt * ((0.5 - s.beta) * start.acceleration + s.beta * a_next);
  return out;
}

}  // namespace

dynamics::EndMotions Model::system_line_ends(const LineRuntime& runtime, const std::vector<dynamics::EndMotion>& points,
                                            double t) const {
  dynamics::EndMotions ends;
  const int free_a = free_of_point_[runtime.point_a], free_b = free_of_point_[runtime.point_b];
  ends.a = free_a >= 0 ? points[free_a] : point_motion(runtime.point_a, t);
  ends.b = free_b >= 0 ? points[free_b] : point_motion(runtime.point_b, t);
  ends.end_a_element = control_element(runtime, t);
  return ends;
}

object::PointLoad Model::free_point_load(int k, const Eigen::Vector3d& q, const Eigen::Vector3d& v, double t) const {
  const FreePoint& p = free_points_[k];
  const object::PointFluid point_fluid{spec_.environment.water_density, spec_.environment.gravity};
  // The host's samples replace the deck's fluid at the point, so neither is counted twice.
  if (host_point_fluid_.density > 0.0)
    return object::evaluate_host_point_load(p.params, point_fluid, q, v, host_point_fluid_.samples[p.point],
                                            host_point_fluid_.density);
  const env::FluidField* fluid = dynamic_fluid();
  const env::FluidSample sample = fluid ? fluid->sample(q, t) : env::FluidSample{};
  return object::evaluate_point_load(p.params, point_fluid, q, v, sample);
}

void Model::start_free_point_dynamics() {
  // Both schemes start from the instantaneous acceleration of the initial state: with the
  // lines' interiors following the points (M_ff a_f = f_f - M_fp a_p), the end reaction is
  // affine in the point accelerations, f_e = f_0 + D a_p (D the condensed mass, negative).
  const int size = 3 * static_cast<int>(free_points_.size());
  Eigen::MatrixXd matrix = Eigen::MatrixXd::Zero(size, size);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
  for (std::size_t k = 0; k < free_points_.size(); ++k) {
    const FreePoint& p = free_points_[k];
    const object::PointLoad load =
        free_point_load(static_cast<int>(k), p.committed.position, p.committed.velocity, time_);
    matrix.block<3, 3>(3 * k, 3 * k) += (p.params.mass + load.added_mass) * Eigen::Matrix3d::Identity();
    rhs.segment<3>(3 * k) += load.force;
  }
  for (const int l : system_lines_) {
    LineRuntime& runtime = *lines_[l];
    const dynamics::EndLoads loads = runtime.stepper->end_loads_with_derivatives(runtime.committed, time_);
    const int index[2] = {free_of_point_[runtime.point_a], free_of_point_[runtime.point_b]};
    for (int r = 0; r < 2; ++r) {
      if (index[r] < 0) continue;
      rhs.segment<3>(3 * index[r]) += loads.force.segment<3>(3 * r);
      for (int c = 0; c < 2; ++c) {
        // A held end's acceleration is prescribed: its part of D a belongs to f_0.
        const Eigen::Vector3d a_c = index[c] < 0 ? (c == 0 ? end_motions(runtime, time_).a.acceleration
                                                           : end_motions(runtime, time_).b.acceleration)
                                                 : Eigen::Vector3d::Zero();
        rhs.segment<3>(3 * index[r]) += loads.d_da.block<3, 3>(3 * r, 3 * c) * a_c;
        if (index[c] >= 0) matrix.block<3, 3>(3 * index[r], 3 * index[c]) -= loads.d_da.block<3, 3>(3 * r, 3 * c);
      }
    }
  }
  const Eigen::VectorXd a = matrix.fullPivLu().solve(rhs);
  if (!a.allFinite())
    throw ConvergenceError(free_points_.front().name, "initial acceleration",
                           "could not be solved: the point and line-end mass is singular");
  for (std::size_t k = 0; k < free_points_.size(); ++k) free_points_[k].committed.acceleration = a.segment<3>(3 * k);
  for (const int l : system_lines_) {
    LineRuntime& runtime = *lines_[l];
    runtime.stepper->initialize(runtime.committed, end_motions(runtime, time_), time_);
  }
}

bool Model::system_attempt(const SystemState& start, double t, double dt, SystemState& result,
                           double& worst_ratio, int& worst_point) {
  const dynamics::GeneralisedAlpha& s = lines_[system_lines_.front()]->stepper->scheme();
  const env::FluidField* fluid = spec_.sea ? spec_.sea.get() : (spec_.current ? &*spec_.current : nullptr);
  const object::PointFluid point_fluid{spec_.environment.water_density, spec_.environment.gravity};
  const int count = static_cast<int>(free_points_.size());
  const double t_alpha = t + (1.0 - s.alpha_f) * dt;

  Eigen::VectorXd a(3 * count);
  for (int k = 0; k < count; ++k) a.segment<3>(3 * k) = start.points[k].acceleration;  // predictor
  Eigen::VectorXd residual(3 * count);
  Eigen::MatrixXd jacobian(3 * count, 3 * count);
  result.points.resize(count);
  result.lines.resize(system_lines_.size());
  std::vector<JunctionLoads> loads(system_lines_.size());
  bool refreshed_any = false;

  for (int iteration = 0; iteration <= kMaxIterations; ++iteration) {
    for (int k = 0; k < count; ++k) result.points[k] = point_at(s, start.points[k], a.segment<3>(3 * k), dt);
    // Refresh rules of the spec: every twenty steps, after a step that needed more than two
    // iterations, from the third iteration on; and whenever dt changed (halving).
    const bool refresh = steps_since_refresh_ >= kRefreshEvery || last_junction_iterations_ > 2 || iteration >= 2 ||
                         (!refreshed_any && junction_stats_.steps == 0);
    for (std::size_t j = 0; j < system_lines_.size(); ++j) {
      LineRuntime& runtime = *lines_[system_lines_[j]];
      const dynamics::EndMotions ends = system_line_ends(runtime, result.points, t + dt);
      const dynamics::StepOutcome outcome = runtime.stepper->step(start.lines[j], t, dt, ends, result.lines[j]);
      last_iterations_ += outcome.iterations;
      if (!outcome.converged) return false;
      const bool stale = runtime.end_stiffness_dt != dt;
      loads[j] = junction_loads(*runtime.line, s, fluid, start.lines[j], result.lines[j], t, dt, refresh || stale);
      if (refresh || stale) {
        if (!loads[j].stiffness_ok) return false;
        runtime.end_stiffness = loads[j].stiffness;
        runtime.end_stiffness_dt = dt;
        ++junction_stats_.stiffness_refreshes;
        refreshed_any = true;
      }
    }
    if (refresh) steps_since_refresh_ = 0;

    // Junction residuals G = M_p a_alpha - F_p(q_alpha, v_alpha, t_alpha) - sum f_e, and the
    // point's own Jacobian (mass and drag) plus beta dt^2 K_e of its lines.
    jacobian.setZero();
    worst_ratio = 0.0;
    for (int k = 0; k < count; ++k) {
      const FreePoint& p = free_points_[k];
      const dynamics::EndMotion& next = result.points[k];
      const Eigen::Vector3d q_alpha = (1.0 - s.alpha_f) * next.position + s.alpha_f * start.points[k].position;
      const Eigen::Vector3d v_alpha = (1.0 - s.alpha_f) * next.velocity + s.alpha_f * start.points[k].velocity;
      const Eigen::Vector3d a_alpha = (1.0 - s.alpha_m) * next.acceleration + s.alpha_m * start.points[k].acceleration;
      const object::PointLoad load = free_point_load(k, q_alpha, v_alpha, t_alpha);
      const double mass = p.params.mass + load.added_mass;
      residual.segment<3>(3 * k) = mass * a_alpha - load.force;
      jacobian.block<3, 3>(3 * k, 3 * k) += (1.0 - s.alpha_m) * mass * Eigen::Matrix3d::Identity() -
                                            (1.0 - s.alpha_f) * s.gamma * dt * load.d_force_dv;
      double scale = std::max(std::abs(object::net_weight(p.params, point_fluid)), p.force_floor);
      for (const FreePoint::Attachment& attachment : p.attachments) {
        const std::size_t j = std::find(system_lines_.begin(), system_lines_.end(), attachment.line) - system_lines_.begin();
        const Eigen::Vector3d f = loads[j].force.segment<3>(attachment.end_b ? 3 : 0);
        residual.segment<3>(3 * k) -= f;
        scale = std::max(scale, f.norm());
      }
      scale = std::max(scale, 1e-300);
      const double ratio = residual.segment<3>(3 * k).lpNorm<Eigen::Infinity>() / scale;
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst_point = k;
      }
    }
    const double tolerance = iteration == 0 ? kPredictorTolerance : kTolerance;
    if (worst_ratio <= tolerance) {
      last_junction_iterations_ = iteration;
      junction_stats_.iterations += iteration;
      return true;
    }
    if (iteration == kMaxIterations) break;
    for (std::size_t j = 0; j < system_lines_.size(); ++j) {
      const LineRuntime& runtime = *lines_[system_lines_[j]];
      const int index[2] = {free_of_point_[runtime.point_a], free_of_point_[runtime.point_b]};
      for (int r = 0; r < 2; ++r) {
        if (index[r] < 0) continue;
        for (int c = 0; c < 2; ++c)
          if (index[c] >= 0)
            jacobian.block<3, 3>(3 * index[r], 3 * index[c]) +=
                s.beta * dt * dt * runtime.end_stiffness.block<3, 3>(3 * r, 3 * c);
      }
    }
    const Eigen::VectorXd delta = jacobian.fullPivLu().solve(-residual);
    if (!delta.allFinite()) return false;
    a += delta;
  }
  last_junction_iterations_ = kMaxIterations;
  return false;
}

bool Model::system_interval(const SystemState& start, double t, double dt, int depth, SystemState& result,
                            double& worst_ratio, int& worst_point) {
  if (system_attempt(start, t, dt, result, worst_ratio, worst_point)) return true;
  if (depth == kMaxDepth) return false;
  junction_stats_.deepest_halving = std::max(junction_stats_.deepest_halving, depth + 1);
  SystemState half;
  if (!system_interval(start, t, 0.5 * dt, depth + 1, half, worst_ratio, worst_point)) return false;
  return system_interval(half, t + 0.5 * dt, 0.5 * dt, depth + 1, result, worst_ratio, worst_point);
}

void Model::advance_line_system(double t, double dt) {
  if (spec_.point_scheme == PointScheme::kStaggered) return advance_staggered_points(t, dt);
  SystemState start;
  for (const FreePoint& p : free_points_) start.points.push_back(p.committed);
  for (const int l : system_lines_) start.lines.push_back(lines_[l]->committed);
  SystemState result;
  double worst_ratio = 0.0;
  int worst_point = 0;
  const int deepest_before = junction_stats_.deepest_halving;
  junction_stats_.deepest_halving = 0;
  const bool ok = system_interval(start, t, dt, 0, result, worst_ratio, worst_point);
  if (junction_stats_.deepest_halving > 0) ++junction_stats_.subdivided_intervals;
  junction_stats_.deepest_halving = std::max(deepest_before, junction_stats_.deepest_halving);
  if (!ok) {
    throw ConvergenceError(free_points_[worst_point].name, "junction step",
                           "from t = " + format_value(t) + " s to " + format_value(t + dt) +
                               " s did not converge, even halved down to dt/64 (residual " +
                               format_value(worst_ratio) + " of the point's force scale)");
  }
  commit_line_system(result, t, dt);
}

void Model::commit_line_system(const SystemState& result, double t, double dt) {
  // Checked before anything commits: a non-finite point stops the run with nothing changed.
  for (int k = 0; k < static_cast<int>(free_points_.size()); ++k)
    if (!result.points[k].position.allFinite() || !result.points[k].velocity.allFinite())
      throw ConvergenceError(free_points_[k].name, "motion", "became non-finite", format_value(t + dt));
  for (int k = 0; k < static_cast<int>(free_points_.size()); ++k) free_points_[k].committed = result.points[k];
  for (std::size_t j = 0; j < system_lines_.size(); ++j) {
    LineRuntime& runtime = *lines_[system_lines_[j]];
    dynamics::assign_state(result.lines[j], runtime.committed);
  }
  ++junction_stats_.steps;
  ++steps_since_refresh_;
}

}  // namespace cabledyn::model
