// Unit: one line of a line system in statics: the previous shape carried onto a new chord, the
// warm re-solve against the cold solve, and the condensed static stiffness K_c against central
// differences of the re-solved end forces (the implicit-function derivative with the interior
// re-solved).
#include <gtest/gtest.h>

#include "cabledyn_core/statics/point_line_resolve.hpp"
#include "support/line_fixtures.hpp"

namespace cabledyn::statics {
namespace {

env::Environment water() { return {}; }

TEST(PointLineResolve, CarriedShapeLandsOnTheNewEndsAndKeepsItsSag) {
  const line::TensionLine line = test::single_section_line(test::line_type(0.1, 50.0, 5e8), 100.0, 10, water());
  const Eigen::Vector3d a(0, 0, 0), b(80, 0, -40);
  const LineEndStatics solved = resolve_line_for_ends(line, nullptr, a, b, nullptr, nullptr);
  const Eigen::Vector3d a2(1, 2, 0.5), b2(82, 3, -41);
  const Eigen::VectorXd carried = carry_onto_chord(solved.q, a2, b2);
  EXPECT_LT((carried.head<3>() - a2).norm(), 1e-12);
  EXPECT_LT((carried.tail<3>() - b2).norm(), 1e-12);
  // The mid node's distance from the chord (the sag) is kept by the rigid turn and the stretch.
  const auto sag = [](const Eigen::VectorXd& q, int node) {
    const Eigen::Vector3d p = q.segment<3>(3 * node), s = q.head<3>(), e = q.tail<3>();
    const Eigen::Vector3d t = (e - s).normalized();
    return ((p - s) - t.dot(p - s) * t).norm();
  };
  EXPECT_NEAR(sag(carried, 5), sag(solved.q, 5), 1e-9);
}

TEST(PointLineResolve, WarmResolveMatchesTheColdSolve) {
  const line::TensionLine line = test::single_section_line(test::line_type(0.1, 50.0, 5e8), 100.0, 12, water());
  const LineEndStatics first = resolve_line_for_ends(line, nullptr, {0, 0, 0}, {80, 0, -40}, nullptr, nullptr);
  const LineEndStatics warm = resolve_line_for_ends(line, &first.q, {2, 1, 0}, {79, -1, -42}, nullptr, nullptr);
  const LineEndStatics cold = resolve_line_for_ends(line, nullptr, {2, 1, 0}, {79, -1, -42}, nullptr, nullptr);
  EXPECT_FALSE(warm.cold);
  EXPECT_TRUE(cold.cold);
  EXPECT_LT((warm.q - cold.q).lpNorm<Eigen::Infinity>(), 1e-7);
  EXPECT_LT((warm.end_force - cold.end_force).lpNorm<Eigen::Infinity>(), 1e-6 * cold.end_force.norm());
}

TEST(PointLineResolve, CondensedStiffnessIsTheDerivativeOfTheReSolvedEndForces) {
  const line::TensionLine line = test::single_section_line(test::line_type(0.1, 50.0, 5e8), 100.0, 12, water());
  const Eigen::Vector3d a(0, 0, 0), b(80, 10, -40);
  const LineEndStatics base = resolve_line_for_ends(line, nullptr, a, b, nullptr, nullptr);
  ASSERT_TRUE(base.stiffness_valid);
  // Steps large against the re-solve tolerance (1e-10 of the nodal load), small against the chord.
  const double h = 1e-2;
  double worst = 0.0;
  for (int c = 0; c < 6; ++c) {
    Eigen::Vector3d ap = a, am = a, bp = b, bm = b;
    (c < 3 ? ap : bp)[c % 3] += h;
    (c < 3 ? am : bm)[c % 3] -= h;
    const Vector6 plus = resolve_line_for_ends(line, &base.q, ap, bp, nullptr, nullptr).end_force;
    const Vector6 minus = resolve_line_for_ends(line, &base.q, am, bm, nullptr, nullptr).end_force;
    const Vector6 difference = -(plus - minus) / (2 * h);
    worst = std::max(worst, (difference - base.stiffness.col(c)).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(worst, 1e-6 * base.stiffness.lpNorm<Eigen::Infinity>()) << worst;
}

}  // namespace
}  // namespace cabledyn::statics
