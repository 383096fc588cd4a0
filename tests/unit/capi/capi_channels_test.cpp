// Unit: the deck's OUTPUTS channels through the C ABI (ABI 1.3). The OC3-like deck's six
// channels come back in deck order with OpenFAST's unit labels; at the static state FairTen1
// is the magnitude of the coupled load at line 1's fairlead block (point 2: no end inertia at
// rest), an independent path through CableDyn_CalcOutput; after steps every value equals its
// own CableDyn_EvalChannel (consistency of the two entry points); bad arguments are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "capi_fixture.hpp"

namespace cabledyn::capi_test {
namespace {

TEST(CapiChannels, DeckChannelsComeBackInOrderWithUnitsAndValues) {
  HandleGuard h;
  int status = -1;
  ASSERT_GE(CableDyn_GetAbiMinor(), 3);
  CableDyn_InitDeck(h.get(), kOc3HostDeck.c_str(), static_cast<int>(kOc3HostDeck.size()), &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  const int n = CableDyn_NOutputChannels(h.get(), &status);
  ASSERT_EQ(status, CD_C_OK);
  ASSERT_EQ(n, 6);
  const char* names[6] = {"FairTen1", "FairTen2", "FairTen3", "AnchTen1", "FairIncl1", "Point2Fx"};
  const char* units[6] = {"(N)", "(N)", "(N)", "(N)", "(deg)", "(N)"};
  for (int k = 0; k < n; ++k) {
    char name[32], unit[16];
    CableDyn_GetOutputChannelInfo(h.get(), k, name, sizeof name, unit, sizeof unit, &status);
    ASSERT_EQ(status, CD_C_OK);
    EXPECT_STREQ(name, names[k]);
    EXPECT_STREQ(unit, units[k]);
  }
  std::vector<double> values(n);
  CableDyn_CalcOutputChannels(h.get(), values.data(), n, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  const int dofs = CableDyn_NCoupledDOF(h.get(), &status);
  std::vector<double> loads(dofs);
  CableDyn_CalcOutput(h.get(), loads.data(), dofs, &status);
  // Blocks are the attached points in POINTS order: point 2 is block 1.
  const double fairlead = std::sqrt(loads[3] * loads[3] + loads[4] * loads[4] + loads[5] * loads[5]);
  EXPECT_NEAR(values[0], fairlead, 1e-9 * fairlead);
  EXPECT_NEAR(values[5], loads[3], 1e-9 * fairlead);

  std::vector<double> q(dofs), v(dofs), a(dofs);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), dofs, &status);
  for (int step = 1; step <= 5; ++step) {
    for (int b = 0; b < dofs / 3; ++b) q[3 * b] += (b % 2 == 1) ? 0.05 : 0.0;  // the fairleads surge
    bool converged = false, stalled = false;
    int iterations = 0;
    CableDyn_Step(h.get(), 0.1, q.data(), v.data(), a.data(), dofs, &converged, &stalled, &iterations, &status);
    ASSERT_EQ(status, CD_C_OK) << h.last_error();
  }
  CableDyn_CalcOutputChannels(h.get(), values.data(), n, &status);
  ASSERT_EQ(status, CD_C_OK);
  for (int k = 0; k < n; ++k) {
    double single = 0.0;
    CableDyn_EvalChannel(h.get(), names[k], static_cast<int>(std::string(names[k]).size()), &single, &status);
    EXPECT_EQ(values[k], single) << names[k];
  }
  // Bad arguments.
  CableDyn_CalcOutputChannels(h.get(), values.data(), n - 1, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  CableDyn_GetOutputChannelInfo(h.get(), n, nullptr, 0, nullptr, 0, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("out of range"), std::string::npos) << h.last_error();
  HandleGuard fresh;
  EXPECT_EQ(CableDyn_NOutputChannels(fresh.get(), &status), 0);
  EXPECT_EQ(status, CD_C_NOT_INITIALIZED);
}

}  // namespace
}  // namespace cabledyn::capi_test
