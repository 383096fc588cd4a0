// The static pose of the free Rigid6 bodies (spec "Rigid-body initial condition"): the
// unknowns of each body are its reference position and a rotation vector on SO(3) about its
// deck orientation, R = exp([theta]x) R_deck, multiplied by the body's length scale L (its
// largest attachment arm), so x = [r; L theta]; its residual rows are the net force and the
// net moment about the reference point divided by L. The loads are those the dynamic step
// applies at rest (weight, buoyancy, hydrostatic restoring, the steady current's drag, seabed
// contact, the EXTERNAL LOADS force) plus the end force of every attached line, re-solved to
// its static equilibrium for the moved ends from its accepted shape (statics/point_line_resolve).
// statics/point_equilibrium drives it (trust region, acceptance, convergence below 1e-9 of the
// largest weight or line force, stability) with a central-difference Jacobian of the whole
// residual. A body's lines do not reach a Free/Connect point (refused by name), so the bodies
// and the free points balance separately. A finite-EI cable pinned to a body enters with its
// axial stiffness and weight only (spec): as the EI = 0 line of its sections; its own shape is
// solved afterwards, with its bending stiffness, at the equilibrium pose (Model::solve_statics).
#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/rotation.hpp"
#include "cabledyn_core/model/model_runtime.hpp"
#include "cabledyn_core/statics/point_equilibrium.hpp"
#include "cabledyn_core/statics/tension_line_statics.hpp"

namespace cabledyn::model {
namespace {

class FreeBodyStatics final : public statics::PointSystem {
 public:
  struct Line {
    const line::TensionLine* line{nullptr};
    int body_a{-1}, body_b{-1};  // free body index of each end, or -1 (held)
    Eigen::Vector3d offset_a{Eigen::Vector3d::Zero()}, offset_b{Eigen::Vector3d::Zero()};  // body frame
    Eigen::Vector3d held_a{Eigen::Vector3d::Zero()}, held_b{Eigen::Vector3d::Zero()};
    Eigen::VectorXd accepted;
    statics::LineEndStatics trial;
  };
  struct Body {
    std::string name;
    object::RigidBodyParams params;
    Eigen::Matrix3d start_rotation;
    double length_scale{1.0};
  };

  FreeBodyStatics(std::vector<Line> lines, std::vector<Body> bodies, const env::Environment& environment,
                  const env::FluidField* current, MessageSink* messages)
      : lines_(std::move(lines)), bodies_(std::move(bodies)), environment_(environment), current_(current),
        messages_(messages) {
    for (const Body& b : bodies_) length_scale_ = std::max(length_scale_, b.length_scale);
  }

  int size() const override { return 6 * static_cast<int>(bodies_.size()); }
  std::string object_name(int k) const override { return bodies_[k / 6].name; }
  double length_scale() const override { return length_scale_; }
  std::vector<Line>& lines() { return lines_; }

  Eigen::Vector3d position(const Eigen::VectorXd& x, int b) const { return x.segment<3>(6 * b); }
  Eigen::Matrix3d rotation(const Eigen::VectorXd& x, int b) const {
    return math::so3_exp(x.segment<3>(6 * b + 3) / bodies_[b].length_scale) * bodies_[b].start_rotation;
  }

  statics::PointSystemEvaluation evaluate(const Eigen::VectorXd& x) override {
    statics::PointSystemEvaluation out;
    out.analytic = false;  // the solver takes central differences of residual_at()
    out.force_scale = 0.0;
    out.residual = own_loads(x, &out.force_scale);
    for (Line& l : lines_) {
      l.trial = solve(l, x);
      add_end_forces(l, x, l.trial.end_force, out.residual);
      out.force_scale = std::max({out.force_scale, l.trial.end_force.head<3>().norm(), l.trial.end_force.tail<3>().norm()});
    }
    out.force_scale = std::max(out.force_scale, 1e-300);
    return out;
  }

  Eigen::VectorXd residual_at(const Eigen::VectorXd& x) override {
    Eigen::VectorXd residual = own_loads(x, nullptr);
    for (Line& l : lines_) add_end_forces(l, x, solve(l, x).end_force, residual);
    return residual;
  }

  void accept() override {
    for (Line& l : lines_) l.accepted = l.trial.q;
  }

 private:
  Eigen::Vector3d end_position(const Line& l, bool end_b, const Eigen::VectorXd& x) const {
    const int b = end_b ? l.body_b : l.body_a;
    if (b < 0) return end_b ? l.held_b : l.held_a;
    return position(x, b) + rotation(x, b) * (end_b ? l.offset_b : l.offset_a);
  }

  statics::LineEndStatics solve(const Line& l, const Eigen::VectorXd& x) const {
    return statics::resolve_line_for_ends(*l.line, &l.accepted, end_position(l, false, x), end_position(l, true, x),
                                          current_, messages_);
  }

  void add_end_forces(const Line& l, const Eigen::VectorXd& x, const statics::Vector6& force,
                      Eigen::VectorXd& residual) const {
    for (const bool end_b : {false, true}) {
      const int b = end_b ? l.body_b : l.body_a;
      if (b < 0) continue;
      const Eigen::Vector3d f = force.segment<3>(end_b ? 3 : 0);
      const Eigen::Vector3d arm = end_position(l, end_b, x) - position(x, b);
      residual.segment<3>(6 * b) += f;
      residual.segment<3>(6 * b + 3) += arm.cross(f) / bodies_[b].length_scale;
    }
  }

  Eigen::VectorXd own_loads(const Eigen::VectorXd& x, double* force_scale) const {
    Eigen::VectorXd residual(size());
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      const Body& body = bodies_[b];
      object::BodyPose pose;
      pose.position = position(x, static_cast<int>(b));
      pose.rotation = rotation(x, static_cast<int>(b));
      const env::FluidSample sample = current_ ? current_->sample(pose.position, 0.0) : env::FluidSample{};
      const object::BodyLoads loads = object::evaluate_body_loads(body.params, environment_, pose, sample);
      residual.segment<3>(6 * b) = loads.load.head<3>();
      residual.segment<3>(6 * b + 3) = loads.load.tail<3>() / body.length_scale;
      if (force_scale) {
        const double weight = body.params.mass * environment_.gravity;
        const double buoyancy = environment_.water_density * environment_.gravity * body.params.volume;
        *force_scale = std::max({*force_scale, weight, buoyancy});
      }
    }
    return residual;
  }

  std::vector<Line> lines_;
  std::vector<Body> bodies_;
  const env::Environment& environment_;
  const env::FluidField* current_;
  MessageSink* messages_;
  double length_scale_{1.0};
};

}  // namespace

void Model::solve_free_body_statics() {
  std::vector<FreeBodyStatics::Body> bodies;
  std::vector<int> solved;  // free body index per statics body
  Eigen::VectorXd x0;
  for (std::size_t f = 0; f < free_bodies_.size(); ++f) {
    FreeBody& body = free_bodies_[f];
    if (spec_.bodies[body.body].free->at_deck_pose) continue;  // bodyIC deck
    bodies.push_back({body.name, body.params, body.committed.rotation, body.length_scale});
    solved.push_back(static_cast<int>(f));
    x0.conservativeResize(x0.size() + 6);
    x0.tail<6>() << body.committed.position, Eigen::Vector3d::Zero();
  }
  if (bodies.empty()) return;
  const auto statics_body = [&](int point) {
    const int b = body_of_point_[point];
    if (b < 0) return -1;
    const auto it = std::find(solved.begin(), solved.end(), free_body_of_body_[b]);
    return it == solved.end() ? -1 : static_cast<int>(it - solved.begin());
  };
  std::vector<FreeBodyStatics::Line> lines;
  std::vector<int> line_index;
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    const LineRuntime& runtime = *lines_[l];
    FreeBodyStatics::Line line;
    line.line = runtime.line.get();
    line.body_a = statics_body(runtime.point_a);
    line.body_b = statics_body(runtime.point_b);
    if (line.body_a < 0 && line.body_b < 0) continue;
    line.offset_a = spec_.points[runtime.point_a].position;
    line.offset_b = spec_.points[runtime.point_b].position;
    line.held_a = point_motion(runtime.point_a, 0.0).position;
    line.held_b = point_motion(runtime.point_b, 0.0).position;
    line.accepted = runtime.committed.q;  // solved with the bodies at their deck pose
    lines.push_back(std::move(line));
    line_index.push_back(static_cast<int>(l));
  }
  const env::FluidField* current = spec_.current ? &*spec_.current : nullptr;
  std::vector<std::unique_ptr<line::TensionLine>> surrogates;
  for (const auto& cable : hermite_) {
    FreeBodyStatics::Line line;
    line.body_a = statics_body(cable->point_a);
    line.body_b = statics_body(cable->point_b);
    if (line.body_a < 0 && line.body_b < 0) continue;
    std::vector<line::LineSection> sections;
    for (const line::HermiteSection& section : cable->spec.sections)
      sections.push_back({section.type, section.length, section.segments});
    const std::string name = "line " + std::to_string(cable->spec.id);
    surrogates.push_back(std::make_unique<line::TensionLine>(name, sections, spec_.environment));
    line.line = surrogates.back().get();
    line.offset_a = spec_.points[cable->point_a].position;
    line.offset_b = spec_.points[cable->point_b].position;
    line.held_a = point_motion(cable->point_a, 0.0).position;
    line.held_b = point_motion(cable->point_b, 0.0).position;
    line.accepted = statics::solve_tension_line_statics(*line.line, line.held_a, line.held_b, current, {}, messages_).q;
    if (messages_)
      messages_->info(name + ": a finite-EI line enters the free-body statics with its axial stiffness and weight "
                             "only; its bending shape is solved at the bodies' equilibrium");
    lines.push_back(std::move(line));
  }
  FreeBodyStatics system(std::move(lines), std::move(bodies), spec_.environment, current, messages_);
  const statics::PointEquilibriumResult result = statics::solve_point_equilibrium(system, x0, spec_.point_statics);

  for (std::size_t s = 0; s < solved.size(); ++s) {
    FreeBody& body = free_bodies_[solved[s]];
    body.committed.position = system.position(result.x, static_cast<int>(s));
    body.committed.rotation = system.rotation(result.x, static_cast<int>(s));
  }
  for (std::size_t s = 0; s < line_index.size(); ++s)  // the surrogates come after them
    commit_resolved_line(line_index[s], system.lines()[s].trial, "free bodies");
  if (messages_)
    messages_->info("free bodies at their static equilibrium by " + result.solver + " (" +
                    std::to_string(result.iterations) + " iterations, residual " + format_value(result.residual_norm) +
                    " N of " + format_value(result.force_scale) + " N)");
}

}  // namespace cabledyn::model
