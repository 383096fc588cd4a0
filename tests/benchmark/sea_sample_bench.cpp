// Benchmark: sampling a short-crested sea, the cost behind a spread-sea deck
// (chain_torsethaugen_spread.dat: Torsethaugen Hs 5 m, Tp 11 s, s = 4, 9 directions x 100
// components, 50 m of water). One iteration samples the 42 node positions of a 41-element chain
// from the surface to the bed at one time; the counter gives the cost per component and sample.
// The long-crested and 9 x 200 variants show how the cost scales with the component count.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "cabledyn_core/env/airy_wave.hpp"
#include "cabledyn_core/env/sea_state.hpp"
#include "cabledyn_core/env/wave_spectra.hpp"
#include "cabledyn_core/env/wave_synthesis.hpp"

namespace {

using namespace cabledyn;

void SampleSpreadSea(benchmark::State& state) {
  const int directions = static_cast<int>(state.range(0));
  const int components = static_cast<int>(state.range(1));
  env::SpectralTrain train{env::WaveSpectrum::torsethaugen(5.0, 11.0, 9.80665), 30.0 * M_PI / 180.0,
                           directions > 1 ? 4.0 : 0.0, directions, components};
  const std::vector<env::WaveTrain> trains{train};
  const env::SeaState sea(std::make_unique<env::LinearWaveField>(env::synthesise_sea(trains, 1), 50.0, 9.80665),
                          nullptr, env::Ramp(20.0));
  std::vector<Eigen::Vector3d> nodes;
  for (int i = 0; i <= 41; ++i) nodes.emplace_back(400.0 * (1.0 - i / 41.0), 0.0, -50.0 * i / 41.0);
  double t = 30.0, sink = 0.0;
  for (auto _ : state) {
    for (const Eigen::Vector3d& x : nodes) sink += sea.sample(x, t).velocity.x();
    t += 0.01;
    benchmark::DoNotOptimize(sink);
  }
  const double per_iteration = static_cast<double>(nodes.size()) * directions * components;
  state.counters["ns_per_component_sample"] = benchmark::Counter(
      per_iteration * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(SampleSpreadSea)->Args({1, 200})->Args({9, 100})->Args({9, 200});

}  // namespace
