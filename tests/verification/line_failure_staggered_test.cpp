// Verification: FAILURE on the staggered scheme, the scheme the spec runs FAILURE decks on
// ("Rigid-body time integration", "Line failure": the reserve point "is integrated on its
// line-end loads within the same line step"; docs/line_failure.md). The three-line buoy of
// tests/verification/line_failure_test.cpp loses line 1 at t = 50 s and drifts to the two-line
// static balance; a line released at both ends falls with the momentum balance of its submerged
// weight, to the first order of the scheme; checkpoints before and after the failure, and of a
// connector system, continue bit-identically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_checkpoint.hpp"
#include "support/line_fixtures.hpp"

namespace cabledyn::model {
namespace {

constexpr double kG = 9.80665;
constexpr double kRadius = 60.0;  // anchor radius, m
constexpr double kDepth = 100.0;

line::TensionLineType wire() {
  line::TensionLineType type = test::line_type(0.08, 30.0, 5e8, -0.8);
  type.cd_normal = 1.2;
  type.cd_tangential = 0.2;
  type.ca_normal = 1.0;
  return type;
}

// Point 4 is the buoy, points 1-3 the anchors at 0, 120 and 240 deg; line k runs from the buoy
// (End A) to anchor k. With `without_line_1` the deck's line 1 is left out.
ModelSpec buoy_spec(bool without_line_1 = false) {
  ModelSpec spec;
  spec.environment.gravity = kG;
  spec.environment.water_depth = kDepth;
  for (int k = 0; k < 3; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 3.0;
    spec.points.push_back({k + 1, PointKind::kFixed,
                           {kRadius * std::cos(angle), kRadius * std::sin(angle), -kDepth}, 0});
  }
  PointSpec buoy{4, PointKind::kFree, {0.0, 0.0, -42.0}, 0};
  buoy.params = {5000.0, 20.0, 30.0, 1.0};  // net buoyancy (1025 * 20 - 5000) g = 152 kN
  spec.points.push_back(buoy);
  for (int k = without_line_1 ? 1 : 0; k < 3; ++k)
    spec.lines.push_back({k + 1, 4, k + 1, {{wire(), 84.0, 12}}, false, false, 0});
  spec.point_scheme.scheme = PointScheme::kStaggered;
  return spec;
}

double end_tension(const Model& model, int line_id, bool end_b) {
  const LineResult& line = model.lines()[model.line_index(line_id)];
  return line.end_force.segment<3>(end_b ? 3 : 0).norm();
}

TEST(LineFailureStaggered, ThreeLineBuoyLosingALineDriftsToTheTwoLineEquilibrium) {
  ModelSpec reference_spec = buoy_spec(true);
  reference_spec.points[3].position = {-30.0, 0.0, -35.0};
  Model reference(reference_spec);
  reference.solve_statics();
  const Eigen::Vector3d expected = reference.points()[3].motion.position;

  ModelSpec spec = buoy_spec();
  spec.failures.push_back({1, 4, {1}, 50.0, 0.0, 0});
  Model model(spec);
  model.solve_statics();
  model.start_dynamics();
  const Eigen::Vector3d intact = model.points()[3].motion.position;
  const double intact_tension = end_tension(model, 1, false);
  const double dt = 0.1, t_end = 300.0, window = 42.0;  // about two swing periods
  double before = 0.0, late_swing = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int samples = 0;
  while (model.time() < t_end - 0.5 * dt) {
    model.advance(dt);
    const Eigen::Vector3d x = model.points()[3].motion.position;
    if (model.time() < 50.0 - 0.5 * dt) before = std::max(before, (x - intact).norm());
    if (model.time() > t_end - window) {
      mean += x;
      ++samples;
      late_swing = std::max(late_swing, (x - expected).norm());
    }
  }
  mean /= samples;
  ASSERT_EQ(model.failure_events().size(), 1u);
  EXPECT_NEAR(model.failure_events().front().time, 50.0, 1e-9);
  const double error = (mean - expected).norm(), shift = (expected - intact).norm();
  const double free_end_tension = end_tension(model, 1, false);
  const Eigen::Vector3d free_end = model.points()[4].motion.position;
  const double buoyancy = (1025.0 * 20.0 - 5000.0) * kG;
  std::printf("staggered failure: two-line statics at (%.3f %.3f %.3f), shift %.3f m; mean over the last %.0f s "
              "%.2e m from it (%.2e of the shift), swing there %.3e m; drift before the failure %.2e m; free end "
              "z = %.3f m, tension %.3e N (%.2e of %.3e N); buoy vertical line force %.6e N against net buoyancy "
              "%.6e N\n",
              expected.x(), expected.y(), expected.z(), shift, window, error, error / shift, late_swing, before,
              free_end.z(), free_end_tension, free_end_tension / intact_tension, intact_tension,
              model.points()[3].force.z(), buoyancy);
  EXPECT_LT(before, 1e-6);  // at rest at its three-line balance until the failure
  EXPECT_GT(shift, 20.0);
  EXPECT_LT(error, 1e-4 * shift);
  EXPECT_LT(late_swing, 1e-2 * shift);
  EXPECT_LT(free_end.z(), -kDepth + 0.5);
  EXPECT_LT(free_end_tension, 1e-3 * intact_tension);
  EXPECT_NEAR(model.points()[3].force.z(), -buoyancy, 2e-3 * buoyancy);
}

// A sagging line between two held points, without hydrodynamic loads, released at both ends at
// t = 1 s onto two massless reserve points: only its submerged weight W acts on it. The
// staggered points close the end rows to the first order of the step (their linearised balance
// at the step start), so the momentum balance dP/dt = -W holds to O(dt): halving dt halves the
// worst relative imbalance.
double worst_momentum_imbalance(double dt) {
  ModelSpec spec;
  spec.environment.gravity = kG;
  spec.points.push_back({1, PointKind::kFixed, {0.0, 0.0, -50.0}, 0});
  spec.points.push_back({2, PointKind::kFixed, {80.0, 0.0, -50.0}, 0});
  const line::TensionLineType type = test::line_type(0.08, 30.0, 5e8, 0.0);  // no drag, no added mass
  spec.lines.push_back({1, 1, 2, {{type, 100.0, 20}}, false, false, 0});
  spec.failures.push_back({1, 1, {1}, 1.0, 0.0, 0});
  spec.failures.push_back({2, 2, {1}, 1.0, 0.0, 0});
  spec.point_scheme.scheme = PointScheme::kStaggered;
  Model model(spec);
  model.solve_statics();
  model.start_dynamics();
  const line::TensionLine& line = *model.lines()[0].line;
  std::vector<double> node_mass(line.node_count(), 0.0);
  double weight = 0.0;
  for (int e = 0; e < line.element_count(); ++e) {
    const double length = line.elements()[e].params.unstretched_length;
    node_mass[e] += 0.5 * line.elements()[e].params.mass_per_length * length;
    node_mass[e + 1] += 0.5 * line.elements()[e].params.mass_per_length * length;
    weight += line.elements()[e].submerged_weight * length;
  }
  const auto momentum = [&] {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int i = 0; i < line.node_count(); ++i) p += node_mass[i] * model.lines()[0].state->v.segment<3>(3 * i);
    return p;
  };
  while (model.time() < 1.5 - 0.5 * dt) model.advance(dt);
  EXPECT_EQ(model.failure_events().size(), 2u);
  Eigen::Vector3d p = momentum();
  double worst = 0.0;
  while (model.time() < 3.5 - 0.5 * dt) {
    model.advance(dt);
    const Eigen::Vector3d next = momentum();
    worst = std::max(worst, ((next - p) / dt - Eigen::Vector3d(0.0, 0.0, -weight)).norm() / weight);
    p = next;
  }
  EXPECT_LT(model.points()[2].motion.position.z(), -51.0);  // it falls
  return worst;
}

TEST(LineFailureStaggered, ALineReleasedAtBothEndsFallsUnderItsSubmergedWeightToFirstOrder) {
  const double coarse = worst_momentum_imbalance(0.02), fine = worst_momentum_imbalance(0.01);
  std::printf("staggered released line: worst |dP/dt + W| / W over 2 s of fall %.3e (dt 0.02 s), %.3e "
              "(dt 0.01 s); observed order %.3f\n",
              coarse, fine, std::log2(coarse / fine));
  EXPECT_LT(coarse, 0.05);
  EXPECT_GT(std::log2(coarse / fine), 0.7);
}

// save_state at t = 3 s (before the failure at 5 s) and at 7 s (after): restored into a fresh
// model of the same spec, the staggered march continues to 10 s with the very same bytes.
TEST(LineFailureStaggered, CheckpointBeforeAndAfterTheFailureContinuesBitIdentically) {
  ModelSpec spec = buoy_spec();
  spec.failures.push_back({1, 4, {1}, 5.0, 0.0, 0});
  const double dt = 0.1;
  const auto fresh = [&] {
    auto model = std::make_unique<Model>(spec);
    model->solve_statics();
    model->start_dynamics();
    return model;
  };
  const auto march_to = [&](Model& model, double t_end) {
    while (model.time() < t_end - 0.5 * dt) model.advance(dt);
  };
  auto original = fresh();
  march_to(*original, 3.0);
  const std::vector<std::uint8_t> before = save_state(*original);
  march_to(*original, 7.0);
  const std::vector<std::uint8_t> after = save_state(*original);
  march_to(*original, 10.0);
  const std::vector<std::uint8_t> final_state = save_state(*original);
  ASSERT_EQ(original->failure_events().size(), 1u);
  for (const auto* record : {&before, &after}) {
    auto restored = fresh();
    restore_state(*restored, *record);
    march_to(*restored, 10.0);
    EXPECT_EQ(save_state(*restored), final_state) << "restored from t = " << (record == &before ? 3 : 7) << " s";
  }
  // The uninterrupted march is not a trivial fixed point: the buoy moved after the failure.
  EXPECT_GT((original->points()[3].motion.position - fresh()->points()[3].motion.position).norm(), 1e-3);
}

}  // namespace
}  // namespace cabledyn::model
