// Verification: FAILURE rows on the staggered scheme (bodyScheme staggered; spec "Line failure":
// the reserve point "is integrated on its line-end loads within the same line step";
// docs/line_failure.md). The three-line buoy of tests/verification/line_failure_test.cpp loses
// line 1 at t = 5 s onto its massless reserve point; checkpoints taken before and after the
// failure, restored into fresh models, continue bit-identically.
#include <gtest/gtest.h>

#include <cmath>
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
  spec.point_scheme = PointScheme::kStaggered;
  return spec;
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
