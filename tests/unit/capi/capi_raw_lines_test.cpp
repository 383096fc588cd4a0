// Verification: the raw-array lines of CableDyn_InitLine / CableDyn_InitLines through the
// shared library (docs/capi.md "CableDyn_InitLine"). Independent references: a stretched
// straight line's end loads are its tension EA (l/l0 - 1) along the chord; the first transverse
// mode of a taut string of consistent-mass bars has the closed-form discrete frequency
// omega^2 = 6 T (1 - cos theta) / (mu l0 h (2 + cos theta)), theta = pi / N, and the trapezoidal
// rule (rho_inf = 1) the period 2 pi / Omega with tan(Omega dt / 2) = omega dt / 2; the load
// Jacobians are central differences of UpdateStates then CalcOutput; a shared point of two
// collinear lines of equal tension carries no load; checkpoint and restore continue bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "capi_fixture.hpp"

namespace cabledyn::capi_test {
namespace {

// A straight line of n elements from (0,0,0) to (length,0,0), its bars stretched by strain,
// both end nodes prescribed (DOFs 1-3 and the last three).
struct StraightLine {
  int nodes, elements;
  std::vector<double> q0, v0, l0, ea, rho_a;
  std::vector<int> conn, fixed;
};

StraightLine straight_line(int n, double length, double strain, double ea, double mu) {
  StraightLine s{n + 1, n, {}, {}, {}, {}, {}, {}, {}};
  for (int i = 0; i <= n; ++i) {
    s.q0.insert(s.q0.end(), {length * i / n, 0.0, 0.0});
    s.v0.insert(s.v0.end(), {0.0, 0.0, 0.0});
  }
  for (int e = 0; e < n; ++e) {
    s.conn.insert(s.conn.end(), {e + 1, e + 2});
    s.l0.push_back(length / n / (1.0 + strain));
    s.ea.push_back(ea);
    s.rho_a.push_back(mu);
  }
  s.fixed = {1, 2, 3, 3 * n + 1, 3 * n + 2, 3 * n + 3};
  return s;
}

int init_line(void* handle, const StraightLine& s, int tension_only, double rho_inf) {
  int status = -1;
  CableDyn_InitLine(handle, s.nodes, s.elements, s.q0.data(), s.v0.data(), s.conn.data(), s.l0.data(), s.ea.data(),
                    s.rho_a.data(), s.fixed.data(), static_cast<int>(s.fixed.size()), tension_only, rho_inf, &status);
  return status;
}

std::vector<double> loads_of(void* handle, int n) {
  std::vector<double> loads(n, -1.0);
  int status = -1;
  CableDyn_CalcOutput(handle, loads.data(), n, &status);
  EXPECT_EQ(status, CD_C_OK);
  return loads;
}

TEST(CapiRawLines, StretchedLineLoadsAreItsTensionAlongTheChord) {
  HandleGuard h;
  const double strain = 0.01, ea = 1.0e6;
  const StraightLine line = straight_line(10, 10.0, strain, ea, 1.0);
  ASSERT_EQ(init_line(h.get(), line, 1, 0.8), CD_C_OK) << h.last_error();
  int status = -1;
  EXPECT_EQ(CableDyn_NCoupledDOF(h.get(), &status), 6);
  EXPECT_EQ(CableDyn_NPoints(h.get(), &status), 0);
  EXPECT_EQ(CableDyn_NLines(h.get(), &status), 1);
  const std::vector<double> loads = loads_of(h.get(), 6);
  const double tension = ea * strain;
  // The line pulls End A toward B (+x) and End B toward A.
  EXPECT_NEAR(loads[0], tension, 1e-9 * tension);
  EXPECT_NEAR(loads[3], -tension, 1e-9 * tension);
  for (const int k : {1, 2, 4, 5}) EXPECT_NEAR(loads[k], 0.0, 1e-9 * tension);
  // At rest in equilibrium a step changes nothing.
  std::vector<double> q(6), v(6), a(6);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), 6, &status);
  ASSERT_EQ(status, CD_C_OK);
  EXPECT_EQ(q[3], 10.0);
  bool converged = false, stalled = true;
  int iterations = -1;
  CableDyn_Step(h.get(), 0.01, q.data(), v.data(), a.data(), 6, &converged, &stalled, &iterations, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  EXPECT_TRUE(converged);
  EXPECT_FALSE(stalled);
  EXPECT_NEAR(loads_of(h.get(), 6)[0], tension, 1e-9 * tension);
}

TEST(CapiRawLines, CompressedBarCarriesNothingWhenTensionOnly) {
  for (const int tension_only : {1, 0}) {
    HandleGuard h;
    const StraightLine line = straight_line(4, 4.0, -0.002, 2.0e6, 1.0);
    ASSERT_EQ(init_line(h.get(), line, tension_only, 0.8), CD_C_OK) << h.last_error();
    const std::vector<double> loads = loads_of(h.get(), 6);
    const double compression = 2.0e6 * 0.002;
    EXPECT_NEAR(loads[0], tension_only ? 0.0 : -compression, 1e-9 * compression) << "tension_only " << tension_only;
  }
}

TEST(CapiRawLines, TautStringFirstModeHasTheDiscreteClosedFormPeriod) {
  HandleGuard h;
  const int n = 20;
  const double length = 10.0, strain = 0.01, ea = 1.0e6, mu = 1.0, amplitude = 1e-4;
  StraightLine line = straight_line(n, length, strain, ea, mu);
  // Released from rest in the first mode shape (transverse, z).
  for (int i = 0; i <= n; ++i) line.q0[3 * i + 2] = amplitude * std::sin(M_PI * i / n);
  ASSERT_EQ(init_line(h.get(), line, 1, 1.0), CD_C_OK) << h.last_error();
  // rho_A is per unstretched metre: a bar of stretched length h carries mu l0, l0 = h / (1 + strain).
  const double tension = ea * strain, h_el = length / n, l0 = h_el / (1.0 + strain), theta = M_PI / n;
  const double omega = std::sqrt(6.0 * tension * (1.0 - std::cos(theta)) / (mu * l0 * h_el * (2.0 + std::cos(theta))));
  const double dt = 2e-4;
  const double expected = 2.0 * M_PI / ((2.0 / dt) * std::atan(omega * dt / 2.0));
  std::vector<double> q(6), v(6), a(6);
  int status = -1;
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), 6, &status);
  // The midspan node's height from its own queries is not offered on raw handles: read it
  // from the load at End A, whose z part is -T (z_1 - z_0) / h to first order, i.e. it follows
  // the first node's height, which is in phase with the mode.
  std::vector<double> crossings;
  double previous = loads_of(h.get(), 6)[2];
  const int steps = static_cast<int>(2.2 * expected / dt);
  for (int k = 1; k <= steps; ++k) {
    bool converged = false, stalled = false;
    int iterations = 0;
    CableDyn_Step(h.get(), dt, q.data(), v.data(), a.data(), 6, &converged, &stalled, &iterations, &status);
    ASSERT_EQ(status, CD_C_OK) << h.last_error();
    ASSERT_TRUE(converged) << "step " << k << " stalled " << stalled << " iterations " << iterations;
    const double now = loads_of(h.get(), 6)[2];
    if ((previous < 0.0) != (now < 0.0)) crossings.push_back(dt * (k - 1 + previous / (previous - now)));
    previous = now;
  }
  ASSERT_GE(crossings.size(), 4u);
  const double measured = crossings[3] - crossings[1];  // a full period between like crossings
  const double continuum = 2.0 * length / std::sqrt(tension / (mu / (1.0 + strain)));
  std::printf("taut string mode 1 (20 consistent-mass bars, dt %.0e s): period %.9f s, discrete closed form "
              "%.9f s (relative %.1e), continuum %.9f s\n",
              dt, measured, expected, std::abs(measured - expected) / expected, continuum);
  EXPECT_NEAR(measured, expected, 2e-5 * expected);
}

TEST(CapiRawLines, LoadJacobiansAreDifferencesOfUpdateStatesThenCalcOutput) {
  HandleGuard h;
  // A bent three-bar line in a plane, stretched, moving: nonzero interior accelerations.
  const std::vector<double> q0{0, 0, 0, 1.0, 0.3, 0.1, 2.1, -0.2, 0.0, 3.0, 0.0, 0.2};
  const std::vector<double> v0{0, 0, 0, 0.1, -0.2, 0.3, -0.1, 0.0, 0.2, 0, 0, 0};
  const std::vector<int> conn{1, 2, 2, 3, 3, 4}, fixed{1, 2, 3, 10, 11, 12};
  const std::vector<double> l0{1.0, 1.1, 0.9}, ea{1e5, 2e5, 1.5e5}, rho{2.0, 3.0, 1.5};
  int status = -1;
  CableDyn_InitLine(h.get(), 4, 3, q0.data(), v0.data(), conn.data(), l0.data(), ea.data(), rho.data(), fixed.data(), 6,
                    1, 0.8, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  const int n = 6;
  std::vector<double> q(n), v(n), a(n);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), n, &status);
  a = {0.5, -0.3, 0.2, -0.1, 0.4, 0.0};
  std::vector<double> loads(n), dq(n * n), dv(n * n), da(n * n), added(n * n);
  CableDyn_CalcOutputDerivatives(h.get(), q.data(), v.data(), a.data(), n, 0.0, loads.data(), dq.data(), dv.data(),
                                 da.data(), added.data(), &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  const auto loads_at = [&](std::vector<double> qq, std::vector<double> aa) {
    int s = -1;
    CableDyn_UpdateStates(h.get(), qq.data(), v.data(), aa.data(), n, &s);
    EXPECT_EQ(s, CD_C_OK);
    return loads_of(h.get(), n);
  };
  double worst_q = 0.0, worst_a = 0.0, scale_q = 0.0, scale_a = 0.0;
  for (int j = 0; j < n; ++j) {
    const double step_q = 1e-6, step_a = 1e-3;
    std::vector<double> qp = q, qm = q, ap = a, am = a;
    qp[j] += step_q;
    qm[j] -= step_q;
    ap[j] += step_a;
    am[j] -= step_a;
    const std::vector<double> lqp = loads_at(qp, a), lqm = loads_at(qm, a), lap = loads_at(q, ap), lam = loads_at(q, am);
    for (int i = 0; i < n; ++i) {
      worst_q = std::max(worst_q, std::abs((lqp[i] - lqm[i]) / (2 * step_q) - dq[i + j * n]));
      worst_a = std::max(worst_a, std::abs((lap[i] - lam[i]) / (2 * step_a) - da[i + j * n]));
      scale_q = std::max(scale_q, std::abs(dq[i + j * n]));
      scale_a = std::max(scale_a, std::abs(da[i + j * n]));
      EXPECT_EQ(dv[i + j * n], 0.0);
      EXPECT_EQ(added[i + j * n], -da[i + j * n]);
    }
  }
  std::printf("raw-line load Jacobians vs central differences: dL/dq %.1e, dL/da %.1e (relative)\n",
              worst_q / scale_q, worst_a / scale_a);
  EXPECT_LT(worst_q, 1e-6 * scale_q);
  EXPECT_LT(worst_a, 1e-8 * scale_a);
}

TEST(CapiRawLines, SharedPointOfTwoCollinearLinesCarriesTheirTensionDifference) {
  HandleGuard h;
  // Two lines 0 -> 5 and 5 -> 10 along x, the shared point (5, 0, 0) system DOFs 4-6.
  const StraightLine first = straight_line(5, 5.0, 0.01, 1e6, 1.0);
  StraightLine second = straight_line(5, 5.0, 0.02, 1e6, 1.0);
  for (int i = 0; i <= 5; ++i) second.q0[3 * i] += 5.0;
  std::vector<double> q0 = first.q0, v0 = first.v0, l0 = first.l0, ea = first.ea, rho = first.rho_a;
  q0.insert(q0.end(), second.q0.begin(), second.q0.end());
  v0.insert(v0.end(), second.v0.begin(), second.v0.end());
  l0.insert(l0.end(), second.l0.begin(), second.l0.end());
  ea.insert(ea.end(), second.ea.begin(), second.ea.end());
  rho.insert(rho.end(), second.rho_a.begin(), second.rho_a.end());
  std::vector<int> conn = first.conn, fixed = first.fixed;
  conn.insert(conn.end(), second.conn.begin(), second.conn.end());
  fixed.insert(fixed.end(), second.fixed.begin(), second.fixed.end());
  const int nodes[2] = {6, 6}, elements[2] = {5, 5}, n_fixed[2] = {6, 6};
  const int map[12] = {1, 2, 3, 4, 5, 6, 4, 5, 6, 7, 8, 9};
  int status = -1;
  CableDyn_InitLines(h.get(), 2, nodes, elements, n_fixed, q0.data(), v0.data(), conn.data(), l0.data(), ea.data(),
                     rho.data(), fixed.data(), map, 12, 1, 0.8, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  EXPECT_EQ(CableDyn_NCoupledDOF(h.get(), &status), 9);
  EXPECT_EQ(CableDyn_NLines(h.get(), &status), 2);
  const std::vector<double> loads = loads_of(h.get(), 9);
  // The first line pulls the shared point back (-1e4 N), the second forward (+2e4 N).
  EXPECT_NEAR(loads[3], 2e4 - 1e4, 1e-6);
  EXPECT_NEAR(loads[0], 1e4, 1e-6);
  EXPECT_NEAR(loads[6], -2e4, 1e-6);
  // Shared DOFs that disagree are refused until an update makes them equal.
  std::vector<double> q(9), v(9), a(9);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), 9, &status);
  EXPECT_EQ(status, CD_C_OK) << h.last_error();
  q0[3 * 6] += 1e-6;  // the second line's first node off the shared point
  CableDyn_InitLines(h.get(), 2, nodes, elements, n_fixed, q0.data(), v0.data(), conn.data(), l0.data(), ea.data(),
                     rho.data(), fixed.data(), map, 12, 1, 0.8, &status);
  ASSERT_EQ(status, CD_C_OK);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), 9, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("coupled DOF 4"), std::string::npos) << h.last_error();
  q = {0, 0, 0, 5, 0, 0, 10.1, 0, 0};
  CableDyn_UpdateStates(h.get(), q.data(), v.data(), a.data(), 9, &status);
  ASSERT_EQ(status, CD_C_OK);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), 9, &status);
  EXPECT_EQ(status, CD_C_OK) << h.last_error();
}

TEST(CapiRawLines, CheckpointRestoreContinuesBitIdenticallyAndRefusesForeignRecords) {
  HandleGuard h;
  StraightLine line = straight_line(8, 8.0, 0.01, 1e6, 1.0);
  for (int i = 0; i <= 8; ++i) line.v0[3 * i + 1] = 0.1 * std::sin(M_PI * i / 8);
  ASSERT_EQ(init_line(h.get(), line, 1, 0.8), CD_C_OK);
  std::vector<double> q(6), v(6), a(6);
  int status = -1;
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), 6, &status);
  const auto run = [&](int steps) {
    for (int k = 0; k < steps; ++k) {
      bool converged = false, stalled = false;
      int iterations = 0;
      q[3] = 8.0 + 0.01 * std::sin(0.3 * k);
      CableDyn_Step(h.get(), 0.005, q.data(), v.data(), a.data(), 6, &converged, &stalled, &iterations, &status);
      EXPECT_EQ(status, CD_C_OK);
    }
    return loads_of(h.get(), 6);
  };
  run(10);
  int64_t size = 0;
  CableDyn_CheckpointSize(h.get(), &size, &status);
  ASSERT_EQ(status, CD_C_OK);
  std::vector<unsigned char> record(static_cast<std::size_t>(size));
  CableDyn_Checkpoint(h.get(), record.data(), size, &status);
  ASSERT_EQ(status, CD_C_OK);
  const std::vector<double> straight_on = run(10);
  CableDyn_Restore(h.get(), record.data(), size, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  const std::vector<double> restored = run(10);
  EXPECT_EQ(std::memcmp(straight_on.data(), restored.data(), 6 * sizeof(double)), 0);
  record[40] ^= 1;  // corrupted
  CableDyn_Restore(h.get(), record.data(), size, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("checksum"), std::string::npos) << h.last_error();
}

TEST(CapiRawLines, DeckOnlyCallsAreRefusedByNameOnARawHandle) {
  HandleGuard h;
  ASSERT_EQ(init_line(h.get(), straight_line(2, 2.0, 0.01, 1e6, 1.0), 1, 0.8), CD_C_OK);
  int status = -1;
  CableDyn_UpdatePointFluidFields(h.get(), nullptr, nullptr, nullptr, 0, 1025.0, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("raw arrays"), std::string::npos) << h.last_error();
  double value = 0.0;
  CableDyn_EvalChannel(h.get(), "FairTen1", 8, &value, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  double out[9];
  CableDyn_GetLineValues(h.get(), 0, CD_C_LINE_POSITION, out, 9, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_EQ(CableDyn_NObjects(h.get(), CD_C_OBJ_LINE, &status), 0);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
}

}  // namespace
}  // namespace cabledyn::capi_test
