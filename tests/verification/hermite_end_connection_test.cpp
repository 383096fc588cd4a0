// END CONNECTIONS of the Hermite cable against closed forms: a cantilever clamped (Rigid)
// along a direction off the global axes and one on a rotational spring, under a uniform and a
// tip load (Euler-Bernoulli tip deflection and root moment), the connection moment against the
// end bending moment EI kappa, the first frequency of a clamped-pinned beam, a clamp turned
// slowly against a propped span (M = 3 EI phi / L) with the constraint exact at every step,
// energy conservation with a spring end at rhoInf = 1, and the Gulf of Mexico lazy wave with
// its hang-off clamped. spec: "End connections (Hermite lines)".
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn_core/dynamics/hermite_line_stepper.hpp"
#include "cabledyn_core/line/hermite_line.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"
#include "cabledyn_core/statics/hermite_minimiser.hpp"
#include "support/gomex80_lazy_wave.hpp"

namespace cabledyn {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

line::HermiteLine beam(double length, int elements, double ei, double ea, double mass_per_length,
                       double diameter = 0.01) {
  line::HermiteSection section;
  section.type.name = "beam";
  section.type.diameter = diameter;
  section.type.mass_per_length = mass_per_length;
  section.type.axial_stiffness = ea;
  section.bending_stiffness = ei;
  section.length = length;
  section.segments = elements;
  return line::HermiteLine("beam", {section}, env::Environment{});
}

struct Cantilever {
  Eigen::VectorXd q;
  Vector3d root_moment;
  statics::HermiteMinimiserResult result;
};

// A cantilever along the horizontal `axis` from the origin, End A restrained by `root`, End B
// free, under its weight and a downward tip load P.
Cantilever cantilever(const line::HermiteLine& line, const Vector3d& axis, line::HermiteEndConnection root,
                      double tip_load) {
  line::HermiteEndConnections connections;
  root.direction = axis;
  connections.a = root;
  const line::HermiteDofMap map(line.node_count(), true, false, connections, "beam");
  Cantilever out;
  out.q = line.straight_state(Vector3d::Zero(), axis);
  Eigen::VectorXd loads = Eigen::VectorXd::Zero(line.dof_count());
  loads[6 * (line.node_count() - 1) + 2] = -tip_load;
  line::HermiteStaticOptions options;
  options.nodal_loads = &loads;
  statics::HermiteMinimiserSettings settings;
  settings.tolerance = 1e-11;
  out.result = statics::minimise_hermite_energy(line, out.q, map, options, settings);
  Eigen::VectorXd residual(line.dof_count());
  line.evaluate_static(out.q, options, residual, nullptr, map);
  out.root_moment = map.connection_moment(out.q, residual, 0);
  return out;
}

TEST(HermiteEndConnections, RigidClampOffTheAxesMatchesEulerBernoulli) {
  const double L = 10.0, ei = 1.0e8, ea = 1.0e10, P = 2.0e3;
  const line::HermiteLine line = beam(L, 10, ei, ea, 1.0);
  const double w = line.elements()[0].submerged_weight;
  const Vector3d axis(std::cos(0.5236), std::sin(0.5236), 0.0);  // 30 deg off x in plan
  line::HermiteEndConnection clamp;
  clamp.kind = line::HermiteEndKind::kRigid;
  const Cantilever c = cantilever(line, axis, clamp, P);
  ASSERT_TRUE(c.result.converged) << c.result.residual_norm;
  const double exact = w * std::pow(L, 4) / (8 * ei) + P * std::pow(L, 3) / (3 * ei);
  const Vector3d tip = c.q.segment<3>(6 * 10);
  EXPECT_NEAR(-tip.z(), exact, 1e-4 * exact);
  EXPECT_NEAR(tip.head<2>().dot(Eigen::Vector2d(-axis.y(), axis.x())), 0.0, 1e-9);  // in its plane
  // The clamp holds the root tangent on its ray exactly, at its free stretch.
  EXPECT_LT(c.q.segment<3>(3).cross(axis).norm(), 1e-15 * c.q.segment<3>(3).norm());
  // Root moment w L^2 / 2 + P L: the moment of the loads about the root, r x F with r along
  // the axis and F down, i.e. about e_z x axis.
  const double moment = w * L * L / 2 + P * L;
  EXPECT_NEAR(c.root_moment.norm(), moment, 1e-4 * moment);
  EXPECT_NEAR(c.root_moment.normalized().dot(Vector3d::UnitZ().cross(axis)), 1.0, 1e-9);
  RecordProperty("tip_relative_error", std::to_string(std::abs(-tip.z() - exact) / exact));
}

TEST(HermiteEndConnections, SpringRootAddsItsRotationToTheTip) {
  const double L = 10.0, ei = 1.0e8, ea = 1.0e10, P = 2.0e3, k = 2.0e7;
  const line::HermiteLine line = beam(L, 10, ei, ea, 1.0);
  const double w = line.elements()[0].submerged_weight;
  line::HermiteEndConnection spring;
  spring.kind = line::HermiteEndKind::kSpring;
  spring.stiffness = k;
  const Cantilever c = cantilever(line, Vector3d::UnitX(), spring, P);
  ASSERT_TRUE(c.result.converged) << c.result.residual_norm;
  const double moment = w * L * L / 2 + P * L;
  const double exact = w * std::pow(L, 4) / (8 * ei) + P * std::pow(L, 3) / (3 * ei) + moment / k * L;
  EXPECT_NEAR(-c.q[6 * 10 + 2], exact, 2e-4 * exact);
  // The spring carries the root moment at the angle M / k.
  const Vector3d m0 = c.q.segment<3>(3);
  const double angle = std::atan2(m0.cross(Vector3d::UnitX()).norm(), m0.x());
  EXPECT_NEAR(angle, moment / k, 2e-4 * moment / k);
  EXPECT_NEAR(c.root_moment.norm(), k * angle, 1e-9 * k * angle);
  EXPECT_NEAR(c.root_moment.norm(), moment, 2e-4 * moment);
}

TEST(HermiteEndConnections, ConnectionMomentEqualsTheEndBendingMoment) {
  // Under a tip load alone the small-deflection solution is a cubic, which the element holds:
  // EI kappa at the clamped node equals the moment the clamp carries (and P L).
  const double L = 10.0, ei = 1.0e8, ea = 1.0e10, P = 5.0e3;
  const line::HermiteLine line = beam(L, 8, ei, ea, 1e-9, 1e-6);  // weightless in effect
  for (const line::HermiteEndKind kind : {line::HermiteEndKind::kRigid, line::HermiteEndKind::kSpring}) {
    line::HermiteEndConnection root;
    root.kind = kind;
    root.stiffness = 1.0e9;
    const Cantilever c = cantilever(line, Vector3d::UnitX(), root, P);
    ASSERT_TRUE(c.result.converged);
    const double bending_moment = ei * line.node_curvature(c.q)[0];
    EXPECT_NEAR(c.root_moment.norm(), bending_moment, 1e-6 * bending_moment);
    EXPECT_NEAR(c.root_moment.norm(), P * L, 1e-4 * P * L);
  }
}

// ---- dynamics ----

struct Span {
  double length{10.0}, ei{1.0e4}, ea{1.0e6}, diameter{0.1};
  int elements{20};
  double mass_per_length() const { return 1025.0 * 0.25 * kPi * diameter * diameter; }  // w = 0
  line::HermiteLine make() const { return beam(length, elements, ei, ea, mass_per_length(), diameter); }
};

dynamics::EndMotions held(const Vector3d& a, const Vector3d& b) {
  dynamics::EndMotions ends;
  ends.a.position = a;
  ends.b.position = b;
  return ends;
}

TEST(HermiteEndConnections, ClampedPinnedBeamFirstFrequencyMatchesTheClosedForm) {
  // beta L = 3.92660 for clamped-pinned; the span lies along an oblique axis so the Rigid
  // reduction is not along a coordinate.
  const Span span;
  const line::HermiteLine line = span.make();
  const Vector3d axis = Vector3d(1.0, 2.0, 2.0) / 3.0;
  const Vector3d across = axis.unitOrthogonal();
  dynamics::HermiteStepperSettings settings;
  settings.connections.a.kind = line::HermiteEndKind::kRigid;
  settings.connections.a.direction = axis;
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(1.0), settings);
  const double beta = 3.926602 / span.length;
  const double omega = beta * beta * std::sqrt(span.ei / span.mass_per_length());
  // Initial shape: the clamped-pinned mode, small amplitude.
  const double delta = 1e-4;
  const double sigma = (std::cosh(beta * span.length) - std::cos(beta * span.length)) /
                       (std::sinh(beta * span.length) - std::sin(beta * span.length));
  auto mode = [&](double x) {
    return std::cosh(beta * x) - std::cos(beta * x) - sigma * (std::sinh(beta * x) - std::sin(beta * x));
  };
  auto slope = [&](double x) {
    return beta * (std::sinh(beta * x) + std::sin(beta * x) - sigma * (std::cosh(beta * x) - std::cos(beta * x)));
  };
  double peak = 0.0;
  for (int i = 0; i <= 200; ++i) peak = std::max(peak, std::abs(mode(span.length * i / 200.0)));
  dynamics::HermiteLineState state;
  state.q.setZero(line.dof_count());
  state.v.setZero(line.dof_count());
  for (int i = 0; i < line.node_count(); ++i) {
    const double x = line.node_arc_length()[i];
    state.q.segment<3>(6 * i) = x * axis + (delta * mode(x) / peak) * across;
    state.q.segment<3>(6 * i + 3) = axis + (delta * slope(x) / peak) * across;
  }
  const dynamics::EndMotions ends = held(Vector3d::Zero(), span.length * axis);
  stepper.initialize(state, ends, 0.0);
  const double T = 2 * kPi / omega, dt = T / 50;
  const int mid = line.node_count() / 2;
  std::vector<double> crossings;
  double previous = state.q.segment<3>(6 * mid).dot(across), t = 0.0;
  for (int k = 0; k < 250; ++k) {
    ASSERT_TRUE(stepper.advance(state, t, dt, ends, ends).converged) << k;
    t += dt;
    const double now = state.q.segment<3>(6 * mid).dot(across);
    if (previous > 0.0 && now <= 0.0) crossings.push_back(t - dt + dt * previous / (previous - now));
    previous = now;
    EXPECT_LT(state.q.segment<3>(3).cross(axis).norm(), 1e-14 * state.q.segment<3>(3).norm());
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(measured / T - 1.0, 0.0, 5e-3);
  RecordProperty("period_relative_error", std::to_string(measured / T - 1.0));
}

TEST(HermiteEndConnections, SlowlyTurnedClampBendsAProppedSpanAsTheClosedFormSays) {
  // End A's clamp turns about y by phi(t), a quintic ramp to 1e-3 rad over 40 s (the span's
  // period is 1.2 s: quasi-static), End B pinned: M = 3 EI phi / L at the clamp, and the
  // tangent on the turning ray at every step. (At 1e-2 rad the membrane tension of the held
  // span, T L^2 / EI ~ 0.2, already raises the moment by 0.7 %: a beam-column effect.)
  const Span span;
  const line::HermiteLine line = span.make();
  dynamics::HermiteStepperSettings settings;
  settings.connections.a.kind = line::HermiteEndKind::kRigid;
  settings.connections.a.direction = Vector3d::UnitX();
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(0.4), settings);
  const double phi_end = 1e-3, ramp = 40.0, dt = 0.02;
  auto direction_at = [&](double t) {
    const double s = std::min(t / ramp, 1.0);
    const double phi = phi_end * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5));
    const double rate = t < ramp ? phi_end * (30 * s * s - 60 * s * s * s + 30 * std::pow(s, 4)) / ramp : 0.0;
    const double acceleration = t < ramp ? phi_end * (60 * s - 180 * s * s + 120 * s * s * s) / (ramp * ramp) : 0.0;
    const Vector3d d(std::cos(phi), 0.0, std::sin(phi)), turned(-std::sin(phi), 0.0, std::cos(phi));
    line::EndDirection out;
    out.direction = d;
    out.rate = rate * turned;
    out.acceleration = acceleration * turned - rate * rate * d;
    return line::EndDirections{out, {}};
  };
  dynamics::HermiteLineState state;
  state.q = line.straight_state(Vector3d::Zero(), Vector3d::UnitX());
  state.v.setZero(line.dof_count());
  const dynamics::EndMotions ends = held(Vector3d::Zero(), Vector3d(span.length, 0, 0));
  line::EndDirections start = direction_at(0.0);
  stepper.initialize(state, ends, 0.0, &start);
  double t = 0.0, worst_off_ray = 0.0, moment_sum = 0.0;
  int samples = 0;
  while (t < ramp + 2.0 - 1e-9) {
    const line::EndDirections next = direction_at(t + dt);
    ASSERT_TRUE(stepper.advance(state, t, dt, ends, ends, &start, &next).converged) << t;
    t += dt;
    start = next;
    worst_off_ray = std::max(worst_off_ray, state.q.segment<3>(3).cross(next.a.direction).norm());
    if (t > ramp) {
      moment_sum += stepper.end_moments(state)[1];  // about y
      ++samples;
    }
  }
  EXPECT_LT(worst_off_ray, 1e-14);
  const double exact = 3 * span.ei * phi_end / span.length;
  // Turning the clamp nose-up (+phi about -y... phi rotates x toward +z, i.e. about -y) the
  // span resists: the cable pushes the holder back, a moment about +y.
  EXPECT_NEAR(moment_sum / samples, exact, 2e-3 * exact);
  RecordProperty("mean_moment_relative_error", std::to_string(moment_sum / samples / exact - 1.0));
}

TEST(HermiteEndConnections, UndampedSpanOnEndSpringsConservesEnergy) {
  const Span span;
  const line::HermiteLine line = span.make();
  dynamics::HermiteStepperSettings settings;
  for (line::HermiteEndConnection* end : {&settings.connections.a, &settings.connections.b}) {
    end->kind = line::HermiteEndKind::kSpring;
    end->stiffness = 4.0 * span.ei / span.length;
    end->direction = Vector3d::UnitX();
  }
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(1.0), settings);
  dynamics::HermiteLineState state;
  state.q = line.straight_state(Vector3d::Zero(), Vector3d::UnitX());
  state.v.setZero(line.dof_count());
  for (int i = 0; i < line.node_count(); ++i) {  // a half-sine velocity: the span starts moving
    const double x = line.node_arc_length()[i];
    state.v[6 * i + 2] = 1e-4 * std::sin(kPi * x / span.length);
    state.v[6 * i + 5] = 1e-4 * kPi / span.length * std::cos(kPi * x / span.length);
  }
  const dynamics::EndMotions ends = held(Vector3d::Zero(), Vector3d(span.length, 0, 0));
  stepper.initialize(state, ends, 0.0);
  line::HermiteStaticOptions options;
  auto energy = [&] { return stepper.kinetic_energy(state) + line.static_energy(state.q, options, &stepper.dof_map()); };
  const double e0 = energy();
  double drift = 0.0;
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(stepper.advance(state, k * 0.02, 0.02, ends, ends).converged);
    drift = std::max(drift, std::abs(energy() - e0) / e0);
  }
  EXPECT_LT(drift, 1e-8);
  RecordProperty("energy_drift", std::to_string(drift));
}

TEST(HermiteEndConnections, LazyWaveWithItsHangOffClampedAlongTheDeckDirection) {
  // lazy_wave_vessel_motion.dat clamps End A along (0.1461, 0, -0.9893), the static hang-off
  // tangent of the pinned cable: the clamp then changes nothing measurable.
  const line::HermiteLine line = test::gomex80_lazy_wave(112, 80, 64);
  const statics::HermiteCableStatics pinned =
      statics::solve_hermite_cable_statics(line, test::kGomex80HangOff, test::kGomex80Anchor);
  statics::HermiteCableStaticsSettings settings;
  settings.connections.a.kind = line::HermiteEndKind::kRigid;
  settings.connections.a.direction = Vector3d(0.1461, 0.0, -0.9893);
  const statics::HermiteCableStatics clamped =
      statics::solve_hermite_cable_statics(line, test::kGomex80HangOff, test::kGomex80Anchor, settings);
  const Vector3d pinned_tangent = pinned.q.segment<3>(3).normalized();
  EXPECT_NEAR(pinned_tangent.dot(settings.connections.a.direction.normalized()), 1.0, 1e-8);
  EXPECT_NEAR(clamped.end_a_force.norm(), pinned.end_a_force.norm(), 1e-5 * pinned.end_a_force.norm());
  EXPECT_LT(clamped.q.segment<3>(3).cross(settings.connections.a.direction.normalized()).norm(), 1e-14);
  RecordProperty("clamp_moment_Nm", std::to_string(clamped.end_a_moment.norm()));
  RecordProperty("fairlead_tension_clamped_N", std::to_string(clamped.end_a_force.norm()));
}

TEST(HermiteEndConnections, LazyWaveClampMomentConvergesToTheEndBendingMoment) {
  // The clamp turned 5 deg off the hang-off tangent (toward the vertical): a moment of about
  // sqrt(EI T) x 0.087 rad. The connection moment is the weak-form end moment; EI kappa at the
  // end node is the element's one-sided curvature, which resolves the boundary layer
  // sqrt(EI / T) = 1.46 m only on a fine mesh: the two agree as the mesh is refined.
  const double turn = 5.0 * kPi / 180.0;
  const Vector3d deck(0.1461, 0.0, -0.9893);
  const double angle = std::atan2(deck.x(), -deck.z()) - turn;
  double previous_gap = HUGE_VAL;
  for (const int divisor : {4, 1}) {
    const line::HermiteLine line = test::gomex80_lazy_wave(448 / divisor, 320 / divisor, 256 / divisor);
    statics::HermiteCableStaticsSettings settings;
    settings.connections.a.kind = line::HermiteEndKind::kRigid;
    settings.connections.a.direction = Vector3d(std::sin(angle), 0.0, -std::cos(angle));
    const statics::HermiteCableStatics clamped =
        statics::solve_hermite_cable_statics(line, test::kGomex80HangOff, test::kGomex80Anchor, settings);
    const double bending_moment = line.elements()[0].params.bending_stiffness * clamped.node_curvature[0];
    const double gap = std::abs(clamped.end_a_moment.norm() - bending_moment) / bending_moment;
    RecordProperty("moment_gap_divisor_" + std::to_string(divisor), std::to_string(gap));
    EXPECT_LT(gap, previous_gap);
    previous_gap = gap;
    // About +-y: the bending plane of the cable.
    EXPECT_NEAR(std::abs(clamped.end_a_moment.normalized().y()), 1.0, 1e-9);
  }
  EXPECT_LT(previous_gap, 0.01);
}

}  // namespace
}  // namespace cabledyn
