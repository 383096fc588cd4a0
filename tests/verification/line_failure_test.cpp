// Verification: line failure (spec "Attached objects and line ends", "Line failure";
// docs/line_failure.md). A subsurface buoy held by three taut lines at 120 deg loses line 1 at
// t = 50 s and drifts to the two-line equilibrium that the static force balance of the same
// model without line 1 finds (an independent path: the statics' Newton on the point against the
// dynamic march); the failed line sinks onto the seabed with a slack free end. A tension trigger
// fires on the first committed step at or above FailTen. A line released at both ends falls
// with the momentum balance of its submerged weight, and a checkpoint taken before or after the
// failure continues bit-identically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <span>
#include <numbers>
#include <vector>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/dynamics/line_state_io.hpp"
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
  return spec;
}

double end_tension(const Model& model, int line_id, bool end_b) {
  const LineResult& line = model.lines()[model.line_index(line_id)];
  return line.end_force.segment<3>(end_b ? 3 : 0).norm();
}

TEST(LineFailure, ThreeLineBuoyLosingALineDriftsToTheTwoLineEquilibrium) {
  // The reference: the two-line deck's static force balance.
  ModelSpec reference_spec = buoy_spec(true);
  reference_spec.points[3].position = {-30.0, 0.0, -35.0};
  Model reference(reference_spec);
  reference.solve_statics();
  const Eigen::Vector3d expected = reference.points()[3].motion.position;

  ModelSpec spec = buoy_spec();
  spec.failures.push_back({1, 4, {1}, 50.0, 0.0, 0});
  Model model(spec);
  ASSERT_EQ(model.points().size(), 5u);
  EXPECT_EQ(model.points()[4].id, 5);  // reserve point: largest point id + row number
  model.solve_statics();
  model.start_dynamics();
  const Eigen::Vector3d intact = model.points()[3].motion.position;
  const double intact_tension = end_tension(model, 1, false);
  const double dt = 0.1, t_end = 300.0, window = 42.0;  // about two swing periods
  double travel = 0.0, before = 0.0, late_swing = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int samples = 0;
  while (model.time() < t_end - 0.5 * dt) {
    model.advance(dt);
    const Eigen::Vector3d x = model.points()[3].motion.position;
    if (model.time() < 50.0 - 0.5 * dt) {
      before = std::max(before, (x - intact).norm());
      EXPECT_TRUE(model.failure_events().empty()) << "fired early at t = " << model.time();
    }
    travel = std::max(travel, (x - intact).norm());
    if (model.time() > t_end - window) {
      mean += x;
      ++samples;
      late_swing = std::max(late_swing, (x - expected).norm());
    }
  }
  mean /= samples;
  ASSERT_EQ(model.failure_events().size(), 1u);
  const FailureEvent& event = model.failure_events().front();
  EXPECT_NEAR(event.time, 50.0, 1e-9);
  EXPECT_FALSE(event.by_tension);
  EXPECT_EQ(event.reserve_point, 5);
  ASSERT_EQ(event.ends.size(), 1u);
  EXPECT_EQ(event.ends[0].line, 1);
  EXPECT_FALSE(event.ends[0].end_b);
  EXPECT_NEAR(event.ends[0].tension, intact_tension, 1e-6 * intact_tension);  // held at rest until then

  // The swing decays under quadratic drag (amplitude ~ 1/t); over the last two periods the
  // buoy oscillates about the statics' point, so their mean is compared with it.
  const Eigen::Vector3d settled = mean;
  const double error = (settled - expected).norm();
  const double shift = (expected - intact).norm();
  const double free_end_tension = end_tension(model, 1, false);
  const Eigen::Vector3d free_end = model.points()[4].motion.position;
  std::printf("failure: buoy intact at (%.3f %.3f %.3f), two-line statics at (%.3f %.3f %.3f), shift %.3f m;\n"
              "  mean over the last %.0f s (%.3f %.3f %.3f): error %.2e m (%.2e of the shift), swing there %.3f m,\n"
              "  largest excursion %.3f m,"
              "  drift before the failure %.2e m; line 1 free end at z = %.3f m, end tension %.3e N "
              "(%.2e of its intact %.3e N); buoy force %.2e N\n",
              intact.x(), intact.y(), intact.z(), expected.x(), expected.y(), expected.z(), shift, window, settled.x(),
              settled.y(), settled.z(), error, error / shift, late_swing, travel, before, free_end.z(),
              free_end_tension,
              free_end_tension / intact_tension, intact_tension, model.points()[3].force.norm());
  EXPECT_LT(before, 1e-6);  // at rest at its three-line balance until the failure
  EXPECT_GT(shift, 20.0);
  EXPECT_LT(error, 1e-4 * shift);
  EXPECT_LT(late_swing, 1e-2 * shift);
  // The failed line lies on the seabed from its anchor, its free end slack.
  EXPECT_LT(free_end.z(), -kDepth + 0.5);
  EXPECT_LT(free_end_tension, 1e-3 * intact_tension);
  // The buoy now holds only lines 2 and 3: its line force balances its net buoyancy.
  const double buoyancy = (1025.0 * 20.0 - 5000.0) * kG;
  EXPECT_NEAR(model.points()[3].force.z(), -buoyancy, 2e-3 * buoyancy);
}

TEST(LineFailure, TensionTriggerFiresOnTheFirstStepAtOrAboveFailTen) {
  // Anchor 1 becomes a moving (Coupled) point that walks 8 m outward over 40 s (a C2 ramp),
  // raising line 1's tension until it reaches FailTen.
  ModelSpec probe_spec = buoy_spec();
  probe_spec.points[0].kind = PointKind::kCoupled;
  const double dt = 0.1, walk = 8.0, ramp = 40.0;
  for (int k = 0; k <= 600; ++k) {
    const double t = dt * k, s = std::min(t / ramp, 1.0);
    MotionSample sample;
    sample.time = t;
    sample.point = 1;
    // x = R + walk (10 s^3 - 15 s^4 + 6 s^5): rest to rest, zero acceleration at both ends.
    const double p = 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s;
    const double dp = (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / ramp;
    const double ddp = (60 * s - 180 * s * s + 120 * s * s * s) / (ramp * ramp);
    sample.motion.position = {kRadius + walk * p, 0.0, -kDepth};
    sample.motion.velocity = {t < ramp ? walk * dp : 0.0, 0.0, 0.0};
    sample.motion.acceleration = {t < ramp ? walk * ddp : 0.0, 0.0, 0.0};
    probe_spec.motion.push_back(sample);
  }
  // The probe: the same march without the row. Until the row fires the two runs are the same
  // computation, so the row must fire on the first step whose probe tension reaches FailTen.
  std::vector<double> probe_tension;
  {
    Model probe(probe_spec);
    probe.solve_statics();
    probe.start_dynamics();
    probe_tension.push_back(end_tension(probe, 1, false));
    while (probe.time() < 50.0 - 0.5 * dt) {
      probe.advance(dt);
      probe_tension.push_back(end_tension(probe, 1, false));
    }
  }
  const double static_tension = probe_tension.front();
  const double peak = *std::max_element(probe_tension.begin(), probe_tension.end());
  const double fail_tension = 0.5 * (static_tension + peak);
  std::size_t expected_step = 0;
  while (probe_tension[expected_step] < fail_tension) ++expected_step;
  ModelSpec spec = probe_spec;
  spec.failures.push_back({1, 4, {1}, 0.0, fail_tension, 0});
  Model model(spec);
  model.solve_statics();
  model.start_dynamics();
  std::size_t step = 0;
  while (model.failure_events().empty() && step < probe_tension.size() - 1) {
    model.advance(dt);
    ++step;
    if (model.failure_events().empty()) {
      EXPECT_LT(end_tension(model, 1, false), fail_tension);
    }
  }
  ASSERT_EQ(model.failure_events().size(), 1u);
  const FailureEvent& event = model.failure_events().front();
  std::printf("tension trigger: static %.6e N, peak %.6e N, FailTen %.6e N; step %zu (t = %.2f s) at %.6e N, the "
              "step before %.6e N; fired on step %zu at %.6e N\n",
              static_tension, peak, fail_tension, expected_step, static_cast<double>(expected_step) * dt,
              probe_tension[expected_step],
              probe_tension[expected_step - 1], step, event.ends.at(0).tension);
  EXPECT_TRUE(event.by_tension);
  EXPECT_EQ(step, expected_step);
  EXPECT_NEAR(event.time, dt * static_cast<double>(expected_step), 1e-9);
  EXPECT_GE(event.ends.at(0).tension, fail_tension);
  EXPECT_EQ(event.ends.at(0).tension, probe_tension[expected_step]);  // the same committed state
  EXPECT_LT(probe_tension[expected_step - 1], fail_tension);
  EXPECT_GT(peak, 1.05 * static_tension);
  // The row fires once: the march goes on with the line on its reserve point.
  for (int k = 0; k < 50; ++k) model.advance(dt);
  EXPECT_EQ(model.failure_events().size(), 1u);
  EXPECT_LT(end_tension(model, 1, false), 0.05 * fail_tension);
}

// A sagging line between two held points, without hydrodynamic loads, released at both ends at
// t = 1 s: nothing but its submerged weight W acts on it, so its momentum sum(m_i v_i) changes
// by W dt per step once the accelerations have left the held state (generalised-alpha keeps the
// alpha-level balance sum M a = W exactly; the end-of-step accelerations follow geometrically).
TEST(LineFailure, ALineReleasedAtBothEndsFallsUnderItsSubmergedWeight) {
  ModelSpec spec;
  spec.environment.gravity = kG;
  spec.points.push_back({1, PointKind::kFixed, {0.0, 0.0, -50.0}, 0});
  spec.points.push_back({2, PointKind::kFixed, {80.0, 0.0, -50.0}, 0});
  const line::TensionLineType type = test::line_type(0.08, 30.0, 5e8, 0.0);  // no drag, no added mass
  spec.lines.push_back({1, 1, 2, {{type, 100.0, 20}}, false, false, 0});
  spec.failures.push_back({1, 1, {1}, 1.0, 0.0, 0});
  spec.failures.push_back({2, 2, {1}, 1.0, 0.0, 0});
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
  const double dt = 0.02;
  for (int k = 0; k < 50; ++k) model.advance(dt);
  ASSERT_EQ(model.failure_events().size(), 2u);
  EXPECT_EQ(model.failure_events()[0].reserve_point, 3);
  EXPECT_EQ(model.failure_events()[1].reserve_point, 4);
  Eigen::Vector3d p = momentum();
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    model.advance(dt);
    const Eigen::Vector3d next = momentum();
    const Eigen::Vector3d rate = (next - p) / dt;
    if (k >= 10) worst = std::max(worst, (rate - Eigen::Vector3d(0.0, 0.0, -weight)).norm() / weight);
    p = next;
  }
  const double fall = model.points()[2].motion.position.z() + 50.0;
  std::printf("released line: submerged weight %.6e N, worst |dP/dt + W| / W = %.2e over steps 10-100 after "
              "the first 50; end A fell %.3f m; end A force %.3e N\n",
              weight, worst, fall, end_tension(model, 1, false));
  EXPECT_LT(worst, 1e-5);
  EXPECT_LT(fall, -1.0);
}

// save_state at t = 3 s (before the failure at 5 s) and at 7 s (after): restored into a fresh
// model of the same spec, the march continues to 10 s with the very same bytes.
TEST(LineFailure, CheckpointBeforeAndAfterTheFailureContinuesBitIdentically) {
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
  EXPECT_NE(before.size(), after.size());  // the reserve point joined the junction

  for (const auto* record : {&before, &after}) {
    auto restored = fresh();
    restore_state(*restored, *record);
    march_to(*restored, 10.0);
    const std::vector<std::uint8_t> bytes = save_state(*restored);
    EXPECT_EQ(bytes, final_state) << "restored from t = " << (record == &before ? 3 : 7) << " s";
    ASSERT_EQ(restored->failure_events().size(), 1u);
    EXPECT_EQ(restored->failure_events()[0].time, original->failure_events()[0].time);
    EXPECT_EQ(restored->failure_events()[0].ends.at(0).tension, original->failure_events()[0].ends.at(0).tension);
  }
  // A record of the fired state restored into a model that has not fired, then one from
  // before the failure into a model that has: both directions replay the line ends.
  auto back = fresh();
  march_to(*back, 7.0);
  restore_state(*back, before);
  march_to(*back, 10.0);
  EXPECT_EQ(save_state(*back), final_state);
  // A record whose FAILURE part says "fired" over a junction part that does not fit (the
  // checksum made good) is refused after the replay, and the replay is undone.
  std::vector<std::uint8_t> forged = before;
  // (format 5: the host-detachment count after the header, the host EA after the line records)
  std::size_t offset = 40 + 4 + 9 * 8 * original->points().size() + 8 * original->lines().size();
  for (const LineResult& line : original->lines())
    offset += dynamics::line_state_record_size(dynamics::line_state_shape(*line.line));
  forged[offset + 4] = 1;  // row 1: fired by FailTime (its time field stays 0)
  const std::size_t body = forged.size() - 8;
  const std::uint64_t checksum = fnv1a64(std::span<const std::uint8_t>(forged.data(), body));
  for (int k = 0; k < 8; ++k) forged[body + k] = static_cast<std::uint8_t>(checksum >> (8 * k));
  auto untouched = fresh();
  march_to(*untouched, 3.0);
  EXPECT_THROW(restore_state(*untouched, forged), InputError);
  EXPECT_TRUE(untouched->failure_events().empty());
  EXPECT_EQ(untouched->junction_memory().free_points.size(), 1u);
  march_to(*untouched, 10.0);
  EXPECT_EQ(save_state(*untouched), final_state);
}

}  // namespace
}  // namespace cabledyn::model
