// One coupling step of the OC3-like example through the C ABI: CableDyn_Step with the
// prescribed surge at t + dt, then CableDyn_CalcOutput (time per call pair). Not a test.
// Also the checkpoint and restore of that model, which a correcting host adds to each step.
#include <cmath>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "cabledyn/CableDyn_CAPI.h"

namespace {

void* oc3_handle() {
  void* handle = nullptr;
  int status = -1;
  CableDyn_Create(&handle, &status);
  const std::string deck = CABLEDYN_OC3_HOST_DECK;
  CableDyn_InitDeck(handle, deck.c_str(), static_cast<int>(deck.size()), &status);
  return status == CD_C_OK ? handle : nullptr;
}

void BM_CapiCouplingStepOc3(benchmark::State& state) {
  void* handle = oc3_handle();
  if (handle == nullptr) {
    state.SkipWithError("InitDeck failed");
    return;
  }
  int status = -1;
  const int n = CableDyn_NCoupledDOF(handle, &status);
  std::vector<double> q0(n), q(n), v(n), a(n), loads(n);
  CableDyn_GetCoupledMotion(handle, q0.data(), v.data(), a.data(), n, &status);
  q = q0;
  const double dt = 0.1, w = 2.0 * std::acos(-1.0) / 12.0, amplitude = 1.0;
  long k = 0;
  for (auto _ : state) {
    const double t = (++k) * dt;
    for (int block : {1, 3, 5}) {  // a steady 1 m surge of the three fairleads
      q[3 * block] = q0[3 * block] + amplitude * std::sin(w * t);
      v[3 * block] = amplitude * w * std::cos(w * t);
      a[3 * block] = -amplitude * w * w * std::sin(w * t);
    }
    bool converged = false, stalled = false;
    int iterations = 0;
    CableDyn_Step(handle, dt, q.data(), v.data(), a.data(), n, &converged, &stalled, &iterations, &status);
    CableDyn_CalcOutput(handle, loads.data(), n, &status);
    benchmark::DoNotOptimize(loads.data());
  }
  CableDyn_Close(&handle, &status);
}
BENCHMARK(BM_CapiCouplingStepOc3)->Unit(benchmark::kMicrosecond);

void BM_CapiCheckpointRestoreOc3(benchmark::State& state) {
  void* handle = oc3_handle();
  if (handle == nullptr) {
    state.SkipWithError("InitDeck failed");
    return;
  }
  int status = -1;
  int64_t size = 0;
  CableDyn_CheckpointSize(handle, &size, &status);
  std::vector<unsigned char> record(static_cast<std::size_t>(size));
  for (auto _ : state) {
    CableDyn_Checkpoint(handle, record.data(), size, &status);
    CableDyn_Restore(handle, record.data(), size, &status);
  }
  state.SetBytesProcessed(state.iterations() * size);
  CableDyn_Close(&handle, &status);
}
BENCHMARK(BM_CapiCheckpointRestoreOc3)->Unit(benchmark::kMicrosecond);

}  // namespace
