// The core ABI with Free/Connect points (the original's connect_weighted_point example: a 50 t
// Connect point hung between two Fixed points by two chains). The point is the model's own DOF:
// it has no coupled block; its state is in the checkpoint, so restore-and-continue is
// bit-identical; the analytic Jacobians, which hold every line end, refuse such a model.
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "capi_fixture.hpp"

namespace cabledyn::capi_test {
namespace {

const std::string kConnectDeck =
    std::string(CABLEDYN_SOURCE_DIR) + "/../shared/cabledyn_decks/examples/connect_weighted_point.dat";

TEST(CapiFreePoints, ConnectPointRunsAndRestoresBitIdentically) {
  if (!std::ifstream(kConnectDeck).good()) GTEST_SKIP() << "shared deck absent: " << kConnectDeck;
  HandleGuard h;
  int s = -1;
  CableDyn_InitDeck(h.get(), kConnectDeck.c_str(), static_cast<int>(kConnectDeck.size()), &s);
  ASSERT_EQ(s, CD_C_OK) << h.last_error();
  EXPECT_EQ(CableDyn_NPoints(h.get(), &s), 3);
  const int n = CableDyn_NCoupledDOF(h.get(), &s);
  EXPECT_EQ(n, 6);  // the two Fixed points; the Connect point is not the host's
  // Object subtypes by the deck's word (the original's 1 Fixed, 2 Coupled, 3 Free, 4 Connect).
  const auto subtype_of = [&](int index) {
    int id = 0, nodes = 0, subtype = -1;
    CableDyn_GetObjectInfo(h.get(), CD_C_OBJ_POINT, index, &id, &nodes, &subtype, &s);
    EXPECT_EQ(s, CD_C_OK) << h.last_error();
    return subtype;
  };
  EXPECT_EQ(subtype_of(0), 1);
  EXPECT_EQ(subtype_of(1), 4);
  EXPECT_EQ(subtype_of(2), 1);
  std::vector<double> q(n), v(n), a(n), loads(n);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), n, &s);
  // The Connect point hangs at its static balance: on the symmetry plane, below its guess's
  // chord, each Fixed point carrying half of its weight less buoyancy plus its chain's.
  double pos[3], vel[3], force[3];
  CableDyn_GetPointState(h.get(), 1, pos, vel, force, &s);
  ASSERT_EQ(s, CD_C_OK);
  EXPECT_NEAR(pos[0], 0.0, 1e-6);
  CableDyn_CalcOutput(h.get(), loads.data(), n, &s);
  EXPECT_NEAR(loads[2], loads[5], 1e-6 * std::abs(loads[2]));
  bool converged = false, stalled = false;
  int iterations = 0;
  const auto step = [&] {
    CableDyn_Step(h.get(), 0.01, q.data(), v.data(), a.data(), n, &converged, &stalled, &iterations, &s);
    EXPECT_EQ(s, CD_C_OK) << h.last_error();
  };
  for (int k = 0; k < 5; ++k) step();
  int64_t bytes = 0;
  CableDyn_CheckpointSize(h.get(), &bytes, &s);
  std::vector<unsigned char> record(static_cast<std::size_t>(bytes));
  CableDyn_Checkpoint(h.get(), record.data(), bytes, &s);
  ASSERT_EQ(s, CD_C_OK);
  const auto trace = [&] {
    std::vector<double> out;
    for (int k = 0; k < 25; ++k) {  // across a junction end-stiffness refresh (every 20 steps)
      step();
      CableDyn_GetPointState(h.get(), 1, pos, vel, force, &s);
      CableDyn_CalcOutput(h.get(), loads.data(), n, &s);
      out.insert(out.end(), pos, pos + 3);
      out.insert(out.end(), vel, vel + 3);
      out.insert(out.end(), loads.begin(), loads.end());
    }
    return out;
  };
  const std::vector<double> first = trace();
  CableDyn_Restore(h.get(), record.data(), bytes, &s);
  ASSERT_EQ(s, CD_C_OK) << h.last_error();
  const std::vector<double> again = trace();
  EXPECT_EQ(std::memcmp(first.data(), again.data(), first.size() * sizeof(double)), 0);

  std::vector<double> jq(n * n), jv(n * n), ja(n * n), am(n * n);
  CableDyn_CalcOutputDerivatives(h.get(), q.data(), v.data(), a.data(), n, 0.0, loads.data(), jq.data(), jv.data(),
                                 ja.data(), am.data(), &s);
  EXPECT_EQ(s, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("Free/Connect point"), std::string::npos) << h.last_error();
}

}  // namespace
}  // namespace cabledyn::capi_test
