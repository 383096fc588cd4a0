// Verification: the staggered scheme for free points (spec "Attached objects and line ends",
// Free points: implicit-Euler points around the implicit line step, the line ends' own blocks
// linearly implicit; docs/points.md "The staggered scheme"). A massless connector, and one whose
// added mass is 200 times its structural mass, between two chains pulled by a surging fairlead
// stay stable at dt = 0.1 s and 0.5 s and approach a dt = 0.005 s run of the same scheme; the
// staggered and the monolithic schemes converge to the same tensions as dt -> 0, the staggered
// at its observed order (1, implicit Euler). A clump released off balance between two chains
// settles to the static balance of two closed-form elastic catenaries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "cabledyn_core/math/catenary.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/line_fixtures.hpp"

namespace cabledyn::model {
namespace {

constexpr double kG = 9.80665, kRho = 1025.0;

struct ConnectorSetup {
  PointScheme scheme{PointScheme::kStaggered};
  double dt{0.1};
  double mass{0.0}, volume{0.0}, added_mass_coefficient{0.0};  // the connector's POINTS columns
  double sample_every{0.5};  // s, the tension samples
};

// A fairlead surging 2 m over 10 s pulls a chain through a connector to a second chain and its
// anchor (the monolithic scheme's test, tests/verification/points_dynamics_test.cpp).
std::vector<double> connector_tensions(const ConnectorSetup& setup) {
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
  spec.point_scheme.scheme = setup.scheme;
  const double omega = 2.0 * std::numbers::pi / 10.0, amplitude = 2.0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    MotionSample sample;
    sample.time = t;
    sample.point = 1;
    // x = -A (1 - cos wt)^2 / 4: from rest with zero acceleration and jerk.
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
  std::vector<double> tensions;  // fairlead, then connector end of line 1, per sample
  const int per_sample = static_cast<int>(std::lround(setup.sample_every / setup.dt));
  const int steps = static_cast<int>(std::lround(10.0 / setup.dt));
  for (int step = 1; step <= steps; ++step) {
    model.advance(setup.dt);
    if (step % per_sample == 0) {
      tensions.push_back(model.lines()[0].end_force.head<3>().norm());
      tensions.push_back(model.lines()[0].end_force.tail<3>().norm());
    }
  }
  return tensions;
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
// a small step. Each coarse run is compared with a dt = 0.005 s run of the same scheme.
void expect_stable_and_close(const ConnectorSetup& base, const char* label, double tolerance_01, double tolerance_05) {
  ConnectorSetup fine = base, coarse = base, largest = base;
  fine.dt = 0.005;
  coarse.dt = 0.1;
  largest.dt = 0.5;
  const std::vector<double> reference = connector_tensions(fine);
  const std::vector<double> at_01 = connector_tensions(coarse), at_05 = connector_tensions(largest);
  ASSERT_TRUE(all_finite(at_01) && all_finite(at_05)) << label;
  const double scale = max_value(reference);
  const double e01 = max_difference(at_01, reference), e05 = max_difference(at_05, reference);
  std::printf("staggered %s: peak tension %.1f N; largest tension difference to dt 0.005 s: %.1f N (%.3f %%) at "
              "dt 0.1 s, %.1f N (%.3f %%) at dt 0.5 s\n",
              label, scale, e01, 100.0 * e01 / scale, e05, 100.0 * e05 / scale);
  EXPECT_LT(e01 / scale, tolerance_01) << label;
  EXPECT_LT(e05 / scale, tolerance_05) << label;
  EXPECT_LT(e01, e05) << label;  // closer at the smaller step
}

TEST(PointsStaggered, MasslessConnectorIsStableAtLargeStepsAndFollowsAFineRun) {
  expect_stable_and_close({}, "massless connector", 0.02, 0.10);
}

TEST(PointsStaggered, ConnectorWithAddedMassAboveItsMassIsStableAtLargeSteps) {
  ConnectorSetup setup;
  setup.mass = 10.0;  // structural 10 kg against rho V Ca = 2050 kg of added mass
  setup.volume = 2.0;
  setup.added_mass_coefficient = 1.0;
  expect_stable_and_close(setup, "connector, added mass 205 x its mass", 0.02, 0.10);
}

// Both schemes converge to the same solution: the monolithic dt = 0.005 s run (second order, its
// own error there about 1e-5 of the tension) is the reference; the staggered error falls at
// first order, and its dt = 0.005 s run agrees with the monolithic one to that order.
TEST(PointsStaggered, ConvergesToTheMonolithicSchemeAtFirstOrder) {
  ConnectorSetup monolithic;
  monolithic.scheme = PointScheme::kMonolithic;
  monolithic.dt = 0.005;
  monolithic.sample_every = 0.1;
  const std::vector<double> reference = connector_tensions(monolithic);
  const double scale = max_value(reference);
  std::vector<double> errors;
  for (const double dt : {0.1, 0.05, 0.025, 0.005}) {
    ConnectorSetup staggered;
    staggered.dt = dt;
    staggered.sample_every = 0.1;
    errors.push_back(max_difference(connector_tensions(staggered), reference));
  }
  const double order_1 = std::log2(errors[0] / errors[1]), order_2 = std::log2(errors[1] / errors[2]);
  std::printf("staggered vs monolithic (dt 0.005 s): error %.4f %% (dt 0.1), %.4f %% (0.05), %.4f %% (0.025), "
              "%.4f %% (0.005) of %.1f N; observed order %.3f, %.3f\n",
              100.0 * errors[0] / scale, 100.0 * errors[1] / scale, 100.0 * errors[2] / scale,
              100.0 * errors[3] / scale, scale, order_1, order_2);
  EXPECT_NEAR(order_1, 1.0, 0.25);
  EXPECT_NEAR(order_2, 1.0, 0.25);
  // dt 0.005 s is 5 x below dt 0.025 s: a first-order error shrinks about fivefold.
  EXPECT_LT(errors[3], 0.35 * errors[2]);
}

// ---- A clump weight released off balance settles to the closed-form static balance.

const Eigen::Vector3d kLeft(-60.0, 0.0, -20.0), kRight(50.0, 0.0, -10.0);
constexpr double kLeftLength = 70.0, kRightLength = 60.0;
constexpr double kClumpMass = 5000.0, kClumpVolume = 0.5, kChainMass = 50.0, kChainDiameter = 0.1;

// Force the closed-form elastic catenary of one line exerts on its lower end at `lower`.
Eigen::Vector3d catenary_pull(const Eigen::Vector3d& upper, double length, const Eigen::Vector3d& lower) {
  const double w = (kChainMass - kRho * 0.25 * std::numbers::pi * kChainDiameter * kChainDiameter) * kG;
  math::CatenaryProblem problem;
  problem.segments = {{length, 5e8, w}};
  const Eigen::Vector2d horizontal = (upper - lower).head<2>();
  problem.horizontal_span = horizontal.norm();
  problem.vertical_rise = upper.z() - lower.z();
  const math::CatenarySolution solution = math::solve_catenary(problem);
  const Eigen::Vector2d e = horizontal / horizontal.norm();
  return {solution.anchor_force.x * e.x(), solution.anchor_force.x * e.y(), solution.anchor_force.z};
}

// The independent balance: the two catenary pulls and the clump's net weight, Newton on (x, z).
Eigen::Vector3d closed_form_clump() {
  const double weight = (kClumpMass - kRho * kClumpVolume) * kG;
  const auto residual = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector3d c(p.x(), 0.0, p.y());
    const Eigen::Vector3d f = catenary_pull(kLeft, kLeftLength, c) + catenary_pull(kRight, kRightLength, c);
    return Eigen::Vector2d(f.x(), f.z() - weight);
  };
  Eigen::Vector2d p(0.0, -50.0);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Vector2d r = residual(p);
    if (r.norm() < 1e-9 * weight) break;
    Eigen::Matrix2d j;
    const double h = 1e-6;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d plus = p, minus = p;
      plus[k] += h;
      minus[k] -= h;
      j.col(k) = (residual(plus) - residual(minus)) / (2 * h);
    }
    p -= j.lu().solve(r);
  }
  return {p.x(), 0.0, p.y()};
}

TEST(PointsStaggered, ClumpReleasedOffBalanceSettlesToTheCatenaryBalance) {
  line::TensionLineType chain = test::line_type(kChainDiameter, kChainMass, 5e8, -0.8);
  chain.cd_normal = 1.2;  // the damping that settles the swing
  ModelSpec spec;
  spec.environment.water_density = kRho;
  spec.environment.gravity = kG;
  spec.points.push_back({1, PointKind::kFixed, kLeft, 0});
  spec.points.push_back({2, PointKind::kFixed, kRight, 0});
  PointSpec clump{3, PointKind::kFree, {2.0, 0.0, -46.0}, 0};  // about 4 m off its balance
  clump.params = {kClumpMass, kClumpVolume, 2.0, 1.0};
  spec.points.push_back(clump);
  spec.lines.push_back({1, 1, 3, {{chain, kLeftLength, 28}}, false, false, 0});
  spec.lines.push_back({2, 2, 3, {{chain, kRightLength, 24}}, false, false, 0});
  spec.points_at_deck_position = true;  // bodyIC deck: released from rest where the deck puts it
  spec.point_scheme.scheme = PointScheme::kStaggered;
  const Eigen::Vector3d exact = closed_form_clump();
  Model model(spec);
  model.solve_statics();
  model.start_dynamics();
  const Eigen::Vector3d start = model.points()[2].motion.position;
  const double dt = 0.2;
  double last_motion = 0.0;
  for (int step = 1; step <= 1500; ++step) {
    const Eigen::Vector3d before = model.points()[2].motion.position;
    model.advance(dt);
    if (step > 1450) last_motion = std::max(last_motion, (model.points()[2].motion.position - before).norm());
  }
  const Eigen::Vector3d settled = model.points()[2].motion.position;
  const double error = (settled - exact).norm(), offset = (start - exact).norm();
  std::printf("staggered clump: released %.3f m from the closed-form balance (%.6f, %.6f); after 300 s at "
              "(%.6f, %.6f), %.3e m from it; largest step motion over the last 10 s %.2e m\n",
              offset, exact.x(), exact.z(), settled.x(), settled.z(), error, last_motion);
  EXPECT_GT(offset, 3.0);
  // The element discretisation alone puts the finite-element balance 9.6e-4 m from the closed
  // form at 2.5 m elements (tests/verification/points_statics_test.cpp).
  EXPECT_LT(error, 2e-3);
  EXPECT_LT(last_motion, 1e-5);
}

}  // namespace
}  // namespace cabledyn::model
