// Verification: the analytic coupled-load Jacobians of CableDyn_CalcOutputDerivatives against
// central finite differences of our own loads (UpdateStates at the perturbed motion, then
// CalcOutput), at a moving operating point of the OC3-like example with the anchors pressed
// 5 cm into the seabed and sinking, so drag, added mass, inertia and contact all contribute.
#include <algorithm>
#include <cmath>

#include "capi_fixture.hpp"

namespace cabledyn::capi_test {
namespace {

struct Jacobians {
  std::vector<double> loads, dq, dv, da, added;
};

Jacobians analytic(void* h, const Oc3Host& op) {
  const int n = op.n();
  Jacobians j{std::vector<double>(n), std::vector<double>(n * n), std::vector<double>(n * n),
              std::vector<double>(n * n), std::vector<double>(n * n)};
  int status = -1;
  CableDyn_CalcOutputDerivatives(h, op.q.data(), op.v.data(), op.a.data(), n, 0.0, j.loads.data(), j.dq.data(),
                                 j.dv.data(), j.da.data(), j.added.data(), &status);
  EXPECT_EQ(status, CD_C_OK);
  return j;
}

std::vector<double> loads_at(void* h, const std::vector<double>& q, const std::vector<double>& v,
                             const std::vector<double>& a) {
  const int n = static_cast<int>(q.size());
  int status = -1;
  CableDyn_UpdateStates(h, q.data(), v.data(), a.data(), n, &status);
  EXPECT_EQ(status, CD_C_OK);
  std::vector<double> loads(n);
  CableDyn_CalcOutput(h, loads.data(), n, &status);
  EXPECT_EQ(status, CD_C_OK);
  return loads;
}

// Largest |J - J_fd| over the matrix relative to its largest entry, with J_fd column j the
// central difference of the loads for a step h in variable `which` (0 q, 1 v, 2 a).
double fd_mismatch(void* h, const Oc3Host& op, const std::vector<double>& jacobian, int which, double step) {
  const int n = op.n();
  double scale = 0.0, worst = 0.0;
  int worst_row = -1, worst_col = -1;
  for (double value : jacobian) scale = std::max(scale, std::abs(value));
  for (int col = 0; col < n; ++col) {
    std::vector<double> x[3] = {op.q, op.v, op.a};
    x[which][col] += step;
    const std::vector<double> plus = loads_at(h, x[0], x[1], x[2]);
    x[which][col] -= 2.0 * step;
    const std::vector<double> minus = loads_at(h, x[0], x[1], x[2]);
    for (int row = 0; row < n; ++row) {
      const double fd = (plus[row] - minus[row]) / (2.0 * step);
      const double error = std::abs(fd - jacobian[row + col * n]);  // column-major
      if (error > worst) {
        worst = error;
        worst_row = row;
        worst_col = col;
      }
    }
  }
  std::printf("  variable %d: worst entry (%d, %d) of %d, |J| max %.3e\n", which, worst_row, worst_col, n, scale);
  return worst / scale;
}

TEST(CapiDerivatives, AnalyticJacobiansMatchCentralDifferencesOfTheLoads) {
  HandleGuard h;
  init_deck(h.get(), kOc3HostDeck);
  Oc3Host op(h.get());
  std::vector<double> loads;
  run_oc3(h.get(), op, 1, 40, 0.1, loads);  // 4 s into the ramp: the fairleads move
  // Anchors 5 cm into the bed and moving into it at 1 cm/s: the seabed damper is one-sided,
  // so at a resting node its derivative has a kink that no difference quotient can match.
  for (int block : {0, 2, 4}) {
    op.q[3 * block + 2] -= 0.05;
    op.v[3 * block + 2] = -0.01;
  }
  const Jacobians j = analytic(h.get(), op);
  // The operating point is now the state: its loads are those CalcOutput gives.
  EXPECT_EQ(loads_at(h.get(), op.q, op.v, op.a), j.loads);
  for (std::size_t k = 0; k < j.da.size(); ++k) ASSERT_EQ(j.added[k], -j.da[k]);

  // Steps: 1e-4 m, 1e-4 m/s, 1e-3 m/s^2; the truncation error of the central difference is
  // O(h^2) of loads whose scales are EA/L ~ 2e7 N/m, so 1e-6 of the largest entry is ample
  // while an error in one element block (>= 1e-3) cannot hide.
  const double dq = fd_mismatch(h.get(), op, j.dq, 0, 1e-4);
  const double dv = fd_mismatch(h.get(), op, j.dv, 1, 1e-4);
  const double da = fd_mismatch(h.get(), op, j.da, 2, 1e-3);
  std::printf("Jacobian vs central differences (relative to the largest entry): dq %.2e, dv %.2e, da %.2e\n", dq, dv, da);
  EXPECT_LT(dq, 1e-6);
  EXPECT_LT(dv, 1e-6);
  EXPECT_LT(da, 1e-6);
  // Physical sanity: the added mass at a fairlead's x is positive (line mass moves with it).
  EXPECT_GT(j.added[3 + 3 * op.n()], 0.0);
}

}  // namespace
}  // namespace cabledyn::capi_test
