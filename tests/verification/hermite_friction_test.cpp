// Verification: seabed friction on a bending cable (EI > 0) in the dynamics, spec "Seabed
// contact" (the stick-slip spring per node, "on the EI = 0 and the finite-EI lines alike", the
// nodal tangent as the axis of the anisotropic law, the contact on the nodal position DOFs only).
//  * Finite differences of the Hermite dynamic force against the friction part of its analytic
//    K_q and K_v (position DOFs; sticking and sliding springs, damper active, anisotropic).
//  * A straight cable laid on a flat seabed, both ends pulled along its axis at a ramped speed:
//    once sliding, the pull the ends carry, F_A - F_B, is Coulomb's mu_a w L; across its axis,
//    mu_n w L (an unequal pair, so the two differ by a factor 2).
//  * Below capacity the springs stick: the anchors do not move and the cable is a bar on an
//    elastic foundation, whose end forces and midspan displacement have a closed form.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "cabledyn_core/dynamics/hermite_line_stepper.hpp"
#include "cabledyn_core/line/hermite_friction.hpp"
#include "cabledyn_core/line/hermite_line.hpp"
#include "cabledyn_core/math/band_lu.hpp"
#include "support/finite_difference.hpp"

namespace cabledyn {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// A 100 m power cable (the Gulf of Mexico deck's bare section) on a flat floor at z = -50 m.
struct LaidCable {
  double length{100.0}, diameter{0.16}, mass{36.7}, ea{4.69e8}, ei{1.99e4};
  double depth{50.0}, k_bot{3.0e6}, c_bot{3.0e5};
  double mu_axial{0.5}, mu_lateral{1.0};
  int elements{50};
  double submerged_weight() const { return (mass - 1025.0 * 0.25 * kPi * diameter * diameter) * 9.80665; }
  // The static penetration of a node whose contact carries its own weight.
  double penetration() const { return submerged_weight() / (k_bot * diameter); }
  line::HermiteLine make() const {
    line::HermiteSection s;
    s.type.name = "bare";
    s.type.diameter = diameter;
    s.type.mass_per_length = mass;
    s.type.axial_stiffness = ea;
    s.bending_stiffness = ei;
    s.length = length;
    s.segments = elements;
    env::Environment environment;
    environment.water_depth = depth;
    environment.seabed_stiffness = k_bot;
    environment.seabed_damping = c_bot;
    environment.friction = {mu_axial, mu_lateral};
    return line::HermiteLine("laid", {s}, environment);
  }
};

// The laid static equilibrium along x with both ends held horizontally at chord (1 + strain) L
// and free to settle vertically, so the seabed carries the whole weight (Newton on the static
// residual; no friction in the statics without a current).
Eigen::VectorXd laid_equilibrium(const line::HermiteLine& line, const LaidCable& cable, double strain) {
  const double z = -cable.depth - cable.penetration();
  Eigen::VectorXd q = line.straight_state(Vector3d(0.0, 0.0, z), Vector3d::UnitX());
  for (int i = 0; i < line.node_count(); ++i) {
    q.segment<3>(6 * i) = Vector3d((1.0 + strain) * line.node_arc_length()[i], 0.0, z);
    q.segment<3>(6 * i + 3) = Vector3d(1.0 + strain, 0.0, 0.0);
  }
  const int last = 6 * (line.node_count() - 1);
  const std::vector<int> held{0, 1, last, last + 1};
  const line::HermiteDofMap dofs(line.dof_map_without(held));
  math::BandMatrix tangent(dofs.free_count(), 11, 11);
  math::BandLu lu(dofs.free_count(), 11, 11);
  Eigen::VectorXd residual(line.dof_count()), reduced(dofs.free_count());
  for (int iteration = 0; iteration < 30; ++iteration) {
    line.evaluate_static(q, {}, residual, &tangent, dofs);
    dofs.gather(residual, reduced);
    // 1e-4 N: the round-off floor of EA / L0 = 2.3e8 N/m times the coordinates' 1e-14 m is 1e-6 N.
    if (reduced.cwiseAbs().maxCoeff() < 1e-4) return q;
    EXPECT_TRUE(lu.factorize(tangent).ok);
    lu.solve_in_place(reduced);
    dofs.add_scaled(reduced, -1.0, q);
  }
  ADD_FAILURE() << "the laid statics did not converge";
  return q;
}

// Both ends moved by u(t) e: the speed ramps smoothly (a raised cosine) from 0 to V over ramp
// seconds, then holds.
struct RampedPull {
  Vector3d direction;
  double speed{0.0}, ramp{1.0};
  double displacement(double t) const {
    if (t < ramp) return speed * (0.5 * t - ramp / (2.0 * kPi) * std::sin(kPi * t / ramp));
    return speed * (0.5 * ramp + (t - ramp));
  }
  double velocity(double t) const { return t < ramp ? 0.5 * speed * (1.0 - std::cos(kPi * t / ramp)) : speed; }
  double acceleration(double t) const { return t < ramp ? 0.5 * speed * kPi / ramp * std::sin(kPi * t / ramp) : 0.0; }
};

// Both ends moved by a quintic from rest by delta over duration, then held.
struct QuinticShift {
  Vector3d direction;
  double delta{0.0}, duration{1.0};
  double s(double t) const { return std::min(t / duration, 1.0); }
  double displacement(double t) const {
    const double x = s(t);
    return delta * x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
  }
  double velocity(double t) const {
    const double x = s(t);
    return t >= duration ? 0.0 : delta * 30.0 * x * x * (1.0 - x) * (1.0 - x) / duration;
  }
  double acceleration(double t) const {
    const double x = s(t);
    return t >= duration ? 0.0 : delta * 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (duration * duration);
  }
};

template <class Motion>
dynamics::EndMotions ends_at(const Eigen::VectorXd& q0, int last, const Motion& motion, double t) {
  dynamics::EndMotions ends;
  for (dynamics::EndMotion* end : {&ends.a, &ends.b}) {
    const int node = end == &ends.a ? 0 : last;
    end->position = q0.segment<3>(6 * node) + motion.displacement(t) * motion.direction;
    end->velocity = motion.velocity(t) * motion.direction;
    end->acceleration = motion.acceleration(t) * motion.direction;
  }
  return ends;
}

struct MarchResult {
  dynamics::HermiteLineState state;
  Eigen::Matrix<double, 6, 1> end_forces;
  Eigen::VectorXd initial_anchors;
};

template <class Motion>
MarchResult march(const line::HermiteLine& line, const Eigen::VectorXd& q0, const Motion& motion, double dt,
                  double duration, double rho_inf) {
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(rho_inf), {});
  MarchResult out;
  out.state.q = q0;
  const int last = line.node_count() - 1;
  stepper.initialize(out.state, ends_at(q0, last, motion, 0.0), 0.0);
  out.initial_anchors = out.state.friction_anchors;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const dynamics::HermiteAdvanceReport report = stepper.advance(
        out.state, t, dt, ends_at(q0, last, motion, t), ends_at(q0, last, motion, t + dt));
    if (!report.converged) {
      ADD_FAILURE() << "step " << k << " did not converge";
      break;
    }
  }
  out.end_forces = stepper.end_forces(out.state);
  return out;
}

// The friction part of the dynamic force and of its tangent, as a dense matrix over every DOF:
// (force, K) with anchors minus (force, K) without them.
struct FrictionPart {
  Eigen::VectorXd force;
  Eigen::MatrixXd tangent;
};

FrictionPart friction_part(const line::HermiteLine& line, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                           const Eigen::VectorXd& anchors, const line::TangentWeights& weights) {
  std::vector<int> identity(line.dof_count());
  for (int i = 0; i < line.dof_count(); ++i) identity[i] = i;
  const line::HermiteDofMap dofs(identity);
  FrictionPart out;
  Eigen::VectorXd without(line.dof_count());
  out.force.resize(line.dof_count());
  math::BandMatrix with_k(line.dof_count(), 11, 11), without_k(line.dof_count(), 11, 11);
  line::HermiteStaticOptions options;
  options.friction_anchors = &anchors;
  line.evaluate_dynamic(q, v, options, out.force, &with_k, dofs, weights);
  options.friction_anchors = nullptr;
  line.evaluate_dynamic(q, v, options, without, &without_k, dofs, weights);
  out.force -= without;
  out.tangent.setZero(line.dof_count(), line.dof_count());
  for (int i = 0; i < line.dof_count(); ++i)
    for (int j = std::max(0, i - 11); j < std::min(line.dof_count(), i + 12); ++j)
      out.tangent(i, j) = with_k.get(i, j) - without_k.get(i, j);
  return out;
}

TEST(HermiteFriction, TangentMatchesCentralDifferencesStickingAndSliding) {
  LaidCable cable;
  cable.elements = 6;
  cable.length = 12.0;
  cable.mu_axial = 0.3;
  cable.mu_lateral = 0.8;
  const line::HermiteLine line = cable.make();
  const int n = line.node_count();
  // A curved, moving cable: every node 1 mm into the floor (past the 1 um blend), tangents off
  // the x axis so the anisotropic capacity depends on the slip direction, nodes 1, 3, 5 moving
  // into the bed (the damper acts) and the rest out of it.
  Eigen::VectorXd q(line.dof_count()), v(line.dof_count()), anchors(2 * n);
  for (int i = 0; i < n; ++i) {
    const double s = line.node_arc_length()[i];
    q.segment<3>(6 * i) = Vector3d(s, 0.3 * std::sin(0.4 * s), -cable.depth - 1e-3 * (1.0 + 0.1 * i));
    q.segment<3>(6 * i + 3) = Vector3d(1.0, 0.12 * std::cos(0.4 * s), 0.01);
    v.segment<3>(6 * i) = Vector3d(0.2 - 0.05 * i, 0.1, i % 2 ? -0.005 : 0.04);
    v.segment<3>(6 * i + 3) = Vector3d(0.0, 0.01 * i, 0.0);
  }
  // Even nodes: stretch well inside the capacity (stick); odd nodes: far beyond it (slide).
  const double k = line.node_contact_stiffness()[1];
  const double capacity_distance = cable.mu_axial * 1e-3;  // ~ mu N / k at 1 mm
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d offset = i % 2 ? Eigen::Vector2d(12.0, -8.0) : Eigen::Vector2d(0.2, 0.15);
    anchors.segment<2>(2 * i) = q.segment<2>(6 * i) - capacity_distance * offset;
  }
  int sliding = 0, sticking = 0;
  for (int i = 0; i < n; ++i) {
    const Vector3d x = q.segment<3>(6 * i);
    const load::SurfaceContact contact = load::evaluate_surface_contact(
        line.node_contact_stiffness()[i], line.node_contact_damping()[i], line.environment().floor_at(x.x(), x.y()), x,
        v.segment<3>(6 * i));
    const line::HermiteNodeFriction f =
        line::hermite_node_friction(line, q, i, line.node_contact_stiffness()[i], contact, anchors.segment<2>(2 * i));
    (f.sliding ? sliding : sticking) += 1;
  }
  EXPECT_EQ(sliding, 3);
  EXPECT_EQ(sticking, 4);
  ASSERT_GT(k, 0.0);

  const FrictionPart kq = friction_part(line, q, v, anchors, {0.0, 1.0, 0.0});
  const FrictionPart kv = friction_part(line, q, v, anchors, {0.0, 0.0, 1.0});
  // Central differences over each node's position (the friction acts on them only); step 1e-7 m,
  // far below the 1 mm penetration and every stick/slip margin, so each state stays on its branch.
  const double h = 1e-7;
  double worst_q = 0.0, worst_v = 0.0;
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const int dof = 6 * i + c;
      Eigen::VectorXd qp = q, qm = q, vp = v, vm = v;
      qp[dof] += h;
      qm[dof] -= h;
      vp[dof] += h;
      vm[dof] -= h;
      const Eigen::VectorXd dq =
          (friction_part(line, qp, v, anchors, {}).force - friction_part(line, qm, v, anchors, {}).force) / (2 * h);
      const Eigen::VectorXd dv =
          (friction_part(line, q, vp, anchors, {}).force - friction_part(line, q, vm, anchors, {}).force) / (2 * h);
      worst_q = std::max(worst_q, test::relative_max_error(kq.tangent.col(dof), dq, kq.tangent.cwiseAbs().maxCoeff()));
      worst_v = std::max(worst_v, test::relative_max_error(kv.tangent.col(dof), dv, kv.tangent.cwiseAbs().maxCoeff()));
    }
  std::printf("friction tangent vs central differences: K_q %.3e, K_v %.3e (worst column, relative)\n", worst_q, worst_v);
  EXPECT_LT(worst_q, 1e-6);
  EXPECT_LT(worst_v, 1e-6);
  EXPECT_GT(kv.tangent.cwiseAbs().maxCoeff(), 0.0) << "the damper's dN/dv reaches the friction";
  // Only the position DOFs carry friction: every tangent-DOF row and column is zero.
  for (int i = 0; i < n; ++i)
    for (int c = 3; c < 6; ++c) {
      EXPECT_EQ(kq.force[6 * i + c], 0.0);
      EXPECT_EQ(kq.tangent.row(6 * i + c).cwiseAbs().maxCoeff(), 0.0);
      EXPECT_EQ(kq.tangent.col(6 * i + c).cwiseAbs().maxCoeff(), 0.0);
    }
}

// Sum of the two end forces (what the line exerts on its supports, [A; B]).
Vector3d net_end_force(const Eigen::Matrix<double, 6, 1>& end_forces) { return end_forces.head<3>() + end_forces.tail<3>(); }

TEST(HermiteFriction, AxialSlideCarriesCoulombsPullAndLateralTheNormalCoefficient) {
  const LaidCable cable;  // mu_a 0.5, mu_n 1.0
  const line::HermiteLine line = cable.make();
  const double strain = 1e-3;  // 469 kN pretension: the lateral bow stays shallow (below)
  const Eigen::VectorXd q0 = laid_equilibrium(line, cable, strain);
  const double wL = cable.submerged_weight() * cable.length;
  // Both ends at up to 0.2 m/s (ramped over 6 s), 40 s: 7.4 m of slide, every node sliding.
  // Coulomb friction does not damp an oscillation along the slide (its force stays mu N): the
  // bowed cable's first lateral mode (0.56 Hz), set ringing when the middle breaks free, is
  // settled by the numerical dissipation of rhoInf 0 at dt 0.2 s (omega dt = 0.7).
  for (const bool lateral : {false, true}) {
    SCOPED_TRACE(lateral ? "lateral" : "axial");
    const RampedPull pull{lateral ? Vector3d::UnitY() : Vector3d::UnitX(), 0.2, 6.0};
    const MarchResult run = march(line, q0, pull, 0.2, 40.0, 0.0);
    const Vector3d net = net_end_force(run.end_forces);
    const double mu = lateral ? cable.mu_lateral : cable.mu_axial;
    // Every node slides at the pull speed (its anchor has trailed it by the slide).
    for (int i = 0; i < line.node_count(); ++i) {
      const Eigen::Vector2d moved = run.state.friction_anchors.segment<2>(2 * i) - run.initial_anchors.segment<2>(2 * i);
      EXPECT_GT(moved.dot(pull.direction.head<2>()), 6.0) << "node " << i;
      EXPECT_NEAR(run.state.v.segment<3>(6 * i).dot(pull.direction), pull.speed, 1e-3) << "node " << i;
    }
    // The seabed carries the weight and the ends' vertical reactions (about zero: the statics let
    // the ends settle): N_total = w L + F_z.
    const double normal_total = wL + net.z();
    // Tolerance. Axial: the steady slide has no inertia and the Newton tolerance is 1e-8 of the
    // force scale (the 469 kN tension, 6e-4 of the pull), so 1e-4 of the pull is ample. Lateral: the bowed cable's nodal axis leaves y's
    // normal by theta, so mu(d) = mu_n sqrt(1 - (1 - (mu_a/mu_n)^2) sin^2 theta): at most
    // (1 - (mu_a/mu_n)^2) theta^2 / 2 below mu_n, with theta the largest tangent angle.
    double theta2 = 0.0;
    for (int i = 0; i < line.node_count(); ++i) {
      const Eigen::Vector2d m = run.state.q.segment<2>(6 * i + 3);
      const double sine = m.y() / m.norm();  // of the axis' angle to x
      theta2 = std::max(theta2, sine * sine);
    }
    const double ratio = cable.mu_axial / cable.mu_lateral;
    const double tolerance = 1e-4 + (lateral ? 0.5 * (1.0 - ratio * ratio) * theta2 : 0.0);
    const double pull_force = -net.dot(pull.direction);
    std::printf("%s slide: pull %.6f N, mu w L %.6f N (rel %.3e), mu N_total %.6f N, end F_z %.4f N, max theta^2 %.3e\n",
                lateral ? "lateral" : "axial", pull_force, mu * wL, pull_force / (mu * wL) - 1.0, mu * normal_total,
                net.z(), theta2);
    EXPECT_NEAR(pull_force / (mu * wL), 1.0, tolerance);
    EXPECT_NEAR(pull_force / (mu * normal_total), 1.0, tolerance);
    // The net force across the pull is nil (the two end tensions cancel there), to 100 times the
    // Newton tolerance of the tension.
    EXPECT_LT(std::abs(net.dot(lateral ? Vector3d::UnitX() : Vector3d::UnitY())), 1e-6 * strain * cable.ea);
  }
}

TEST(HermiteFriction, BelowCapacityTheSpringsStickAndTheCableIsABarOnAnElasticFoundation) {
  const LaidCable cable;
  const line::HermiteLine line = cable.make();
  const Eigen::VectorXd q0 = laid_equilibrium(line, cable, 1e-3);
  // Both ends shifted along the axis by 30 % of the smallest capacity distance mu_a N / k.
  const double delta = 0.3 * cable.mu_axial * cable.penetration();
  const QuinticShift shift{Vector3d::UnitX(), delta, 1.0};
  const MarchResult run = march(line, q0, shift, 0.01, 2.0, 0.5);
  // No anchor moved: every spring stuck.
  EXPECT_EQ((run.state.friction_anchors - run.initial_anchors).cwiseAbs().maxCoeff(), 0.0);
  // Closed form: EA u'' = k_f u with u = delta at both ends, k_f = kBot d per metre, so
  // u(s) = delta cosh((s - L/2)/lambda) / cosh(L / (2 lambda)), lambda = sqrt(EA / k_f), and the
  // springs' total force k_f int u ds = 2 k_f delta lambda tanh(L / (2 lambda)) is the ends'.
  const double k_f = cable.k_bot * cable.diameter, lambda = std::sqrt(cable.ea / k_f);
  const double half = 0.5 * cable.length / lambda;
  const double total = 2.0 * k_f * delta * lambda * std::tanh(half);
  const double midspan = delta / std::cosh(half);
  const int mid = line.node_count() / 2;
  const double u_mid = run.state.q[6 * mid] - q0[6 * mid];
  const Vector3d net = net_end_force(run.end_forces);
  std::printf("stick: end force %.6f N, closed form %.6f N (rel %.3e); midspan %.6e m, closed form %.6e m (rel %.3e)\n",
              -net.x(), total, -net.x() / total - 1.0, u_mid, midspan, u_mid / midspan - 1.0);
  // Tolerance: the springs sit at the nodes (h = 2 m) where the closed form spreads them, an
  // O((h / lambda)^2) = 4e-3 effect on the lumped sum whose trapezoidal error is (h/lambda)^2/12.
  const double lumping = (2.0 / lambda) * (2.0 / lambda);
  EXPECT_NEAR(-net.x() / total, 1.0, lumping);
  EXPECT_NEAR(u_mid / midspan, 1.0, lumping);
}

}  // namespace
}  // namespace cabledyn
