// MoorDyn face: MoorDyn's node order and its Free points. Node 0 of a line is at the deck's
// AttachA (the anchor of MoorDyn's OC3 deck, which the core stores fairlead first); the
// pendulum deck's Free point, released from its deck position (Init_NoIC), swings with the
// period of a pendulum; its state restores bit-identically through the face and through the
// core ABI (the junction scheme's memory is in the checkpoint).
#include <algorithm>
#include <cstring>

#include "cabledyn/CableDyn_CAPI.h"
#include "moordyn_face_fixture.hpp"

namespace cabledyn::moordyn_test {
namespace {

TEST(MoorDynFacePoints, NodeZeroIsAtTheDecksAttachA) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  init_lines(system.get());
  for (unsigned l = 1; l <= 3; ++l) {
    MoorDynLine line = MoorDyn_GetLine(system.get(), l);
    ASSERT_NE(line, nullptr);
    unsigned n = 0;
    ASSERT_EQ(MoorDyn_GetLineN(line, &n), MOORDYN_SUCCESS);
    EXPECT_EQ(n, 20u);
    // lines.txt: line l runs from anchor point l (AttachA) to fairlead point l + 3 (AttachB).
    double node0[3], nodeN[3], anchor[3], fairlead[3];
    MoorDyn_GetLineNodePos(line, 0, node0);
    MoorDyn_GetLineNodePos(line, n, nodeN);
    MoorDyn_GetPointPos(MoorDyn_GetPoint(system.get(), l), anchor);
    MoorDyn_GetPointPos(MoorDyn_GetPoint(system.get(), l + 3), fairlead);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(node0[c], anchor[c], 1e-9);
      EXPECT_NEAR(nodeN[c], fairlead[c], 1e-9);
    }
    // The fairlead tension is the top segment's, and the largest along a hanging chain.
    double fair = 0.0, largest = 0.0, top[3];
    MoorDyn_GetLineFairTen(line, &fair);
    MoorDyn_GetLineMaxTen(line, &largest);
    MoorDyn_GetLineNodeTen(line, n, top);
    EXPECT_NEAR(fair, std::sqrt(top[0] * top[0] + top[1] * top[1] + top[2] * top[2]), 1e-9 * fair);
    EXPECT_GT(fair, largest * 0.999);
    // The tension vector at the fairlead points from node N-1 toward node N (up the line).
    double below[3];
    MoorDyn_GetLineNodePos(line, n - 1, below);
    EXPECT_GT(top[2] * (nodeN[2] - below[2]), 0.0);
    // MoorDyn's attachment ends: the anchor carries end 0 of line l.
    MoorDynLine attached = nullptr;
    int end = -1;
    ASSERT_EQ(MoorDyn_GetPointAttached(MoorDyn_GetPoint(system.get(), l), 0, &attached, &end), MOORDYN_SUCCESS);
    EXPECT_EQ(attached, line);
    EXPECT_EQ(end, 0);
  }
}

// x of the pendulum's point over time and the times it crosses x = 0 going the same way.
std::vector<double> upward_crossings(MoorDyn system, double duration, double dt) {
  MoorDynPoint point = MoorDyn_GetPoint(system, 2);
  std::vector<double> crossings;
  double t = 0.0, previous[3];
  MoorDyn_GetPointPos(point, previous);
  while (t < duration) {
    double step = dt, pos[3];
    EXPECT_EQ(MoorDyn_Step(system, nullptr, nullptr, nullptr, &t, &step), MOORDYN_SUCCESS);
    MoorDyn_GetPointPos(point, pos);
    if (previous[0] < 0.0 && pos[0] >= 0.0)  // linear interpolation of the crossing time
      crossings.push_back(t - dt * pos[0] / (pos[0] - previous[0]));
    std::copy(pos, pos + 3, previous);
  }
  return crossings;
}

TEST(MoorDynFacePoints, PendulumFreePointSwingsWithThePendulumPeriod) {
  SystemGuard system(kPendulumDeck);
  ASSERT_NE(system.get(), nullptr);
  unsigned n = 1;
  ASSERT_EQ(MoorDyn_NCoupledDOF(system.get(), &n), MOORDYN_SUCCESS);
  EXPECT_EQ(n, 0u);  // a Fixed and a Free point: nothing for the host to drive
  ASSERT_EQ(MoorDyn_Init_NoIC(system.get(), nullptr, nullptr), MOORDYN_SUCCESS);
  double start[3];
  MoorDyn_GetPointPos(MoorDyn_GetPoint(system.get(), 2), start);
  EXPECT_DOUBLE_EQ(start[0], 10.0);  // released from its deck position
  EXPECT_DOUBLE_EQ(start[2], -100.0);
  const std::vector<double> crossings = upward_crossings(system.get(), 60.0, 0.05);
  ASSERT_GE(crossings.size(), 3u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  // The line and its point as a rigid compound pendulum about the pivot: the point mass M at
  // L, the line's dry mass m (Ca = 0) spread uniformly along it, its submerged weight w; L the
  // line stretched under M g. T = 2 pi sqrt((M + m/3) L^2 / ((M g + w/2) L)) (1 + theta0^2/16),
  // the amplitude term to O(theta0^4). The line's flexibility is negligible at this
  // frequency (its first string mode is ~30 times higher), as is the time discretisation
  // (omega dt ~ 0.016), so the period must agree to 1e-3.
  const double g = 9.80665, rho = 1000.0, area = M_PI * 0.1 * 0.1 / 4.0, mu = 11.78097, l0 = 100.5, mass = 1e5;
  const double length = l0 * (1.0 + mass * g / 1e9), theta0 = std::atan2(10.0, 100.0);
  const double m_line = mu * l0, w_line = (mu - rho * area) * g * l0;
  const double expected = 2.0 * M_PI * std::sqrt((mass + m_line / 3.0) * length / (mass * g + 0.5 * w_line)) *
                          (1.0 + theta0 * theta0 / 16.0);
  EXPECT_NEAR(period / expected, 1.0, 1e-3) << "period " << period << " s, expected " << expected << " s";
}

TEST(MoorDynFacePoints, FreePointStateRestoresBitIdenticallyThroughTheFace) {
  SystemGuard system(kPendulumDeck);
  ASSERT_NE(system.get(), nullptr);
  ASSERT_EQ(MoorDyn_Init_NoIC(system.get(), nullptr, nullptr), MOORDYN_SUCCESS);
  upward_crossings(system.get(), 1.0, 0.05);
  std::size_t size = 0;
  MoorDyn_Serialize(system.get(), &size, nullptr);
  std::vector<uint64_t> data(size / 8);
  MoorDyn_Serialize(system.get(), nullptr, data.data());
  const auto trace = [&] {
    std::vector<double> positions;
    double t = 0.0;
    for (int k = 0; k < 30; ++k) {
      double step = 0.05, pos[3];
      EXPECT_EQ(MoorDyn_Step(system.get(), nullptr, nullptr, nullptr, &t, &step), MOORDYN_SUCCESS);
      MoorDyn_GetPointPos(MoorDyn_GetPoint(system.get(), 2), pos);
      positions.insert(positions.end(), pos, pos + 3);
    }
    return positions;
  };
  const std::vector<double> first = trace();
  ASSERT_EQ(MoorDyn_Deserialize(system.get(), data.data()), MOORDYN_SUCCESS);
  const std::vector<double> again = trace();
  EXPECT_EQ(std::memcmp(first.data(), again.data(), first.size() * sizeof(double)), 0);
}

TEST(MoorDynFacePoints, CoreAbiRunsFreePointsAndRestoresThemBitIdentically) {
  void* handle = nullptr;
  int status = -1;
  CableDyn_Create(&handle, &status);
  ASSERT_EQ(status, CD_C_OK);
  CableDyn_InitDeck(handle, kPendulumDeck.c_str(), static_cast<int>(kPendulumDeck.size()), &status);
  ASSERT_EQ(status, CD_C_OK);
  // The Free point is the model's DOF: only the Fixed pivot is a coupled block.
  EXPECT_EQ(CableDyn_NCoupledDOF(handle, &status), 3);
  std::vector<double> q(3), v(3, 0.0), a(3, 0.0), loads(3);
  CableDyn_GetCoupledMotion(handle, q.data(), v.data(), a.data(), 3, &status);
  bool converged = false, stalled = false;
  int iterations = 0;
  for (int k = 0; k < 5; ++k) CableDyn_Step(handle, 0.05, q.data(), v.data(), a.data(), 3, &converged, &stalled, &iterations, &status);
  int64_t bytes = 0;
  CableDyn_CheckpointSize(handle, &bytes, &status);
  std::vector<unsigned char> record(static_cast<std::size_t>(bytes));
  CableDyn_Checkpoint(handle, record.data(), bytes, &status);
  ASSERT_EQ(status, CD_C_OK);
  const auto trace = [&] {
    std::vector<double> out;
    for (int k = 0; k < 20; ++k) {
      CableDyn_Step(handle, 0.05, q.data(), v.data(), a.data(), 3, &converged, &stalled, &iterations, &status);
      EXPECT_EQ(status, CD_C_OK);
      double pos[3], vel[3], force[3];
      CableDyn_GetPointState(handle, 1, pos, vel, force, &status);
      CableDyn_CalcOutput(handle, loads.data(), 3, &status);
      out.insert(out.end(), pos, pos + 3);
      out.insert(out.end(), loads.begin(), loads.end());
    }
    return out;
  };
  const std::vector<double> first = trace();
  CableDyn_Restore(handle, record.data(), bytes, &status);
  ASSERT_EQ(status, CD_C_OK);
  const std::vector<double> again = trace();
  EXPECT_EQ(std::memcmp(first.data(), again.data(), first.size() * sizeof(double)), 0);
  // The line pulls the pivot down with about the hanging point's weight M g (M = 1e5 kg).
  EXPECT_LT(loads[2], -0.9e5 * 9.8);
  CableDyn_Close(&handle, &status);
}

}  // namespace
}  // namespace cabledyn::moordyn_test
