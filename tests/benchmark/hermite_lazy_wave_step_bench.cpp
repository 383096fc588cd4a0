// Benchmark: the Gulf of Mexico 80 m lazy-wave power cable (Lozon et al. 2025, the original's
// lozon_gomex80_power_cable.dat with its sections meshed into about 100 and 400 elements) under
// a 3 m, 12 s heave of its hang-off, z_A(t) = z_0 - 3 (1 - cos(2 pi t / 12)) m, at dt = 0.05 s,
// in still water (drag, added mass). One benchmark iteration is one step; the counters give
// the Newton iterations and tangent factorisations per step and the real-time factor. The
// second argument selects the tangent policy: 0 full Newton with a fresh factor every step,
// 1 the standalone default (the previous step's factor on the constant-acceleration branch),
// 2 that plus modified_newton within the step.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "cabledyn_core/dynamics/hermite_line_stepper.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"
#include "support/gomex80_lazy_wave.hpp"

namespace {

using namespace cabledyn;

void HeaveLazyWave(benchmark::State& bench) {
  const int elements = static_cast<int>(bench.range(0));
  // The deck's 448/320/256 split scaled to the element count.
  const int bare_a = elements * 448 / 1024, buoy = elements * 320 / 1024, bare_b = elements - bare_a - buoy;
  const line::HermiteLine line = test::gomex80_lazy_wave(bare_a, buoy, bare_b);
  const Eigen::Vector3d hang_off = test::kGomex80HangOff, anchor = test::kGomex80Anchor;
  const auto statics = statics::solve_hermite_cable_statics(line, hang_off, anchor);
  const env::StillWater water;
  dynamics::HermiteStepperSettings settings;
  settings.reuse_factor_across_steps = bench.range(1) >= 1;
  settings.modified_newton = bench.range(1) >= 2;
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(0.4), settings, &water);
  dynamics::HermiteLineState state;
  state.q = statics.q;
  state.v.setZero(line.dof_count());
  const double dt = 0.05, omega = 2.0 * std::numbers::pi / 12.0, amplitude = 3.0;
  auto ends_at = [&](double t) {
    dynamics::EndMotions ends;
    ends.a.position = hang_off - Eigen::Vector3d(0, 0, amplitude * (1.0 - std::cos(omega * t)));
    ends.a.velocity = Eigen::Vector3d(0, 0, -amplitude * omega * std::sin(omega * t));
    ends.a.acceleration = Eigen::Vector3d(0, 0, -amplitude * omega * omega * std::cos(omega * t));
    ends.b.position = anchor;
    return ends;
  };
  stepper.initialize(state, ends_at(0.0), 0.0);
  double t = 0.0;
  long iterations = 0, steps = 0;
  const long factorisations_before = stepper.factorisations();
  for (auto _ : bench) {
    const auto report = stepper.advance(state, t, dt, ends_at(t), ends_at(t + dt));
    if (!report.converged) {
      bench.SkipWithError("a step did not converge");
      break;
    }
    iterations += report.iterations;
    ++steps;
    t += dt;
  }
  bench.counters["elements"] = line.element_count();
  bench.counters["newton_per_step"] = static_cast<double>(iterations) / static_cast<double>(std::max(steps, 1L));
  bench.counters["factorisations_per_step"] =
      static_cast<double>(stepper.factorisations() - factorisations_before) / static_cast<double>(std::max(steps, 1L));
  bench.counters["simulated_s"] = t;
  bench.counters["subdivided_intervals"] = static_cast<double>(stepper.subdivided_intervals());
  bench.counters["realtime_factor"] = benchmark::Counter(t, benchmark::Counter::kIsRate);
}

// 480 steps = 24 s, two heave periods.
BENCHMARK(HeaveLazyWave)
    ->ArgsProduct({{100, 400}, {0, 1, 2}})
    ->ArgNames({"elements", "policy"})
    ->Iterations(480)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
