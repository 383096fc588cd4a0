// The C ABI on the OC3-like example: layout, load sign, and the loads of a prescribed surge
// against the C++ core driven the same way.
#include <algorithm>
#include <cmath>

#include "capi_fixture.hpp"
#include "core_reference.hpp"

namespace cabledyn::capi_test {
namespace {

TEST(CapiOc3, InitDeckGivesOneBlockPerAttachedPointAtItsDeckPosition) {
  HandleGuard h;
  init_deck(h.get(), kOc3HostDeck);
  EXPECT_TRUE(CableDyn_IsInitialized(h.get()));
  int status = -1;
  EXPECT_EQ(CableDyn_NCoupledDOF(h.get(), &status), 18);
  EXPECT_EQ(CableDyn_NPoints(h.get(), &status), 6);
  EXPECT_EQ(CableDyn_NLines(h.get(), &status), 3);
  EXPECT_EQ(CableDyn_NObjects(h.get(), CD_C_OBJ_BODY, &status), 0);
  Oc3Host host(h.get());
  // Point 2 (block 1) is the Vessel fairlead at (-5.2, 0, -70), point 1 the anchor.
  EXPECT_EQ(host.q0[3], -5.2);
  EXPECT_EQ(host.q0[5], -70.0);
  EXPECT_EQ(host.q0[0], -853.87);
  for (double value : host.v) EXPECT_EQ(value, 0.0);
  int id = 0, nodes = 0, subtype = -1;
  CableDyn_GetObjectInfo(h.get(), CD_C_OBJ_LINE, 2, &id, &nodes, &subtype, &status);
  EXPECT_EQ(status, CD_C_OK);
  EXPECT_EQ(id, 3);
  EXPECT_EQ(nodes, 41);
  EXPECT_EQ(subtype, 0);
  CableDyn_GetObjectInfo(h.get(), CD_C_OBJ_POINT, 1, &id, &nodes, &subtype, &status);
  EXPECT_EQ(id, 2);
  EXPECT_EQ(subtype, 2);
}

// Independent fact: a line under tension pulls each end toward the other, and a hanging
// line pulls its fairlead down. Line 1 runs from the fairlead (-5.2, 0, -70) to the anchor
// (-853.87, 0, -320): the load on the host at the fairlead points to -x and down.
TEST(CapiOc3, LoadsAreTheForceOfTheCablesOnTheHost) {
  HandleGuard h;
  init_deck(h.get(), kOc3HostDeck);
  std::vector<double> loads(18);
  int status = -1;
  CableDyn_CalcOutput(h.get(), loads.data(), 18, &status);
  ASSERT_EQ(status, CD_C_OK);
  EXPECT_LT(loads[3], 0.0);   // fairlead of line 1: toward its anchor at -x
  EXPECT_LT(loads[5], 0.0);   // and down
  EXPECT_GT(loads[0], 0.0);   // the anchor is pulled toward the fairlead (+x)
  // The symmetric spread: the three fairlead loads cancel horizontally.
  EXPECT_NEAR(loads[3] + loads[9] + loads[15], 0.0, 1e-6 * std::abs(loads[3]));
  // At rest the load equals the Point2F channel (the line-end force without inertia).
  double fx = 0.0;
  CableDyn_EvalChannel(h.get(), "Point2Fx", 8, &fx, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  EXPECT_NEAR(loads[3], fx, 1e-9 * std::abs(fx));
  double tension = 0.0;
  CableDyn_EvalChannel(h.get(), "FairTen1   ", 64, &tension, &status);  // trailing blanks ignored
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  EXPECT_NEAR(tension, std::hypot(loads[3], loads[4], loads[5]), 1e-9 * tension);
}

TEST(CapiOc3, SurgeLoadsMatchTheCoreDrivenTheSameWay) {
  HandleGuard h;
  init_deck(h.get(), kOc3HostDeck);
  Oc3Host host(h.get());
  CoreReference core(kOc3HostDeck);
  const double dt = 0.1;
  std::vector<double> loads;
  run_oc3(h.get(), host, 1, 150, dt, loads);
  double worst = 0.0;
  for (int k = 1; k <= 150; ++k) {
    const std::vector<double> expected = core.step(k * dt, dt);
    double scale = 0.0;
    for (double value : expected) scale = std::max(scale, std::abs(value));
    for (int i = 0; i < 18; ++i)
      worst = std::max(worst, std::abs(loads[18 * (k - 1) + i] - expected[i]) / scale);
  }
  std::printf("largest relative load difference ABI vs core over 15 s: %.3g\n", worst);
  EXPECT_LE(worst, 1e-12);
  // The surge did move the loads (the comparison is not of two constant vectors).
  EXPECT_GT(std::abs(loads[18 * 149 + 3] - loads[3]), 1e3);
}

}  // namespace
}  // namespace cabledyn::capi_test
