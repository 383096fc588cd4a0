// Verification: the monolithic junction scheme for free points (spec "Rigid-body time
// integration"). A point mass on a light line swings with the pendulum period 2 pi sqrt(L/g)
// (0.5 %); a massless connector between two lines, driven by a surging fairlead, is stable at
// dt = 0.1 s, follows a dt = 0.005 s run within 1 % in tension and converges at order 2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "cabledyn_core/model/model.hpp"
#include "support/line_fixtures.hpp"

namespace cabledyn::model {
namespace {

constexpr double kG = 9.80665;

TEST(PointsDynamics, PointMassOnALightLineSwingsWithThePendulumPeriod) {
  const double length = 10.0, angle = 0.05;
  ModelSpec spec;
  spec.environment.gravity = kG;
  spec.points.push_back({1, PointKind::kFixed, {0.0, 0.0, -5.0}, 0});
  PointSpec bob{2, PointKind::kFree, {length * std::sin(angle), 0.0, -5.0 - length * std::cos(angle)}, 0};
  bob.params = {100.0, 0.0, 0.0, 0.0};
  spec.points.push_back(bob);
  // 2 mm line of 0.005 kg/m: 5e-4 of the bob's mass, in tension under its weight.
  spec.lines.push_back({1, 1, 2, {{test::line_type(0.002, 0.005, 1e9), length, 10}}, false, false, 0});
  spec.points_at_deck_position = true;  // released from rest at the deck position
  Model model(spec);
  model.solve_statics();
  model.start_dynamics();
  const double dt = 0.01;
  std::vector<double> crossings;
  double previous_x = model.points()[1].motion.position.x();
  for (int step = 0; step < 2000; ++step) {
    model.advance(dt);
    const double x = model.points()[1].motion.position.x();
    if (previous_x > 0.0 && x <= 0.0) crossings.push_back(model.time() - dt * x / (x - previous_x));
    previous_x = x;
  }
  ASSERT_GE(crossings.size(), 3u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double expected = 2.0 * std::numbers::pi * std::sqrt(length / kG);
  std::printf("pendulum: period %.6f s against 2 pi sqrt(L/g) = %.6f s (%.3f %%)\n", period, expected,
              100.0 * (period / expected - 1.0));
  EXPECT_NEAR(period / expected, 1.0, 5e-3);
}

// A fairlead surging 2 m over 10 s pulls a chain through a massless connector to an anchor.
struct ConnectorRun {
  std::vector<double> fairlead_tension, connector_tension;  // every 0.1 s
};

ConnectorRun run_connector(double dt, bool single_line = false) {
  line::TensionLineType chain = test::line_type(0.1, 60.0, 6e8, -0.5);
  chain.cd_normal = 1.2;
  chain.ca_normal = 1.0;
  ModelSpec spec;
  spec.environment.gravity = kG;
  spec.points.push_back({1, PointKind::kCoupled, {0.0, 0.0, -10.0}, 0});
  spec.points.push_back({2, PointKind::kFree, {70.0, 0.0, -60.0}, 0});  // Mass = Vol = 0
  spec.points.push_back({3, PointKind::kFixed, {150.0, 0.0, -100.0}, 0});
  if (single_line) {
    spec.points.erase(spec.points.begin() + 1);
    spec.lines.push_back({1, 1, 3, {{chain, 85.0, 17}, {chain, 105.0, 21}}, false, false, 0});
  } else {
    spec.lines.push_back({1, 1, 2, {{chain, 85.0, 17}}, false, false, 0});
    spec.lines.push_back({2, 2, 3, {{chain, 105.0, 21}}, false, false, 0});
  }
  const double omega = 2.0 * std::numbers::pi / 10.0, amplitude = 2.0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    MotionSample sample;
    sample.time = t;
    sample.point = 1;
    // x = -A (1 - cos wt)^2 / 4: starts from rest with zero acceleration and jerk, so the
    // start excites no axial ringing that a fine step would resolve and a coarse one damp.
    const double c = std::cos(omega * t), sn = std::sin(omega * t);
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
  const int per_sample = static_cast<int>(std::lround(0.1 / dt));
  for (int step = 1; step <= static_cast<int>(std::lround(10.0 / dt)); ++step) {
    model.advance(dt);
    if (step % per_sample == 0) {
      run.fairlead_tension.push_back(model.lines()[0].end_force.head<3>().norm());
      run.connector_tension.push_back(single_line ? 0.0 : model.lines()[0].end_force.tail<3>().norm());
    }
  }
  return run;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  return worst;
}

double max_value(const std::vector<double>& a) { return *std::max_element(a.begin(), a.end()); }

// A massless connector between two lines is an ordinary node of one line of both sections: the
// junction scheme reproduces the single line's step (the same generalised-alpha equations).
TEST(PointsDynamics, MasslessConnectorJoinsTwoLinesAsOneLine) {
  const ConnectorRun joined = run_connector(0.1), single = run_connector(0.1, true);
  const double difference = max_difference(joined.fairlead_tension, single.fairlead_tension);
  std::printf("connector vs one line at dt 0.1: %.3e N of %.1f N\n", difference, max_value(single.fairlead_tension));
  EXPECT_LT(difference, 1e-5 * max_value(single.fairlead_tension));
}

TEST(PointsDynamics, MasslessConnectorIsStableAtLargeStepsAndSecondOrder) {
  const ConnectorRun reference = run_connector(0.005);
  const ConnectorRun coarse = run_connector(0.1), medium = run_connector(0.05);
  const double scale = max_value(reference.fairlead_tension);
  const double e_coarse = std::max(max_difference(coarse.fairlead_tension, reference.fairlead_tension),
                                   max_difference(coarse.connector_tension, reference.connector_tension));
  const double e_medium = std::max(max_difference(medium.fairlead_tension, reference.fairlead_tension),
                                   max_difference(medium.connector_tension, reference.connector_tension));
  const double order = std::log2(e_coarse / e_medium);
  std::printf("connector: max tension %.1f N; error %.4f %% (dt 0.1), %.4f %% (dt 0.05); order %.3f\n", scale,
              100.0 * e_coarse / scale, 100.0 * e_medium / scale, order);
  ASSERT_EQ(coarse.fairlead_tension.size(), reference.fairlead_tension.size());
  EXPECT_LT(e_coarse / scale, 0.01);
  EXPECT_GT(order, 1.8);
}

}  // namespace
}  // namespace cabledyn::model
