// The static force balance of the free points (spec "Static equilibrium": Connect and Free
// points placed at their force balance; "Rigid-body initial condition" with points as the only
// unknowns). The residual of a point sums the end forces of its lines, each re-solved for the
// moved ends from its accepted shape (statics/point_line_resolve), its weight and buoyancy and
// its current drag at rest; the Jacobian takes each line's condensed static stiffness and the
// points' own loads by central differences. statics/point_equilibrium drives it.
#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/model/model_runtime.hpp"
#include "cabledyn_core/statics/point_equilibrium.hpp"

namespace cabledyn::model {
namespace {

// Below this fraction of EA / L the condensed stiffness of a line "vanishes" (a slack line):
// the solve then takes central differences of the whole residual.
constexpr double kSlackStiffness = 1e-12;

class FreePointStatics final : public statics::PointSystem {
 public:
  struct Line {
    const line::TensionLine* line{nullptr};
    int free_a{-1}, free_b{-1};  // free point index of each end, or -1 (held)
    Eigen::Vector3d held_a{Eigen::Vector3d::Zero()}, held_b{Eigen::Vector3d::Zero()};
    Eigen::VectorXd accepted;    // node positions the next re-solve starts from
    statics::LineEndStatics trial;
    bool ever_cold{false};
  };
  struct Point {
    std::string name;
    object::PointParams params;
  };

  FreePointStatics(std::vector<Line> lines, std::vector<Point> points, const env::Environment& environment,
                   const env::FluidField* current, MessageSink* messages)
      : lines_(std::move(lines)), points_(std::move(points)), current_(current), messages_(messages) {
    fluid_ = {environment.water_density, environment.gravity};
    for (const Line& l : lines_) {
      length_scale_ = std::max(length_scale_, l.line->unstretched_length());
      stiffness_scale_ = std::max(stiffness_scale_, l.line->largest_axial_stiffness() / l.line->unstretched_length());
    }
  }

  int size() const override { return 3 * static_cast<int>(points_.size()); }
  std::string object_name(int k) const override { return points_[k / 3].name; }
  double length_scale() const override { return length_scale_; }
  double stiffness_scale() const override { return stiffness_scale_; }
  std::vector<Line>& lines() { return lines_; }

  statics::PointSystemEvaluation evaluate(const Eigen::VectorXd& x) override {
    statics::PointSystemEvaluation out;
    out.residual = own_loads(x);
    out.jacobian = own_jacobian(x);
    out.force_scale = 0.0;
    for (const Point& p : points_) out.force_scale = std::max(out.force_scale, std::abs(object::net_weight(p.params, fluid_)));
    for (Line& l : lines_) {
      l.trial = solve(l, x);
      add_end_forces(l, l.trial.end_force, out.residual);
      out.force_scale = std::max({out.force_scale, l.trial.end_force.head<3>().norm(), l.trial.end_force.tail<3>().norm()});
      const double axial = l.line->largest_axial_stiffness() / l.line->unstretched_length();
      const bool vanishing = l.trial.stiffness.cwiseAbs().maxCoeff() < kSlackStiffness * axial;
      if (!l.trial.stiffness_valid || vanishing) {
        out.analytic = false;
        continue;
      }
      // d(end force)/d(end positions) = -K_c; the rows and columns of held ends drop out.
      const int index[2] = {l.free_a, l.free_b};
      for (int r = 0; r < 2; ++r) {
        if (index[r] < 0) continue;
        for (int c = 0; c < 2; ++c) {
          if (index[c] < 0) continue;
          out.jacobian.block<3, 3>(3 * index[r], 3 * index[c]) -= l.trial.stiffness.block<3, 3>(3 * r, 3 * c);
        }
      }
    }
    out.force_scale = std::max(out.force_scale, 1e-300);
    return out;
  }

  Eigen::VectorXd residual_at(const Eigen::VectorXd& x) override {
    Eigen::VectorXd residual = own_loads(x);
    for (Line& l : lines_) add_end_forces(l, solve(l, x).end_force, residual);
    return residual;
  }

  void accept() override {
    for (Line& l : lines_) {
      l.accepted = l.trial.q;
      l.ever_cold = l.ever_cold || l.trial.cold;
    }
  }

 private:
  Eigen::Vector3d end_position(const Line& l, bool end_b, const Eigen::VectorXd& x) const {
    const int index = end_b ? l.free_b : l.free_a;
    if (index < 0) return end_b ? l.held_b : l.held_a;
    return x.segment<3>(3 * index);
  }

  statics::LineEndStatics solve(const Line& l, const Eigen::VectorXd& x) const {
    return statics::resolve_line_for_ends(*l.line, &l.accepted, end_position(l, false, x), end_position(l, true, x),
                                          current_, messages_);
  }

  static void add_end_forces(const Line& l, const statics::Vector6& force, Eigen::VectorXd& residual) {
    if (l.free_a >= 0) residual.segment<3>(3 * l.free_a) += force.head<3>();
    if (l.free_b >= 0) residual.segment<3>(3 * l.free_b) += force.tail<3>();
  }

  Eigen::Vector3d own_load(const Point& p, const Eigen::Vector3d& position) const {
    const env::FluidSample sample = current_ ? current_->sample(position, 0.0) : env::FluidSample{};
    return object::evaluate_point_load(p.params, fluid_, position, Eigen::Vector3d::Zero(), sample).force;
  }

  Eigen::VectorXd own_loads(const Eigen::VectorXd& x) const {
    Eigen::VectorXd residual(size());
    for (std::size_t k = 0; k < points_.size(); ++k) residual.segment<3>(3 * k) = own_load(points_[k], x.segment<3>(3 * k));
    return residual;
  }

  // The points' own loads by central differences (a depth-varying current, the waterline).
  Eigen::MatrixXd own_jacobian(const Eigen::VectorXd& x) const {
    Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(size(), size());
    const double h = 1e-6 * length_scale_;
    for (std::size_t k = 0; k < points_.size(); ++k) {
      for (int d = 0; d < 3; ++d) {
        Eigen::Vector3d plus = x.segment<3>(3 * k), minus = plus;
        plus[d] += h;
        minus[d] -= h;
        jacobian.block<3, 1>(3 * k, 3 * k + d) = (own_load(points_[k], plus) - own_load(points_[k], minus)) / (2.0 * h);
      }
    }
    return jacobian;
  }

  std::vector<Line> lines_;
  std::vector<Point> points_;
  const env::FluidField* current_;
  MessageSink* messages_;
  object::PointFluid fluid_;
  double length_scale_{1.0};
  double stiffness_scale_{0.0};
};

}  // namespace

void Model::commit_resolved_line(int l, const statics::LineEndStatics& trial, const std::string& moved) {
  LineRuntime& runtime = *lines_[l];
  runtime.committed.q = trial.q;
  runtime.committed.v.setZero();
  runtime.committed.a.setZero();
  // Friction springs at rest on the nodes (a warm re-solve carries no friction force), or the
  // cold solve's anchors when that solve produced the accepted shape.
  const Eigen::VectorXd anchors = trial.cold ? trial.cold_result.friction_anchors : Eigen::VectorXd();
  runtime.committed.friction_anchors = anchors;
  runtime.trial.friction_anchors = anchors;
  line_results_[l].static_positions = trial.q;
  if (trial.cold) {
    line_results_[l].static_seed = trial.cold_result.seed;
    line_results_[l].static_stage = trial.cold_result.stage;
  } else {
    line_results_[l].static_stage.append(", re-solved for the ").append(moved);
  }
}

void Model::solve_free_point_statics() {
  std::vector<FreePointStatics::Line> lines;
  for (const int l : system_lines_) {
    const LineRuntime& runtime = *lines_[l];
    FreePointStatics::Line line;
    line.line = runtime.line.get();
    line.free_a = free_of_point_[runtime.point_a];
    line.free_b = free_of_point_[runtime.point_b];
    // Held ends at their t = 0 position (a vessel or body point: carried by its pose).
    line.held_a = point_motion(runtime.point_a, 0.0).position;
    line.held_b = point_motion(runtime.point_b, 0.0).position;
    line.accepted = runtime.committed.q;  // the line solved with the points held
    lines.push_back(std::move(line));
  }
  std::vector<FreePointStatics::Point> points;
  Eigen::VectorXd x0(3 * free_points_.size());
  for (std::size_t k = 0; k < free_points_.size(); ++k) {
    points.push_back({free_points_[k].name, free_points_[k].params});
    x0.segment<3>(3 * k) = spec_.points[free_points_[k].point].position;
  }
  const env::FluidField* current = spec_.current ? &*spec_.current : nullptr;
  FreePointStatics system(std::move(lines), std::move(points), spec_.environment, current, messages_);
  const statics::PointEquilibriumResult result = statics::solve_point_equilibrium(system, x0, spec_.point_statics);

  for (std::size_t k = 0; k < free_points_.size(); ++k) {
    free_points_[k].committed = {result.x.segment<3>(3 * k), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  }
  for (std::size_t s = 0; s < system_lines_.size(); ++s)
    commit_resolved_line(system_lines_[s], system.lines()[s].trial, "free points");
  point_statics_ = {result.solver, result.iterations, result.residual_norm, result.force_scale,
                    result.difference_jacobian};
  if (messages_)
    messages_->info("free points at their static force balance by " + result.solver + " (" +
                    std::to_string(result.iterations) + " iterations, residual " + format_value(result.residual_norm) +
                    " N of " + format_value(result.force_scale) + " N)");
}

}  // namespace cabledyn::model
