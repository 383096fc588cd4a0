// The staggered scheme for the free points (spec "Attached objects and line ends", Free
// points; "Mixed topologies": points "integrated on their summed end loads within the line
// step"; bodyScheme staggered, and the motionFile, FAILURE and coupled routes). Each step first
// advances every free point with implicit-Euler kinematics, v1 = v0 + dt a1, x1 = x0 + dt v1,
// on its own loads and the summed loads of its line ends at the step-start state, the ends' own
// blocks linearly implicit (end-node mass and added mass, end-segment elastic tangent and axial
// damping: dynamics/line_end_blocks); then steps each attached line from its committed state
// with the point's new motion prescribed at the end. A light or massless connector is stable at
// any dt: its 3x3 solve holds its line ends' mass and segment stiffness. First order in dt.
#include <algorithm>
#include <vector>

#include <Eigen/Dense>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/dynamics/line_end_blocks.hpp"
#include "cabledyn_core/model/model_runtime.hpp"

namespace cabledyn::model {
namespace {

constexpr int kMaxDepth = 6;  // halving down to dt/64, as the junction scheme and the line steps

}  // namespace

bool Model::staggered_attempt(const SystemState& start, double t, double dt, SystemState& result, int& failed_line,
                              dynamics::StepOutcome& failed_outcome) {
  const env::FluidField* fluid = dynamic_fluid();
  const int count = static_cast<int>(free_points_.size());
  result.points.resize(count);
  result.lines.resize(system_lines_.size());

  // Each point's 3x3 equation in its end-of-step acceleration a1, from
  //   (m + m_a) a1 = F(x0, v0) + D (v1 - v0) + sum [g - M_EE a1 - K_E (x1 - x0) - C_E (v1 - v0)]
  // with v1 - v0 = dt a1 and x1 - x0 = dt v0 + dt^2 a1 (D = dF/dv: the point's drag, linearised).
  std::vector<Eigen::Matrix3d> matrix(count);
  std::vector<Eigen::Vector3d> rhs(count);
  for (int k = 0; k < count; ++k) {
    const FreePoint& p = free_points_[k];
    const dynamics::EndMotion& s0 = start.points[k];
    const object::PointLoad load = free_point_load(k, s0.position, s0.velocity, t);
    matrix[k] = (p.params.mass + load.added_mass) * Eigen::Matrix3d::Identity() - dt * load.d_force_dv;
    rhs[k] = load.force;
  }
  for (std::size_t j = 0; j < system_lines_.size(); ++j) {
    const LineRuntime& runtime = *lines_[system_lines_[j]];
    const dynamics::LineEndBlocks blocks = dynamics::line_end_blocks(*runtime.line, start.lines[j], fluid, t);
    const int index[2] = {free_of_point_[runtime.point_a], free_of_point_[runtime.point_b]};
    const dynamics::LineEndBlock* end[2] = {&blocks.a, &blocks.b};
    for (int e = 0; e < 2; ++e) {
      const int k = index[e];
      if (k < 0) continue;
      // Several lines meeting at a point all enter its solve; a line between two free points
      // couples them only through its step-start state (each point's solve stays 3x3).
      matrix[k] += end[e]->mass + dt * end[e]->damping + dt * dt * end[e]->stiffness;
      rhs[k] += end[e]->load - dt * end[e]->stiffness * start.points[k].velocity;
    }
  }
  for (int k = 0; k < count; ++k) {
    const dynamics::EndMotion& s0 = start.points[k];
    dynamics::EndMotion& s1 = result.points[k];
    s1.acceleration = matrix[k].fullPivLu().solve(rhs[k]);
    s1.velocity = s0.velocity + dt * s1.acceleration;
    s1.position = s0.position + dt * s1.velocity;
    if (!s1.position.allFinite() || !s1.velocity.allFinite() || !s1.acceleration.allFinite())
      throw ConvergenceError(free_points_[k].name, "motion",
                             "became non-finite in the staggered step from t = " + format_value(t) + " s to " +
                                 format_value(t + dt) + " s (its mass, added mass and line-end blocks are singular)");
  }

  // The lines, each from its committed state, with the points' new motion at their ends.
  for (std::size_t j = 0; j < system_lines_.size(); ++j) {
    LineRuntime& runtime = *lines_[system_lines_[j]];
    const dynamics::EndMotions ends = system_line_ends(runtime, result.points, t + dt);
    const dynamics::StepOutcome outcome = runtime.stepper->step(start.lines[j], t, dt, ends, result.lines[j]);
    last_iterations_ += outcome.iterations;
    last_max_iterations_ = std::max(last_max_iterations_, outcome.iterations);
    if (!outcome.converged) {
      failed_line = system_lines_[j];
      failed_outcome = outcome;
      return false;
    }
  }
  return true;
}

bool Model::staggered_interval(const SystemState& start, double t, double dt, int depth, SystemState& result,
                               int& failed_line, dynamics::StepOutcome& failed_outcome) {
  if (staggered_attempt(start, t, dt, result, failed_line, failed_outcome)) return true;
  if (depth == kMaxDepth) return false;
  junction_stats_.deepest_halving = std::max(junction_stats_.deepest_halving, depth + 1);
  SystemState half;
  if (!staggered_interval(start, t, 0.5 * dt, depth + 1, half, failed_line, failed_outcome)) return false;
  return staggered_interval(half, t + 0.5 * dt, 0.5 * dt, depth + 1, result, failed_line, failed_outcome);
}

void Model::advance_staggered_points(double t, double dt) {
  SystemState start;
  for (const FreePoint& p : free_points_) start.points.push_back(p.committed);
  for (const int l : system_lines_) start.lines.push_back(lines_[l]->committed);
  SystemState result;
  int failed_line = system_lines_.empty() ? -1 : system_lines_.front();
  dynamics::StepOutcome failed_outcome;
  const int deepest_before = junction_stats_.deepest_halving;
  junction_stats_.deepest_halving = 0;
  const bool ok = staggered_interval(start, t, dt, 0, result, failed_line, failed_outcome);
  if (junction_stats_.deepest_halving > 0) ++junction_stats_.subdivided_intervals;
  junction_stats_.deepest_halving = std::max(deepest_before, junction_stats_.deepest_halving);
  if (!ok) {
    const std::string name = "line " + std::to_string(lines_[failed_line]->spec.id);
    throw ConvergenceError(name, "staggered point-system step",
                           "from t = " + format_value(t) + " s to " + format_value(t + dt) +
                               " s did not converge, even halved down to dt/64 (residual " +
                               format_value(failed_outcome.residual_norm) + " N against a force scale of " +
                               format_value(failed_outcome.force_scale) + " N)");
  }
  commit_line_system(result, t, dt);
}

}  // namespace cabledyn::model
