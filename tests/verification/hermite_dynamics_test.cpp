// The Hermite cable's time integration against closed forms and conservation: the first
// transverse natural frequency of a pinned beam and of a taut cable with bending, energy
// conservation of an undamped line at rhoInf = 1, the observed order of accuracy in dt, a
// lazy-wave cable that stays at its static equilibrium in the dynamics, and the adaptive
// subdivision (provoked; a rigid translation never triggers it). spec: "Time integration",
// "Adaptive step subdivision".
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/dynamics/hermite_line_stepper.hpp"
#include "cabledyn_core/line/hermite_line.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"
#include "support/gomex80_lazy_wave.hpp"

namespace cabledyn {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

struct Beam {
  double length{10.0}, ei{1.0e4}, ea{1.0e6}, diameter{0.1}, ca_normal{0.0};
  int elements{20};
  // Weightless in effect: the mass equals the displaced water, so w = 0 with the mass kept.
  double mass_per_length() const { return 1025.0 * 0.25 * kPi * diameter * diameter; }
  line::HermiteLine make() const {
    line::HermiteSection s;
    s.type.name = "beam";
    s.type.diameter = diameter;
    s.type.mass_per_length = mass_per_length();
    s.type.axial_stiffness = ea;
    s.type.ca_normal = ca_normal;
    s.bending_stiffness = ei;
    s.length = length;
    s.segments = elements;
    return line::HermiteLine("beam", {s}, env::Environment{});
  }
};

dynamics::EndMotions held(const Vector3d& a, const Vector3d& b) {
  dynamics::EndMotions ends;
  ends.a.position = a;
  ends.b.position = b;
  return ends;
}

// A pinned span of chord (1 + stretch) L along x, displaced in its first mode by amplitude
// delta: z = delta sin(pi s / L) at the unstretched arc length s, tangents the derivative.
dynamics::HermiteLineState first_mode(const line::HermiteLine& line, double stretch, double delta) {
  const double L = line.unstretched_length();
  dynamics::HermiteLineState state;
  state.q.setZero(line.dof_count());
  state.v.setZero(line.dof_count());
  for (int i = 0; i < line.node_count(); ++i) {
    const double s = line.node_arc_length()[i];
    state.q.segment<3>(6 * i) = Vector3d((1 + stretch) * s, 0.0, delta * std::sin(kPi * s / L));
    state.q.segment<3>(6 * i + 3) = Vector3d(1 + stretch, 0.0, delta * kPi / L * std::cos(kPi * s / L));
  }
  return state;
}

struct VibrationRun {
  std::vector<double> time, midspan;
  double energy_drift{0.0};
};

VibrationRun vibrate(const line::HermiteLine& line, double stretch, double delta, double dt, double duration,
                     double rho_inf, const env::FluidField* fluid = nullptr, double depth = 0.0) {
  dynamics::HermiteStepperSettings settings;
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(rho_inf), settings, fluid);
  dynamics::HermiteLineState state = first_mode(line, stretch, delta);
  for (int i = 0; i < line.node_count(); ++i) state.q[6 * i + 2] -= depth;
  const double L = line.unstretched_length();
  const dynamics::EndMotions ends = held(Vector3d(0, 0, -depth), Vector3d((1 + stretch) * L, 0, -depth));
  stepper.initialize(state, ends, 0.0);
  auto energy = [&](const dynamics::HermiteLineState& s) {
    line::HermiteStaticOptions options;
    return stepper.kinetic_energy(s) + line.static_energy(s.q, options);
  };
  const double e0 = energy(state);
  VibrationRun run;
  const int mid = line.node_count() / 2;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k <= steps; ++k) {
    run.time.push_back(k * dt);
    run.midspan.push_back(state.q[6 * mid + 2] + depth);
    run.energy_drift = std::max(run.energy_drift, std::abs(energy(state) - e0) / e0);
    if (k == steps) break;
    const auto report = stepper.advance(state, k * dt, dt, ends, ends);
    EXPECT_TRUE(report.converged) << "step " << k;
    if (!report.converged) break;
  }
  return run;
}

// Mean period from the downward zero crossings (linear interpolation between samples).
double period(const VibrationRun& run) {
  std::vector<double> crossings;
  for (std::size_t k = 1; k < run.time.size(); ++k)
    if (run.midspan[k - 1] > 0.0 && run.midspan[k] <= 0.0) {
      const double f = run.midspan[k - 1] / (run.midspan[k - 1] - run.midspan[k]);
      crossings.push_back(run.time[k - 1] + f * (run.time[k] - run.time[k - 1]));
    }
  if (crossings.size() < 2) return NAN;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(HermiteDynamics, PinnedBeamFirstFrequencyMatchesEulerBernoulli) {
  const Beam beam;
  const line::HermiteLine line = beam.make();
  const double omega = std::pow(kPi / beam.length, 2) * std::sqrt(beam.ei / beam.mass_per_length());
  const double exact = 2 * kPi / omega;
  const VibrationRun run = vibrate(line, 0.0, 1e-3, exact / 100, 3.2 * exact, 1.0);
  const double measured = period(run);
  EXPECT_NEAR(measured, exact, 0.005 * exact);
  RecordProperty("period_relative_error", std::to_string((measured - exact) / exact));
}

TEST(HermiteDynamics, AddedMassLowersThePinnedBeamFrequencyAsTheClosedFormSays) {
  // Submerged 20 m in still water, Ca_n = 1, no drag: omega = (pi/L)^2 sqrt(EI / (rho_A + rho A Ca_n)).
  Beam beam;
  beam.ca_normal = 1.0;
  const line::HermiteLine line = beam.make();
  const double added = 1025.0 * 0.25 * kPi * beam.diameter * beam.diameter * beam.ca_normal;
  const double omega = std::pow(kPi / beam.length, 2) * std::sqrt(beam.ei / (beam.mass_per_length() + added));
  const double exact = 2 * kPi / omega;
  const env::StillWater water;
  const VibrationRun run = vibrate(line, 0.0, 1e-3, exact / 100, 3.2 * exact, 1.0, &water, 20.0);
  const double measured = period(run);
  EXPECT_NEAR(measured, exact, 0.005 * exact);
  RecordProperty("period_relative_error", std::to_string((measured - exact) / exact));
}

TEST(HermiteDynamics, TautCableWithBendingFirstFrequencyMatchesTheClosedForm) {
  Beam cable;
  cable.ea = 1.0e7;
  cable.ei = 100.0;
  const line::HermiteLine line = cable.make();
  const double stretch = 1e-3, tension = cable.ea * stretch;
  // Per deformed length: wavenumber k, mass mu, bending stiffness EI / (1 + eps).
  const double k = kPi / (cable.length * (1 + stretch));
  const double mu = cable.mass_per_length() / (1 + stretch);
  const double omega = std::sqrt((k * k * tension + std::pow(k, 4) * cable.ei / (1 + stretch)) / mu);
  const double exact = 2 * kPi / omega;
  const VibrationRun run = vibrate(line, stretch, 1e-3, exact / 100, 3.2 * exact, 1.0);
  const double measured = period(run);
  EXPECT_NEAR(measured, exact, 0.005 * exact);
  RecordProperty("period_relative_error", std::to_string((measured - exact) / exact));
}

TEST(HermiteDynamics, UndampedLineAtRhoInfOneConservesEnergy) {
  // rhoInf = 1 is the trapezoidal rule: exact energy conservation for a linear system. In the
  // linear regime (amplitude 1e-5 of the span) the energy stays within 1e-8; at larger
  // amplitude the geometric nonlinearity leaves a bounded oscillation of the energy that grows
  // with the amplitude squared, not with time (and not with the Newton tolerance).
  const Beam beam;
  const line::HermiteLine line = beam.make();
  const double omega = std::pow(kPi / beam.length, 2) * std::sqrt(beam.ei / beam.mass_per_length());
  const double T = 2 * kPi / omega;
  const VibrationRun linear = vibrate(line, 0.0, 1e-4, T / 50, 5 * T, 1.0);
  EXPECT_LT(linear.energy_drift, 1e-8);
  const VibrationRun first = vibrate(line, 0.0, 1e-2, T / 50, 5 * T, 1.0);
  const VibrationRun longer = vibrate(line, 0.0, 1e-2, T / 50, 10 * T, 1.0);
  EXPECT_LT(longer.energy_drift, 1.05 * first.energy_drift);  // bounded: no growth in time
  const VibrationRun half = vibrate(line, 0.0, 5e-3, T / 50, 5 * T, 1.0);
  EXPECT_NEAR(std::log2(first.energy_drift / half.energy_drift), 2.0, 0.1);  // amplitude squared
  RecordProperty("energy_drift_linear", std::to_string(linear.energy_drift));
  RecordProperty("energy_drift_amplitude_1e-3_span", std::to_string(first.energy_drift));
}

TEST(HermiteDynamics, ObservedOrderInTimeIsTwo) {
  const Beam beam;
  const line::HermiteLine line = beam.make();
  const double omega = std::pow(kPi / beam.length, 2) * std::sqrt(beam.ei / beam.mass_per_length());
  const double T = 2 * kPi / omega, t_end = 1.25 * T;
  auto midspan_at_end = [&](int steps_per_period, double rho) {
    return vibrate(line, 0.0, 1e-3, T / steps_per_period, t_end, rho).midspan.back();
  };
  for (double rho : {1.0, 0.4}) {
    const double reference = midspan_at_end(640, rho);
    const double e1 = std::abs(midspan_at_end(20, rho) - reference);
    const double e2 = std::abs(midspan_at_end(40, rho) - reference);
    const double e3 = std::abs(midspan_at_end(80, rho) - reference);
    EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.25) << "rhoInf " << rho;
    EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.25) << "rhoInf " << rho;
  }
}

TEST(HermiteDynamics, ARigidTranslationNeverSubdividesAndALargeTurnDoes) {
  const Beam beam;
  const line::HermiteLine line = beam.make();
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(0.4), {});
  // The whole weightless line moving at 300 m/s: a 30 m rigid translation in one 0.1 s step.
  const Vector3d velocity(0, 300, 0);
  dynamics::HermiteLineState state = first_mode(line, 0.0, 0.0);
  for (int i = 0; i < line.node_count(); ++i) state.v.segment<3>(6 * i) = velocity;
  dynamics::EndMotions start = held(Vector3d::Zero(), Vector3d(beam.length, 0, 0));
  start.a.velocity = start.b.velocity = velocity;
  dynamics::EndMotions target = start;
  target.a.position += 0.1 * velocity;
  target.b.position += 0.1 * velocity;
  stepper.initialize(state, start, 0.0);
  auto report = stepper.advance(state, 0.0, 0.1, start, target);
  ASSERT_TRUE(report.converged);
  EXPECT_EQ(report.substeps, 1);
  EXPECT_EQ(stepper.subdivided_intervals(), 0);
  EXPECT_NEAR(state.q[6 * 10 + 1], 30.0, 1e-9);
  // From rest, swing End B through 90 degrees about End A in one 0.5 s step: the tangents
  // near End B turn far beyond 15 deg, so the interval is re-advanced in substeps on the quintic
  // trajectory (which starts and ends at rest).
  dynamics::HermiteLineStepper swinger(line, dynamics::GeneralisedAlpha::from_rho_inf(0.4), {});
  dynamics::HermiteLineState rest = first_mode(line, 0.0, 0.0);
  const dynamics::EndMotions straight = held(Vector3d::Zero(), Vector3d(beam.length, 0, 0));
  swinger.initialize(rest, straight, 0.0);
  const dynamics::EndMotions swung = held(Vector3d::Zero(), Vector3d(0, 0, -beam.length));
  report = swinger.advance(rest, 0.0, 0.5, straight, swung);
  ASSERT_TRUE(report.converged);
  EXPECT_GT(report.substeps, 1);
  EXPECT_EQ(swinger.subdivided_intervals(), 1);
  EXPECT_LE((rest.q.segment<3>(6 * (line.node_count() - 1)) - swung.b.position).norm(), 1e-12);
  RecordProperty("swing_substeps", std::to_string(report.substeps));
}

TEST(HermiteDynamics, QuinticTrajectoryMatchesItsEndsAndDifferentiatesExactly) {
  dynamics::EndMotion p0, p1;
  p0.position = Vector3d(1, 2, 3);
  p0.velocity = Vector3d(-1, 0.5, 2);
  p0.acceleration = Vector3d(0.3, -4, 1);
  p1.position = Vector3d(-2, 1, 0);
  p1.velocity = Vector3d(3, -1, 0);
  p1.acceleration = Vector3d(-2, 1, 5);
  const double T = 0.7, h = 1e-5;
  const dynamics::EndMotion end = dynamics::quintic_motion(p0, p1, T, T);
  const dynamics::EndMotion start = dynamics::quintic_motion(p0, p1, T, 0.0);
  EXPECT_LE((start.position - p0.position).norm() + (start.velocity - p0.velocity).norm() +
                (start.acceleration - p0.acceleration).norm(), 1e-12);
  EXPECT_LE((end.position - p1.position).norm() + (end.velocity - p1.velocity).norm() +
                (end.acceleration - p1.acceleration).norm(), 1e-11);
  for (double tau : {0.1, 0.35, 0.6}) {
    const auto plus = dynamics::quintic_motion(p0, p1, T, tau + h);
    const auto minus = dynamics::quintic_motion(p0, p1, T, tau - h);
    const auto mid = dynamics::quintic_motion(p0, p1, T, tau);
    EXPECT_LE((mid.velocity - (plus.position - minus.position) / (2 * h)).norm(), 1e-7);
    EXPECT_LE((mid.acceleration - (plus.velocity - minus.velocity) / (2 * h)).norm(), 1e-6);
  }
}

TEST(HermiteDynamics, LazyWaveStaysAtItsStaticEquilibrium) {
  // The Gulf of Mexico 80 m lazy wave (the original's lozon_gomex80_power_cable.dat, every
  // NumSegs halved) held at both ends from its static equilibrium: end tensions constant to
  // 1e-6 relative over 100 s at dt = 0.1 s in still water (drag and added mass on; no transient:
  // the dynamics start at rest in balance).
  const line::HermiteLine line = test::gomex80_lazy_wave(224, 160, 128);
  const Vector3d a = test::kGomex80HangOff, b = test::kGomex80Anchor;
  const statics::HermiteCableStatics statics = statics::solve_hermite_cable_statics(line, a, b);
  const env::StillWater water;
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(0.4), {}, &water);
  dynamics::HermiteLineState state;
  state.q = statics.q;
  state.v.setZero(line.dof_count());
  const dynamics::EndMotions ends = held(a, b);
  stepper.initialize(state, ends, 0.0);
  const Eigen::Matrix<double, 6, 1> start = stepper.end_forces(state);
  double worst_a = 0.0, worst_b = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const auto report = stepper.advance(state, 0.1 * k, 0.1, ends, ends);
    ASSERT_TRUE(report.converged) << "step " << k;
    const Eigen::Matrix<double, 6, 1> f = stepper.end_forces(state);
    worst_a = std::max(worst_a, std::abs(f.head<3>().norm() - start.head<3>().norm()) / start.head<3>().norm());
    worst_b = std::max(worst_b, std::abs(f.tail<3>().norm() - start.tail<3>().norm()) / start.tail<3>().norm());
  }
  EXPECT_LT(worst_a, 1e-6);
  EXPECT_LT(worst_b, 1e-6);
  RecordProperty("end_tension_change_A", std::to_string(worst_a));
  RecordProperty("end_tension_change_B", std::to_string(worst_b));
}

}  // namespace
}  // namespace cabledyn

namespace cabledyn {
namespace {

TEST(HermiteDynamics, TensileAuditRejectsOrReportsACompressedSpan) {
  // A straight beam pinned with its chord 1e-4 short: a uniform compression EA * 1e-4 = 100 N,
  // below its Euler load (987 N), so it stays straight; the threshold is 2e-6 EA = 2 N.
  const Beam beam;
  const line::HermiteLine line = beam.make();
  const double shortening = -1e-4;
  auto run_one_step = [&](dynamics::TensileSafety mode, double stretch) {
    dynamics::HermiteStepperSettings settings;
    settings.tensile_safety = mode;
    dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(0.4), settings);
    dynamics::HermiteLineState state = first_mode(line, stretch, 0.0);
    const dynamics::EndMotions ends = held(Vector3d::Zero(), Vector3d((1 + stretch) * beam.length, 0, 0));
    stepper.initialize(state, ends, 0.0);
    stepper.advance(state, 0.0, 0.05, ends, ends);
    return stepper.worst_tensile_event();
  };
  try {
    run_one_step(dynamics::TensileSafety::kError, shortening);
    FAIL() << "the compressed step was accepted";
  } catch (const AdmissibilityError& e) {
    EXPECT_NE(std::string(e.what()).find("beam: element"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tensile_safety"), std::string::npos) << e.what();
  }
  const dynamics::TensileEvent warned = run_one_step(dynamics::TensileSafety::kWarn, shortening);
  EXPECT_TRUE(warned.occurred);
  EXPECT_NEAR(warned.mean_force, beam.ea * shortening, 1e-3 * beam.ea * std::abs(shortening));
  EXPECT_NEAR(warned.threshold, -2e-6 * beam.ea, 1e-12);
  EXPECT_NEAR(warned.time, 0.05, 1e-15);
  EXPECT_FALSE(run_one_step(dynamics::TensileSafety::kOff, shortening).occurred);
  EXPECT_FALSE(run_one_step(dynamics::TensileSafety::kError, 1e-4).occurred);  // in tension: passes
}

}  // namespace
}  // namespace cabledyn

namespace cabledyn {
namespace {

TEST(HermiteDynamics, EndReactionCarriesHalfTheEndElementsMassInRigidTranslation) {
  // A straight, unstretched, weightless cable translating rigidly with acceleration a0 (every
  // position DOF accelerates by a0, every tangent stays): the residual is zero, so the end
  // reaction is the end node's inertia alone. The consistent cubic-Hermite mass gives each end
  // node int N1 ds = L_e / 2 of the end element (13/35 + 9/70 of m L_e), and the added mass
  // rho Ca_n A (I - t t^T) acts on the normal part the same way (Ca_t = 0): closed form
  // -(L_e / 2) [rho_A a0 + rho Ca_n A (a0 - (a0 . t) t)].
  Beam beam;
  beam.ca_normal = 1.0;
  const line::HermiteLine line = beam.make();
  const env::StillWater water;  // added mass on, no current
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(0.4), {}, &water);
  const Vector3d a0(0.3, -0.2, 0.5), t(1.0, 0.0, 0.0);
  dynamics::HermiteLineState state;
  state.q.setZero(line.dof_count());
  state.v.setZero(line.dof_count());
  state.a.setZero(line.dof_count());
  state.force.setZero(line.dof_count());
  for (int i = 0; i < line.node_count(); ++i) {
    state.q.segment<3>(6 * i) = Vector3d(line.node_arc_length()[i], 0.0, -20.0);
    state.q.segment<3>(6 * i + 3) = t;
    state.a.segment<3>(6 * i) = a0;
  }
  const double half = 0.5 * beam.length / beam.elements;
  const double area = 0.25 * kPi * beam.diameter * beam.diameter;
  const Vector3d normal = a0 - a0.dot(t) * t;
  const Vector3d expected = -half * (beam.mass_per_length() * a0 + env::Environment{}.water_density * beam.ca_normal * area * normal);
  const Eigen::Matrix<double, 6, 1> reaction = stepper.end_reactions(state, 0.0);
  EXPECT_LT((reaction.head<3>() - expected).norm(), 1e-9 * expected.norm()) << reaction.transpose();
  EXPECT_LT((reaction.tail<3>() - expected).norm(), 1e-9 * expected.norm()) << reaction.transpose();
  // Without the inertia the end force is the (zero) residual's.
  EXPECT_EQ(stepper.end_forces(state).norm(), 0.0);
}

}  // namespace
}  // namespace cabledyn
