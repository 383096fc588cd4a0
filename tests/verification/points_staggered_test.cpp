// Verification: the staggered scheme for free points (spec "Attached objects and line ends",
// Free points: implicit-Euler points around the implicit line step, the line ends' own blocks
// linearly implicit; docs/points.md "The staggered scheme"). A massless connector, and one whose
// added mass is 205 times its structural mass, between two chains pulled by a surging fairlead
// stay bounded at dt = 0.1 s and 0.5 s and return to the static tension once the fairlead
// rests; their tension differences to a dt = 0.005 s run of the same scheme are printed (large:
// the step-start coupling to the first interior node acts as a damper of about k_segment dt on
// motion along a stiff line). A pendulum converges to the monolithic scheme's answer at the
// observed order 1 of implicit Euler.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "cabledyn_core/model/model.hpp"
#include "support/line_fixtures.hpp"

namespace cabledyn::model {
namespace {

constexpr double kG = 9.80665, kRho = 1025.0;
constexpr double kHeldUntil = 40.0;  // s: the surge is over at 10 s, the fairlead rests after it

struct ConnectorRun {
  std::vector<double> tensions;  // fairlead, then connector end of line 1, per sample over 0-10 s
  double static_tension{0.0};    // fairlead, at t = 0
  double final_tension{0.0};     // fairlead, at kHeldUntil
  double peak_tension{0.0};      // fairlead, over the run
};

struct ConnectorSetup {
  PointScheme scheme{PointScheme::kStaggered};
  double dt{0.1};
  double mass{0.0}, volume{0.0}, added_mass_coefficient{0.0};  // the connector's POINTS columns
  double sample_every{0.5};  // s, the tension samples
};

// A fairlead surging 2 m over 10 s pulls a chain through a connector to a second chain and its
// anchor (the monolithic scheme's test, tests/verification/points_dynamics_test.cpp).
ConnectorRun connector_run(const ConnectorSetup& setup, double duration) {
  line::TensionLineType chain = test::line_type(0.1, 60.0, 6e8, -0.5);
  chain.cd_normal = 1.2;
  chain.ca_normal = 1.0;
  ModelSpec spec;
  spec.environment.gravity = kG;
  spec.environment.water_density = kRho;
  spec.points.push_back({1, PointKind::kCoupled, {0.0, 0.0, -10.0}, 0});
  PointSpec connector{2, PointKind::kFree, {70.0, 0.0, -60.0}, 0};
  connector.params = {setup.mass, setup.volume, 0.0, setup.added_mass_coefficient};
  spec.points.push_back(connector);
  spec.points.push_back({3, PointKind::kFixed, {150.0, 0.0, -100.0}, 0});
  spec.lines.push_back({1, 1, 2, {{chain, 85.0, 17}}, false, false, 0});
  spec.lines.push_back({2, 2, 3, {{chain, 105.0, 21}}, false, false, 0});
  spec.point_scheme = setup.scheme;
  const double omega = 2.0 * std::numbers::pi / 10.0, amplitude = 2.0;
  for (int k = 0; k <= 100 * static_cast<int>(kHeldUntil); ++k) {
    const double t = 0.01 * k;
    MotionSample sample;
    sample.time = t;
    sample.point = 1;
    // x = -A (1 - cos wt)^2 / 4 over one period from rest (zero acceleration and jerk at both
    // ends), then at rest.
    const double c = std::cos(omega * std::min(t, 10.0)), sn = std::sin(omega * std::min(t, 10.0));
    sample.motion.position = Eigen::Vector3d(-0.25 * amplitude * (1 - c) * (1 - c), 0.0, -10.0);
    sample.motion.velocity = Eigen::Vector3d(-0.5 * amplitude * omega * (1 - c) * sn, 0.0, 0.0);
    sample.motion.acceleration =
        Eigen::Vector3d(-0.5 * amplitude * omega * omega * (sn * sn + (1 - c) * c), 0.0, 0.0);
    spec.motion.push_back(sample);
  }
  Model model(spec);
  model.solve_statics();
  model.start_dynamics();
  ConnectorRun run;
  run.static_tension = model.lines()[0].end_force.head<3>().norm();
  const int per_sample = static_cast<int>(std::lround(setup.sample_every / setup.dt));
  const int steps = static_cast<int>(std::lround(duration / setup.dt));
  for (int step = 1; step <= steps; ++step) {
    model.advance(setup.dt);
    const double fairlead = model.lines()[0].end_force.head<3>().norm();
    run.peak_tension = std::max(run.peak_tension, fairlead);
    if (step % per_sample == 0 && model.time() < 10.0 + 0.5 * setup.dt) {
      run.tensions.push_back(fairlead);
      run.tensions.push_back(model.lines()[0].end_force.tail<3>().norm());
    }
  }
  run.final_tension = model.lines()[0].end_force.head<3>().norm();
  return run;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  return worst;
}

double max_value(const std::vector<double>& a) { return *std::max_element(a.begin(), a.end()); }

bool all_finite(const std::vector<double>& a) {
  return std::all_of(a.begin(), a.end(), [](double x) { return std::isfinite(x); });
}

// The stability claim of the spec: the point's solve holds its line ends' mass and end-segment
// stiffness, so neither a massless connector nor added mass far above the structural mass needs
// a small step. Stable here means bounded, and back at the static tension once the fairlead has
// rested for 30 s; the differences to a dt = 0.005 s run of the same scheme are printed.
void expect_stable(const ConnectorSetup& base, const char* label) {
  ConnectorSetup fine = base, coarse = base, largest = base;
  fine.dt = 0.005;
  coarse.dt = 0.1;
  largest.dt = 0.5;
  const ConnectorRun reference = connector_run(fine, 10.0);
  const ConnectorRun at_01 = connector_run(coarse, kHeldUntil), at_05 = connector_run(largest, kHeldUntil);
  ASSERT_TRUE(all_finite(at_01.tensions) && all_finite(at_05.tensions)) << label;
  const double scale = max_value(reference.tensions);
  const double e01 = max_difference(at_01.tensions, reference.tensions);
  const double e05 = max_difference(at_05.tensions, reference.tensions);
  std::printf("staggered %s: static fairlead tension %.1f N, peak %.1f N at dt 0.005 s; largest tension difference "
              "to it over the surge %.4g N (%.1f %%) at dt 0.1 s, %.4g N (%.1f %%) at dt 0.5 s; fairlead tension "
              "after 30 s at rest %.1f N (dt 0.1 s), %.1f N (dt 0.5 s)\n",
              label, at_01.static_tension, scale, e01, 100.0 * e01 / scale, e05, 100.0 * e05 / scale,
              at_01.final_tension, at_05.final_tension);
  for (const ConnectorRun* run : {&at_01, &at_05}) {
    EXPECT_LT(run->peak_tension, 100.0 * run->static_tension) << label;  // bounded: no growth
    EXPECT_NEAR(run->final_tension, run->static_tension, 0.05 * run->static_tension) << label;  // back at rest
  }
}

TEST(PointsStaggered, MasslessConnectorIsStableAtLargeSteps) { expect_stable({}, "massless connector"); }

TEST(PointsStaggered, ConnectorWithAddedMassAboveItsMassIsStableAtLargeSteps) {
  ConnectorSetup setup;
  setup.mass = 10.0;  // structural 10 kg against rho V Ca = 2050 kg of added mass
  setup.volume = 2.0;
  setup.added_mass_coefficient = 1.0;
  expect_stable(setup, "connector, added mass 205 x its mass");
}

// A 100 kg bob on a 10 m line released 0.3 rad from the vertical: the staggered bob's position
// at t = 3 s converges to the monolithic scheme's (dt = 0.00125 s, second order: its own error
// there is far below the staggered ones) at order 1.
Eigen::Vector3d pendulum_at_3s(PointScheme scheme, double dt) {
  const double length = 10.0, angle = 0.3;
  ModelSpec spec;
  spec.environment.gravity = kG;
  spec.points.push_back({1, PointKind::kFixed, {0.0, 0.0, -5.0}, 0});
  PointSpec bob{2, PointKind::kFree, {length * std::sin(angle), 0.0, -5.0 - length * std::cos(angle)}, 0};
  bob.params = {100.0, 0.0, 0.0, 0.0};
  spec.points.push_back(bob);
  spec.lines.push_back({1, 1, 2, {{test::line_type(0.02, 0.5, 1e7, -0.5), length, 10}}, false, false, 0});
  spec.points_at_deck_position = true;
  spec.point_scheme = scheme;
  Model model(spec);
  model.solve_statics();
  model.start_dynamics();
  for (int step = 0; step < static_cast<int>(std::lround(3.0 / dt)); ++step) model.advance(dt);
  return model.points()[1].motion.position;
}

TEST(PointsStaggered, PendulumConvergesToTheMonolithicAnswerAtFirstOrder) {
  const Eigen::Vector3d reference = pendulum_at_3s(PointScheme::kMonolithic, 0.00125);
  std::vector<double> errors;
  for (const double dt : {0.01, 0.005, 0.0025})
    errors.push_back((pendulum_at_3s(PointScheme::kStaggered, dt) - reference).norm());
  const double order_1 = std::log2(errors[0] / errors[1]), order_2 = std::log2(errors[1] / errors[2]);
  std::printf("staggered pendulum: bob at 3 s %.4f m (dt 0.01 s), %.4f m (0.005), %.4f m (0.0025) from the "
              "monolithic dt 0.00125 s answer; observed order %.3f, %.3f\n",
              errors[0], errors[1], errors[2], order_1, order_2);
  EXPECT_NEAR(order_1, 1.0, 0.3);
  EXPECT_NEAR(order_2, 1.0, 0.3);
  EXPECT_LT(errors[2], 0.2);
}

}  // namespace
}  // namespace cabledyn::model
