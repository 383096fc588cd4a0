// Separate handles on two threads at once give bit for bit the results of serial runs: no
// state is shared between models (the live-handle registry is the only process-wide object).
#include <cstring>
#include <thread>

#include "capi_fixture.hpp"

namespace cabledyn::capi_test {
namespace {

// Loads of a 3 s surge whose amplitude is scaled by the run index, so runs differ.
std::vector<double> run(int index) {
  HandleGuard h;
  init_deck(h.get(), kOc3HostDeck);
  Oc3Host host(h.get());
  std::vector<double> loads, step_loads(host.q.size());
  for (int k = 1; k <= 30; ++k) {
    host.at(0.1 * k);
    for (int block : {1, 3, 5}) host.q[3 * block] = host.q0[3 * block] + (1.0 + 0.25 * index) * (host.q[3 * block] - host.q0[3 * block]);
    bool converged = false, stalled = false;
    int iterations = 0, status = -1;
    CableDyn_Step(h.get(), 0.1, host.q.data(), host.v.data(), host.a.data(), host.n(), &converged, &stalled,
                  &iterations, &status);
    if (status != CD_C_OK) return {};
    CableDyn_CalcOutput(h.get(), step_loads.data(), host.n(), &status);
    loads.insert(loads.end(), step_loads.begin(), step_loads.end());
  }
  return loads;
}

TEST(CapiThreads, HandlesOnTwoThreadsMatchSerialRunsBitForBit) {
  constexpr int kRuns = 6;
  std::vector<std::vector<double>> serial(kRuns), parallel(kRuns);
  for (int k = 0; k < kRuns; ++k) serial[k] = run(k);
  // Two threads, each running three handles, interleaved with the other thread's.
  std::thread even([&] { for (int k = 0; k < kRuns; k += 2) parallel[k] = run(k); });
  std::thread odd([&] { for (int k = 1; k < kRuns; k += 2) parallel[k] = run(k); });
  even.join();
  odd.join();
  for (int k = 0; k < kRuns; ++k) {
    ASSERT_FALSE(serial[k].empty());
    ASSERT_EQ(serial[k].size(), parallel[k].size());
    EXPECT_EQ(std::memcmp(serial[k].data(), parallel[k].data(), serial[k].size() * sizeof(double)), 0) << "run " << k;
  }
  EXPECT_NE(serial[0], serial[1]);  // the runs are distinct
}

}  // namespace
}  // namespace cabledyn::capi_test
