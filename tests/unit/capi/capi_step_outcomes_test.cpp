// The step outcomes of CableDyn_Step: a soft non-convergence (the deck allows one Newton
// iteration at an unreachable tolerance) returns CD_C_OK with converged false and HAS advanced
// the model; the flags are written on every call.
#include <cmath>
#include <fstream>
#include <iterator>

#include "capi_fixture.hpp"

namespace cabledyn::capi_test {
namespace {

std::string deck_with_one_newton_iteration() {
  std::ifstream in(kOc3HostDeck);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string options = "--------------------- OPTIONS ------------------------------------------\n";
  text.insert(text.find(options) + options.size(), "dynamic_solver 1e-15 1e-30 1 0\n");
  const std::string path = testing::TempDir() + "capi_one_iteration.dat";
  std::ofstream(path) << text;
  return path;
}

TEST(CapiStepOutcomes, SoftNonConvergenceReturnsOkAndAdvancesTheModel) {
  HandleGuard h;
  init_deck(h.get(), deck_with_one_newton_iteration());
  Oc3Host host(h.get());
  std::vector<double> before(18), after(18);
  int status = -1;
  CableDyn_CalcOutput(h.get(), before.data(), 18, &status);
  for (int block : {1, 3, 5}) host.q[3 * block] += 0.5;  // a 0.5 m jump in one step
  bool converged = true, stalled = true;
  int iterations = 0;
  CableDyn_Step(h.get(), 0.1, host.q.data(), host.v.data(), host.a.data(), 18, &converged, &stalled, &iterations, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  EXPECT_FALSE(converged);
  EXPECT_FALSE(stalled);
  EXPECT_GE(iterations, 1);
  // Advanced: the coupled motion is the one given, the loads are finite and have changed.
  std::vector<double> q(18), v(18), a(18);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), 18, &status);
  EXPECT_EQ(q, host.q);
  CableDyn_CalcOutput(h.get(), after.data(), 18, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  for (double value : after) EXPECT_TRUE(std::isfinite(value));
  EXPECT_NE(after[3], before[3]);
}

TEST(CapiStepOutcomes, AConvergedStepReportsItsIterations) {
  HandleGuard h;
  init_deck(h.get(), kOc3HostDeck);
  Oc3Host host(h.get());
  host.at(0.1);
  bool converged = false, stalled = true;
  int iterations = 0, status = -1;
  CableDyn_Step(h.get(), 0.1, host.q.data(), host.v.data(), host.a.data(), 18, &converged, &stalled, &iterations, &status);
  ASSERT_EQ(status, CD_C_OK);
  EXPECT_TRUE(converged);
  EXPECT_FALSE(stalled);
  EXPECT_GE(iterations, 1);
  EXPECT_LE(iterations, 30);
}

}  // namespace
}  // namespace cabledyn::capi_test
