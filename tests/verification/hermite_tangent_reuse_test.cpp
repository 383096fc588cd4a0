// The Hermite stepper's tangent policies give the same response: full Newton with a fresh
// factor at every iterate, the standalone default that starts a constant-acceleration step on
// the previous step's factor (quarter-contraction rule, at most three iterations, 0.3 of the
// tolerance), and modified_newton within the step. A reused factor converges linearly but to
// the same tolerance, so the fairlead tensions of a heaved lazy wave agree to a small multiple
// of the Newton tolerance, while the reuse halves the factorisations. spec: "Time integration".
#include <cmath>
#include <cstdio>
#include <string>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn_core/dynamics/hermite_line_stepper.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"
#include "support/gomex80_lazy_wave.hpp"

namespace cabledyn {
namespace {

struct HeaveRun {
  std::vector<double> fairlead_tension;
  double factorisations_per_step{0.0}, iterations_per_step{0.0};
};

HeaveRun heave(bool reuse, bool modified) {
  const line::HermiteLine line = test::gomex80_lazy_wave(28, 20, 16);
  const Eigen::Vector3d hang_off = test::kGomex80HangOff, anchor = test::kGomex80Anchor;
  const auto statics = statics::solve_hermite_cable_statics(line, hang_off, anchor);
  const env::StillWater water;
  dynamics::HermiteStepperSettings settings;
  settings.reuse_factor_across_steps = reuse;
  settings.modified_newton = modified;
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(0.4), settings, &water);
  dynamics::HermiteLineState state;
  state.q = statics.q;
  state.v.setZero(line.dof_count());
  const double dt = 0.05, omega = 2.0 * std::numbers::pi / 12.0, amplitude = 3.0;
  auto ends_at = [&](double t) {  // a 3 m heave ramped in over its first period
    const double ramp = std::min(t / 12.0, 1.0), s = ramp * ramp * ramp * (10 - 15 * ramp + 6 * ramp * ramp);
    dynamics::EndMotions ends;
    ends.a.position = hang_off - Eigen::Vector3d(0, 0, s * amplitude * std::sin(omega * t));
    ends.b.position = anchor;
    return ends;
  };
  stepper.initialize(state, ends_at(0.0), 0.0);
  HeaveRun run;
  long iterations = 0;
  const int steps = 300;
  for (int k = 0; k < steps; ++k) {
    const auto report = stepper.advance(state, k * dt, dt, ends_at(k * dt), ends_at((k + 1) * dt));
    EXPECT_TRUE(report.converged) << k;
    iterations += report.iterations;
    run.fairlead_tension.push_back(stepper.end_forces(state).head<3>().norm());
  }
  run.factorisations_per_step = static_cast<double>(stepper.factorisations()) / steps;
  run.iterations_per_step = static_cast<double>(iterations) / steps;
  return run;
}

std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  return text;
}

double largest_relative_gap(const HeaveRun& a, const HeaveRun& b) {
  double gap = 0.0;
  for (std::size_t k = 0; k < a.fairlead_tension.size(); ++k)
    gap = std::max(gap, std::abs(a.fairlead_tension[k] - b.fairlead_tension[k]) / a.fairlead_tension[k]);
  return gap;
}

TEST(HermiteTangentReuse, PoliciesAgreeAndTheReuseSavesFactorisations) {
  const HeaveRun fresh = heave(false, false);
  const HeaveRun reused = heave(true, false);
  const HeaveRun modified = heave(false, true);
  // The relative tolerance is 1e-8 of the force scale; the tensions agree to a few times that.
  EXPECT_LT(largest_relative_gap(fresh, reused), 1e-6);
  EXPECT_LT(largest_relative_gap(fresh, modified), 1e-6);
  // Full Newton factorises at every iterate; the reuse does so about once a step.
  EXPECT_NEAR(fresh.factorisations_per_step, fresh.iterations_per_step, 1e-12);
  EXPECT_LT(reused.factorisations_per_step, 0.7 * fresh.factorisations_per_step);
  EXPECT_LT(modified.factorisations_per_step, modified.iterations_per_step);
  RecordProperty("gap_reused", scientific(largest_relative_gap(fresh, reused)));
  RecordProperty("gap_modified", scientific(largest_relative_gap(fresh, modified)));
  RecordProperty("factorisations_per_step_fresh_reused_modified",
                 std::to_string(fresh.factorisations_per_step) + " " + std::to_string(reused.factorisations_per_step) +
                     " " + std::to_string(modified.factorisations_per_step));
}

}  // namespace
}  // namespace cabledyn
