// Free Rigid6 bodies on the staggered body scheme (spec "Rigid-body time integration",
// "bodyScheme staggered"; docs/bodies_vessels.md "Free Rigid6 bodies"). A step t -> t + dt:
//   1. the predictor moves each body to r_{n+1} = r_n + dt v_n + dt^2/2 a_n, the rotation
//      likewise on SO(3), R_{n+1} = exp([dt w_n + dt^2/2 alpha_n]x) R_n, so its points carry that
//      end motion (velocity v_n + dt a_n, acceleration a_n) into the line step;
//   2. the lines step to t + dt (model.cpp; a line system through its own advance);
//   3. the corrector solves the 6-DOF Newton-Euler equation about the reference point at
//      t + dt for (a, alpha)_{n+1}, with the stepped lines' end reactions and every body load
//      there, the velocity the trapezoidal v_n + dt/2 (a_n + a_{n+1}). Implicit in it: the
//      attached line-end nodes' inertia (each reaction corrected by -M_ee (a_end - a_end*),
//      M_ee the end node's own mass block) and the velocity derivative of the body drag,
//      seabed and external damping. The end nodes then take the corrected velocity and
//      acceleration of their attachments.
// The position update is explicit, so advance() divides dt into equal sub-steps with
// omega dt_sub <= 0.4 (free_body_substeps).
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/rotation.hpp"
#include "cabledyn_core/model/model_runtime.hpp"

namespace cabledyn::model {
namespace {

constexpr double kSubstepLimit = 0.4;   // omega dt_sub (spec "bodyScheme staggered")
constexpr int kMaxSubsteps = 1000;
constexpr int kCorrectorIterations = 30;
constexpr double kCorrectorTolerance = 1e-13;  // of the acceleration scale

using Vector6 = object::Vector6;
using Matrix6 = object::Matrix6;

// The 3 x 6 map from a body's twist acceleration (a, alpha) to a carried point's acceleration.
Eigen::Matrix<double, 3, 6> point_map(const Eigen::Vector3d& arm) {
  Eigen::Matrix<double, 3, 6> map;
  map.leftCols<3>() = Eigen::Matrix3d::Identity();
  map.rightCols<3>() = -math::hat(arm);
  return map;
}

object::BodyPose pose_of(const object::RigidMotion& m) { return {m.position, m.rotation, m.velocity, m.omega}; }

}  // namespace

void Model::build_free_bodies() {
  free_body_of_body_.assign(spec_.bodies.size(), -1);
  for (std::size_t b = 0; b < spec_.bodies.size(); ++b) {
    const BodySpec& body = spec_.bodies[b];
    if (!body.free) continue;
    FreeBody free;
    free.body = static_cast<int>(b);
    free.name = "body " + std::to_string(body.id);
    free.params = body.free->params;
    object::validate(free.params, free.name);
    free.committed = body.motion->at(0.0);
    free.committed.velocity.setZero();
    free.committed.acceleration.setZero();
    free.committed.omega.setZero();
    free.committed.alpha.setZero();
    for (std::size_t k = 0; k < spec_.points.size(); ++k)
      if (body_of_point_[k] == static_cast<int>(b))
        free.length_scale = std::max(free.length_scale, spec_.points[k].position.norm());
    // A finite-EI cable on a free body: End A pinned to it (its End B held); a held End B on
    // the body, or a restrained End A (the monolithic body scheme), is not run.
    for (const HermiteLineSpec& cable : spec_.hermite_lines) {
      const int a = point_index(cable.end_a_point), b_index = point_index(cable.end_b_point);
      const std::string name = "line " + std::to_string(cable.id);
      if (b_index >= 0 && body_of_point_[b_index] == static_cast<int>(b))
        throw InputError(name, "End B on " + free.name,
                         "a finite-EI cable's End B is held: only its End A may be on a free body");
      if (a >= 0 && body_of_point_[a] == static_cast<int>(b) && cable.connections.a.restrained())
        throw InputError(name, "End A on " + free.name,
                         "a clamped or rotational-spring End A on a free body needs the monolithic body scheme, "
                         "which is not built (a pinned End A runs)");
    }
    free_body_of_body_[b] = static_cast<int>(free_bodies_.size());
    if (messages_ && !body.free->staggered_requested && free_bodies_.empty())
      messages_->warning(free.name + ": the monolithic body scheme is not built; the free bodies run on bodyScheme "
                                  "staggered");
    free_bodies_.push_back(std::move(free));
  }
}

object::RigidMotion Model::body_motion(int b, double t) const {
  const int f = free_body_of_body_.empty() ? -1 : free_body_of_body_[b];
  if (f < 0) return spec_.bodies[b].motion->at(t);
  const FreeBody& body = free_bodies_[f];
  const bool at_step_end = body.stepping && t >= body.step_end - 1e-12 * std::max(1.0, std::abs(body.step_end));
  return at_step_end ? body.predicted : body.committed;
}

std::vector<object::RigidMotion> Model::free_body_motions() const {
  std::vector<object::RigidMotion> out;
  for (const FreeBody& body : free_bodies_) out.push_back(body.committed);
  return out;
}

void Model::set_free_body_motions(const std::vector<object::RigidMotion>& motions) {
  for (std::size_t f = 0; f < free_bodies_.size(); ++f) {
    free_bodies_[f].committed = motions.at(f);
    free_bodies_[f].stepping = false;
  }
}

int Model::free_body_substeps(double dt) const {
  // omega^2: the largest generalised eigenvalue of the stiffness (hydrostatic restoring plus
  // each attached line as the spring k_a t t^T + (T/L)(I - t t^T) carried to the reference
  // point) against the structural plus added mass.
  double omega = 0.0;
  for (const FreeBody& body : free_bodies_) {
    if (!spec_.bodies[body.body].free->substeps) continue;
    const object::RigidMotion& m = body.committed;
    Matrix6 stiffness = Matrix6::Zero();
    stiffness(2, 2) = body.params.c33;
    stiffness(3, 3) = body.params.c44;
    stiffness(4, 4) = body.params.c55;
    // An attached line end at `here`, its other end at `there`: the directional spring of its
    // chord, k_a = 1 / compliance along it and T / L across it.
    const auto add_line_spring = [&](int here, int there, double compliance, double tension) {
      const Eigen::Vector3d x = point_results_[here].motion.position;
      const Eigen::Vector3d chord = point_results_[there].motion.position - x;
      const double length = chord.norm();
      if (!(length > 0.0)) return;
      const Eigen::Vector3d t = chord / length;
      const Eigen::Matrix3d k = (1.0 / compliance) * t * t.transpose() +
                                (tension / length) * (Eigen::Matrix3d::Identity() - t * t.transpose());
      const Eigen::Matrix<double, 3, 6> map = point_map(x - m.position);
      stiffness += map.transpose() * k * map;
    };
    for (std::size_t l = 0; l < lines_.size(); ++l) {
      const LineRuntime& runtime = *lines_[l];
      double compliance = 0.0;
      for (const line::LineSection& section : runtime.spec.sections)
        compliance += section.length / section.type.axial_stiffness;
      for (const bool end_b : {false, true})
        if (body_of_point_[end_b ? runtime.point_b : runtime.point_a] == body.body)
          add_line_spring(end_b ? runtime.point_b : runtime.point_a, end_b ? runtime.point_a : runtime.point_b,
                          compliance, line_results_[l].end_force.segment<3>(end_b ? 3 : 0).norm());
    }
    for (const auto& cable : hermite_) {  // a pinned cable: the same directional spring
      double compliance = 0.0;
      for (const line::HermiteSection& section : cable->spec.sections)
        compliance += section.length / section.type.axial_stiffness;
      for (const bool end_b : {false, true})
        if (body_of_point_[end_b ? cable->point_b : cable->point_a] == body.body)
          add_line_spring(end_b ? cable->point_b : cable->point_a, end_b ? cable->point_a : cable->point_b,
                          compliance, cable->end_force.segment<3>(end_b ? 3 : 0).norm());
    }
    const object::BodyLoads loads = object::evaluate_body_loads(body.params, spec_.environment, pose_of(m), {});
    Matrix6 mass = object::body_mass_matrix(body.params, m.rotation);
    mass.topLeftCorner<3, 3>() += loads.added_mass * Eigen::Matrix3d::Identity();
    const Matrix6 symmetric = 0.5 * (stiffness + stiffness.transpose());
    Eigen::GeneralizedSelfAdjointEigenSolver<Matrix6> solver(symmetric, mass, Eigen::EigenvaluesOnly);
    if (solver.info() == Eigen::Success) omega = std::max(omega, std::sqrt(std::max(0.0, solver.eigenvalues().maxCoeff())));
  }
  const double steps = std::ceil(omega * dt / kSubstepLimit - 1e-12);
  if (!std::isfinite(steps)) return 1;
  return std::clamp(static_cast<int>(steps), 1, kMaxSubsteps);
}

void Model::predict_free_bodies(double t, double dt) {
  for (FreeBody& body : free_bodies_) {
    const object::RigidMotion& n = body.committed;
    object::RigidMotion& p = body.predicted;
    p.position = n.position + dt * n.velocity + 0.5 * dt * dt * n.acceleration;
    p.rotation = object::rotate(n.rotation, dt * n.omega + 0.5 * dt * dt * n.alpha);
    p.velocity = n.velocity + dt * n.acceleration;
    p.omega = n.omega + dt * n.alpha;
    p.acceleration = n.acceleration;
    p.alpha = n.alpha;
    body.step_end = t + dt;
    body.stepping = true;
  }
}

void Model::correct_free_bodies(double t, double dt) {
  const double t_next = t + dt;
  const env::FluidField* fluid = dynamic_fluid();
  for (FreeBody& body : free_bodies_) {
    const object::RigidMotion& n = body.committed;
    const object::RigidMotion& p = body.predicted;
    // The attached line ends: the stepped state's reaction at t + dt (with the predicted end
    // acceleration) and the end node's own mass block, the reaction being linear in it.
    struct End {
      dynamics::TensionLineState* state;
      int offset;  // first DOF of the end node
      Eigen::Vector3d arm;
      Eigen::Vector3d force;
      Eigen::Vector3d predicted_acceleration;
      Eigen::Matrix3d mass;
    };
    std::vector<End> ends;
    for (std::size_t l = 0; l < lines_.size(); ++l) {
      LineRuntime& runtime = *lines_[l];
      const bool system = std::find(system_lines_.begin(), system_lines_.end(), static_cast<int>(l)) != system_lines_.end();
      dynamics::TensionLineState& state = system ? runtime.committed : runtime.trial;
      for (const bool end_b : {false, true}) {
        const int here = end_b ? runtime.point_b : runtime.point_a;
        if (body_of_point_[here] != body.body) continue;
        End end{&state, end_b ? runtime.line->dof_count() - 3 : 0, {}, {}, {}, {}};
        end.arm = state.q.segment<3>(end.offset) - p.position;
        const Eigen::Matrix<double, 6, 1> base = runtime.stepper->end_reactions(state, t_next);
        end.force = base.segment<3>(end_b ? 3 : 0);
        end.predicted_acceleration = state.a.segment<3>(end.offset);
        dynamics::TensionLineState probe = state;
        for (int d = 0; d < 3; ++d) {
          probe.a[end.offset + d] += 1.0;
          const Eigen::Matrix<double, 6, 1> pushed = runtime.stepper->end_reactions(probe, t_next);
          end.mass.col(d) = -(pushed.segment<3>(end_b ? 3 : 0) - end.force);
          probe.a[end.offset + d] -= 1.0;
        }
        ends.push_back(end);
      }
    }
    // A finite-EI cable pinned to the body: stepped with the predicted attachment motion, its
    // end force at t + dt is a point load held through the iterations (spec "Mixed
    // topologies": its end-node inertia is not implicit; pinned, so no moment).
    Vector6 cable_load = Vector6::Zero();
    for (const auto& cable : hermite_)
      for (const bool end_b : {false, true}) {
        const int here = end_b ? cable->point_b : cable->point_a;
        if (body_of_point_[here] != body.body) continue;
        const Eigen::Vector3d force = cable->trial_end_force.segment<3>(end_b ? 3 : 0);
        const Eigen::Vector3d arm = point_motion(here, t_next).position - p.position;
        cable_load.head<3>() += force;
        cable_load.tail<3>() += arm.cross(force);
      }
    const Matrix6 structural = object::body_mass_matrix(body.params, p.rotation);
    const env::FluidSample sample = fluid ? fluid->sample(p.position, t_next) : env::FluidSample{};
    // Newton on the end-of-step twist acceleration x = (a, alpha): G(x) = M x - F(x) = 0.
    Vector6 x;
    x << n.acceleration, n.alpha;
    object::RigidMotion next = p;
    double scale = 1.0;
    bool converged = false;
    for (int iteration = 0; iteration < kCorrectorIterations && !converged; ++iteration) {
      next.acceleration = x.head<3>();
      next.alpha = x.tail<3>();
      next.velocity = n.velocity + 0.5 * dt * (n.acceleration + next.acceleration);
      next.omega = n.omega + 0.5 * dt * (n.alpha + next.alpha);
      const object::BodyLoads loads = object::evaluate_body_loads(body.params, spec_.environment, pose_of(next), sample);
      Matrix6 mass = structural;
      mass.topLeftCorner<3, 3>() += loads.added_mass * Eigen::Matrix3d::Identity();
      Vector6 rhs = loads.load + object::body_velocity_terms(body.params, p.rotation, next.omega) + cable_load;
      Matrix6 jacobian = mass - 0.5 * dt * loads.d_load_dv;
      for (const End& end : ends) {
        const object::CarriedPoint carried = object::carry(next, p.rotation.transpose() * end.arm);
        const Eigen::Vector3d force = end.force - end.mass * (carried.acceleration - end.predicted_acceleration);
        rhs.head<3>() += force;
        rhs.tail<3>() += end.arm.cross(force);
        const Eigen::Matrix<double, 3, 6> map = point_map(end.arm);
        jacobian += map.transpose() * end.mass * map;
      }
      const Vector6 residual = mass * x - rhs;
      scale = std::max({scale, rhs.head<3>().norm() / structural(0, 0), x.norm()});
      const Vector6 delta = jacobian.fullPivLu().solve(-residual);
      if (!delta.allFinite()) break;
      x += delta;
      converged = delta.lpNorm<Eigen::Infinity>() <= kCorrectorTolerance * scale;
    }
    next.acceleration = x.head<3>();
    next.alpha = x.tail<3>();
    next.velocity = n.velocity + 0.5 * dt * (n.acceleration + next.acceleration);
    next.omega = n.omega + 0.5 * dt * (n.alpha + next.alpha);
    if (!converged || !x.allFinite() || !next.position.allFinite() || !next.rotation.allFinite())
      throw ConvergenceError(body.name, "staggered corrector",
                             "from t = " + format_value(t) + " s to " + format_value(t_next) +
                                 " s did not converge or became non-finite");
    // The end nodes follow their attachments' corrected velocity and acceleration.
    for (const End& end : ends) {
      const object::CarriedPoint carried = object::carry(next, p.rotation.transpose() * end.arm);
      end.state->v.segment<3>(end.offset) = carried.velocity;
      end.state->a.segment<3>(end.offset) = carried.acceleration;
    }
    body.committed = next;
    body.stepping = false;
  }
}

void Model::start_free_body_dynamics() {
  // Both schemes start from the instantaneous acceleration of the initial state: with the
  // lines' interiors following their ends, each end reaction is affine in the end
  // accelerations, f_e = f_0 + D a_e (D the condensed mass, negative definite).
  for (FreeBody& body : free_bodies_) {
    const object::RigidMotion& m = body.committed;
    const env::FluidField* fluid = dynamic_fluid();
    const env::FluidSample sample = fluid ? fluid->sample(m.position, time_) : env::FluidSample{};
    const object::BodyLoads loads = object::evaluate_body_loads(body.params, spec_.environment, pose_of(m), sample);
    Matrix6 matrix = object::body_mass_matrix(body.params, m.rotation);
    matrix.topLeftCorner<3, 3>() += loads.added_mass * Eigen::Matrix3d::Identity();
    Vector6 rhs = loads.load + object::body_velocity_terms(body.params, m.rotation, m.omega);
    for (std::size_t l = 0; l < lines_.size(); ++l) {
      LineRuntime& runtime = *lines_[l];
      const bool on_a = body_of_point_[runtime.point_a] == body.body, on_b = body_of_point_[runtime.point_b] == body.body;
      if (!on_a && !on_b) continue;
      const dynamics::EndLoads end_loads = runtime.stepper->end_loads_with_derivatives(runtime.committed, time_);
      const dynamics::EndMotions motions = end_motions(runtime, time_);
      for (int r = 0; r < 2; ++r) {
        if (!(r == 0 ? on_a : on_b)) continue;
        const int offset = r == 0 ? 0 : runtime.line->dof_count() - 3;
        const Eigen::Vector3d arm = runtime.committed.q.segment<3>(offset) - m.position;
        const Eigen::Matrix<double, 3, 6> map_r = point_map(arm);
        // f_0: the reaction with this body's end accelerations taken out (the state holds the
        // ends at their motion now); the other end's prescribed acceleration stays in it.
        Eigen::Vector3d f0 = end_loads.force.segment<3>(3 * r);
        for (int c = 0; c < 2; ++c) {
          const bool mine = c == 0 ? on_a : on_b;
          const Eigen::Vector3d a_c = c == 0 ? motions.a.acceleration : motions.b.acceleration;
          if (!mine) continue;
          f0 -= end_loads.d_da.block<3, 3>(3 * r, 3 * c) * a_c;
          const int offset_c = c == 0 ? 0 : runtime.line->dof_count() - 3;
          const Eigen::Matrix<double, 3, 6> map_c = point_map(runtime.committed.q.segment<3>(offset_c) - m.position);
          matrix -= map_r.transpose() * end_loads.d_da.block<3, 3>(3 * r, 3 * c) * map_c;
        }
        rhs.head<3>() += f0;
        rhs.tail<3>() += arm.cross(f0);
      }
    }
    for (const auto& cable : hermite_)  // pinned cables: their end force (no end inertia)
      for (const bool end_b : {false, true}) {
        const int here = end_b ? cable->point_b : cable->point_a;
        if (body_of_point_[here] != body.body) continue;
        const Eigen::Vector3d force = cable->end_force.segment<3>(end_b ? 3 : 0);
        rhs.head<3>() += force;
        rhs.tail<3>() += (point_motion(here, time_).position - m.position).cross(force);
      }
    const Vector6 x = matrix.fullPivLu().solve(rhs);
    if (!x.allFinite())
      throw ConvergenceError(body.name, "initial acceleration", "could not be solved: the body mass is singular");
    body.committed.acceleration = x.head<3>();
    body.committed.alpha = x.tail<3>();
  }
  // The lines' interiors take the bodies' initial accelerations at their ends.
  for (auto& runtime : lines_)
    if (body_of_point_[runtime->point_a] >= 0 || body_of_point_[runtime->point_b] >= 0)
      runtime->stepper->initialize(runtime->committed, end_motions(*runtime, time_), time_);
}

void Model::refresh_free_body_results() {
  // A free body's Body<N>F/M: the net load about its reference point, every load but its
  // inertia: the lines' end forces on its points (refresh_results) plus its own loads.
  const env::FluidField* fluid = dynamic_fluid();
  for (const FreeBody& body : free_bodies_) {
    BodyResult& result = body_results_[body.body];
    const object::RigidMotion& m = body.committed;
    const env::FluidSample sample = fluid ? fluid->sample(m.position, time_) : env::FluidSample{};
    const object::BodyLoads loads = object::evaluate_body_loads(body.params, spec_.environment, pose_of(m), sample);
    result.force += loads.load.head<3>();
    result.moment += loads.load.tail<3>();
  }
}

}  // namespace cabledyn::model
