// The waterline kernel of the cubic-Hermite element (line/hermite_waterline): the roots of the
// centreline height, the buoyancy recovery against the closed form of a fully dry element, and
// its load and tangent against central differences of its own energy and load at states with
// 0, 1, 2 and 3 crossings, for the sharp waterline (the spec's crossing formula) and the
// circular-segment band; and the behaviour near a tangential crossing.
#include "cabledyn_core/line/hermite_waterline.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "support/finite_difference.hpp"

namespace cabledyn::line {
namespace {

constexpr double kL0 = 2.5;
constexpr double kBuoyancy = 1025.0 * 9.80665 * 0.25 * std::numbers::pi * 0.2 * 0.2;  // rho g A, N/m

// The element's vertical DOFs [z1, m1z, z2, m2z] whose centreline height is the cubic p(xi) =
// k (xi - r1)(xi - r2)... given by its power coefficients.
Eigen::Vector4d vertical_dofs(const UnitCubic& p) {
  return {p.value(0.0), p.slope(0.0) / kL0, p.value(1.0), p.slope(1.0) / kL0};
}

Vec12 element_with(const Eigen::Vector4d& z) {
  Vec12 q = Vec12::Zero();
  q << 0.0, 0.0, z[0], 1.0, 0.0, z[1], kL0, 0.3, z[2], 1.0, 0.1, z[3];
  return q;
}

UnitCubic cubic_through_roots(double k, std::initializer_list<double> roots) {
  // k prod (xi - root), up to three roots; fewer roots: multiplied by (xi + 2) and (xi + 3).
  std::vector<double> all(roots);
  while (all.size() < 3) all.push_back(-2.0 - static_cast<double>(all.size()));
  const double a = all[0], b = all[1], c = all[2];
  return {{-k * a * b * c, k * (a * b + b * c + a * c), -k * (a + b + c), k}};
}

WaterlineRecovery recovery_of(const Eigen::Vector4d& z, double band) {
  return hermite_waterline_recovery(hermite_height_above_surface(element_with(z), kL0, {0.0, 0.0, 0.0}), kL0,
                                    kBuoyancy, band);
}

TEST(HermiteWaterline, CubicRootsAreFoundOnceEachIncludingCloseRootsAndEnds) {
  const UnitRoots three = cubic_roots_in_unit(cubic_through_roots(4.0, {0.2, 0.5, 0.85}));
  ASSERT_EQ(three.count, 3);
  EXPECT_NEAR(three.xi[0], 0.2, 1e-15);
  EXPECT_NEAR(three.xi[1], 0.5, 1e-15);
  EXPECT_NEAR(three.xi[2], 0.85, 1e-15);
  // Roots 1e-7 apart (a near-double root) stay two, each to its conditioning: the round-off
  // of the cubic's value (~1e-16) over its slope there (~2.6e-7), ~1e-9.
  const UnitRoots close = cubic_roots_in_unit(cubic_through_roots(1.0, {0.4, 0.4 + 1e-7, 3.0}));
  ASSERT_EQ(close.count, 2);
  EXPECT_NEAR(close.xi[0], 0.4, 1e-9);
  EXPECT_NEAR(close.xi[1], 0.4 + 1e-7, 1e-9);
  EXPECT_LT(close.xi[0], close.xi[1]);
  // A root exactly at an end.
  const UnitRoots end = cubic_roots_in_unit(cubic_through_roots(1.0, {0.0, 0.6}));
  ASSERT_EQ(end.count, 2);
  EXPECT_EQ(end.xi[0], 0.0);
  EXPECT_NEAR(end.xi[1], 0.6, 1e-15);
  EXPECT_EQ(cubic_roots_in_unit(UnitCubic{}).count, 0);  // an element lying along the surface
  EXPECT_EQ(cubic_roots_in_unit(cubic_through_roots(1.0, {})).count, 0);
}

TEST(HermiteWaterline, HeightIsTheCentrelineMinusTheQuadraticSurface) {
  const UnitCubic p = cubic_through_roots(3.0, {0.1, 0.7});
  const Vec12 q = element_with(vertical_dofs(p));
  // A surface eta = 0.3 - 0.2 xi + 0.5 xi^2 sampled at the three Gauss points.
  const double g[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  auto eta = [](double x) { return 0.3 - 0.2 * x + 0.5 * x * x; };
  const UnitCubic h = hermite_height_above_surface(q, kL0, {eta(g[0]), eta(g[1]), eta(g[2])});
  for (double x : {0.0, 0.13, 0.5, 0.77, 1.0}) {
    const double z = hermite_point(q, x, kL0).position.z();
    EXPECT_NEAR(h.value(x), z - eta(x), 1e-14);
    EXPECT_NEAR(z, p.value(x), 1e-14);
  }
}

TEST(HermiteWaterline, FullyDryElementRecoversTheClosedFormShapeIntegrals) {
  // int N ds over the element: [L0/2, L0^2/12, L0/2, -L0^2/12].
  const Eigen::Vector4d expected = kBuoyancy * Eigen::Vector4d(kL0 / 2, kL0 * kL0 / 12, kL0 / 2, -kL0 * kL0 / 12);
  const UnitCubic p = cubic_through_roots(-1.0, {});  // -(xi + 2)(xi + 3)... < 0: flip below
  const UnitCubic above{{1.0 - p.c[0], -p.c[1], -p.c[2], -p.c[3]}};
  for (const double band : {0.0, 0.1}) {
    const WaterlineRecovery dry = recovery_of(vertical_dofs(above), band);
    EXPECT_LE((dry.load - expected).norm(), 1e-13 * expected.norm());
    EXPECT_EQ(dry.crossings, 0);
    EXPECT_NEAR(dry.dry_length, kL0, 1e-14);
    EXPECT_EQ(dry.stiffness.norm(), 0.0);
    // Energy rho g A L0 int h dxi with h the cubic.
    const double mean_height = above.c[0] + above.c[1] / 2 + above.c[2] / 3 + above.c[3] / 4;
    EXPECT_NEAR(dry.energy, kBuoyancy * kL0 * mean_height, 1e-12 * std::abs(dry.energy));
    const WaterlineRecovery wet = recovery_of(-vertical_dofs(above), band);
    EXPECT_EQ(wet.load.norm(), 0.0);
    EXPECT_EQ(wet.energy, 0.0);
  }
}

// Load = dE/dz and stiffness = d load / dz by central differences, 1e-7 relative.
void expect_consistent(const Eigen::Vector4d& z, double band, int crossings, double step = 1e-6) {
  SCOPED_TRACE(::testing::Message() << "band " << band << ", crossings " << crossings);
  const WaterlineRecovery at = recovery_of(z, band);
  EXPECT_EQ(at.crossings, band > 0.0 ? 2 * crossings : crossings);
  const std::function<Eigen::Matrix<double, 1, 1>(const Eigen::Vector4d&)> energy = [&](const Eigen::Vector4d& x) {
    return Eigen::Matrix<double, 1, 1>(recovery_of(x, band).energy);
  };
  const std::function<Eigen::Vector4d(const Eigen::Vector4d&)> load = [&](const Eigen::Vector4d& x) {
    return recovery_of(x, band).load;
  };
  const Eigen::Matrix<double, 1, 4> gradient = test::central_difference<1, 4>(energy, z, 1.0, step);
  const Eigen::Matrix4d jacobian = test::central_difference<4, 4>(load, z, 1.0, step);
  // A wet element has zero load: the floor 1e-3 rho g A (N/m) keeps the ratio defined.
  EXPECT_LE(test::relative_max_error(at.load.transpose(), gradient, 1e-3 * kBuoyancy), 1e-7);
  EXPECT_LE(test::relative_max_error(at.stiffness, jacobian, 1e-3 * kBuoyancy), 1e-7);
  EXPECT_LE((at.stiffness - at.stiffness.transpose()).norm(), 1e-14 * at.stiffness.norm());
}

TEST(HermiteWaterline, LoadAndTangentMatchCentralDifferencesWithZeroToThreeCrossings) {
  std::mt19937 rng(91);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    const double sign = trial % 2 ? 1.0 : -1.0, k = sign * (2.0 + 6.0 * unit(rng));
    // Roots at least 0.15 apart and 0.05 from the ends, so the edges of a 4 mm band are
    // crossed once beside each root.
    const double r1 = 0.05 + 0.2 * unit(rng), r2 = r1 + 0.15 + 0.2 * unit(rng), r3 = r2 + 0.15 + 0.2 * unit(rng);
    const std::vector<std::vector<double>> cases{{}, {r1}, {r1, r2}, {r1, r2, std::min(r3, 0.95)}};
    for (const auto& roots : cases) {
      UnitCubic p;
      switch (roots.size()) {
        case 0: p = cubic_through_roots(k, {-0.5}); break;
        case 1: p = cubic_through_roots(k, {roots[0]}); break;
        case 2: p = cubic_through_roots(k, {roots[0], roots[1]}); break;
        default: p = cubic_through_roots(k * 4.0, {roots[0], roots[1], roots[2]}); break;
      }
      const Eigen::Vector4d z = vertical_dofs(p);
      expect_consistent(z, 0.0, static_cast<int>(roots.size()));
      expect_consistent(z, 0.002, static_cast<int>(roots.size()));
    }
  }
}

TEST(HermiteWaterline, TheBandLawIsSmoothWhereTheElementLiesAlongTheSurface) {
  // A nearly level element inside the band |h| < D/2 everywhere: no crossing, a smooth
  // integrand, central differences to 1e-7.
  const UnitCubic p{{0.01, -0.02, 0.03, -0.015}};
  expect_consistent(vertical_dofs(p), 0.1, 0);
  // Exactly along the surface: half the buoyancy lost, the waterplane stiffness
  // rho g A L0 int D'(0) N N^T = rho g A (2 / (pi r)) M / rho_A-like.
  const WaterlineRecovery level = recovery_of(Eigen::Vector4d::Zero(), 0.1);
  EXPECT_NEAR(level.dry_length, 0.5 * kL0, 1e-14);
  EXPECT_NEAR(level.stiffness(0, 0), kBuoyancy * kL0 * 2.0 / (std::numbers::pi * 0.1) * 13.0 / 35.0,
              1e-12 * level.stiffness(0, 0));
}

TEST(HermiteWaterline, TheSharpTangentGrowsAsTheCrossingsMergeWhileTheBandTangentStaysBounded) {
  // h = (xi - 1/2)^2 - eps: crossings 1/2 -+ sqrt(eps), |z'| = 2 sqrt(eps) at each.
  double previous_sharp = 0.0;
  for (const double eps : {1e-2, 1e-4, 1e-6}) {
    const UnitCubic h{{0.25 - eps, -1.0, 1.0, 0.0}};
    const Eigen::Vector4d z = vertical_dofs(h);
    const WaterlineRecovery sharp = recovery_of(z, 0.0);
    ASSERT_EQ(sharp.crossings, 2);
    // The translational entry: rho g A L0 sum_c H1(xi_c)^2 / |z'(xi_c)|.
    const double root = std::sqrt(eps);
    auto h1 = [](double x) { return 1.0 - 3.0 * x * x + 2.0 * x * x * x; };
    const double expected = kBuoyancy * kL0 * (std::pow(h1(0.5 - root), 2) + std::pow(h1(0.5 + root), 2)) / (2.0 * root);
    EXPECT_NEAR(sharp.stiffness(0, 0), expected, 1e-10 * expected);
    EXPECT_GT(sharp.stiffness(0, 0), 9.0 * previous_sharp);  // ~ eps^(-1/2)
    previous_sharp = sharp.stiffness(0, 0);
    // Central differences agree with a step well below eps (the crossings move by
    // step / (2 sqrt(eps)), their separation is 2 sqrt(eps)).
    if (eps >= 1e-4) expect_consistent(z, 0.0, 2, 3e-4 * eps);
  }
  // The band law through a tangency of its lower edge, h + r = (xi - 1/2)^2 -+ 1e-9: load and
  // tangent continuous (D ~ (h + r)^(3/2), D' ~ (h + r)^(1/2) at the edge).
  // The two states differ by a uniform lift of 2e-9 m, so the load changes by the tangent
  // times that lift (6.8e-6 N of 330 N) and the tangent hardly at all.
  const double r = 0.05;
  const Eigen::Vector4d z_touching = vertical_dofs(UnitCubic{{0.25 - r - 1e-9, -1.0, 1.0, 0.0}});
  const Eigen::Vector4d z_clear = vertical_dofs(UnitCubic{{0.25 - r + 1e-9, -1.0, 1.0, 0.0}});
  const WaterlineRecovery touching = recovery_of(z_touching, r), clear = recovery_of(z_clear, r);
  EXPECT_EQ(touching.crossings, 4);  // h = -r and h = +r twice each (the ends are above the band)
  EXPECT_EQ(clear.crossings, 2);
  const Eigen::Vector4d change = clear.load - touching.load;
  const Eigen::Vector4d predicted = 0.5 * (clear.stiffness + touching.stiffness) * (z_clear - z_touching);
  // No jump as the pair of edge crossings appears: below 1e-12 of the load (round-off).
  EXPECT_LE((change - predicted).norm(), 1e-12 * clear.load.norm());
  EXPECT_LE((touching.stiffness - clear.stiffness).norm(), 1e-6 * clear.stiffness.norm());
}

TEST(HermiteWaterline, StraightCrossingLosesTheBuoyancyOfItsLengthAboveTheCentreWaterline) {
  // A straight element rising through the surface: the circular segment is symmetric about
  // h = 0, so the band loses exactly the buoyancy of the length above the sharp waterline.
  for (const double crossing : {0.3, 0.61}) {
    const UnitCubic h{{-2.0 * crossing, 2.0, 0.0, 0.0}};  // 2 m rise over the element
    const Eigen::Vector4d z = vertical_dofs(h);
    const WaterlineRecovery sharp = recovery_of(z, 0.0), band = recovery_of(z, 0.1);
    EXPECT_NEAR(sharp.dry_length, (1.0 - crossing) * kL0, 1e-14);
    EXPECT_NEAR(band.dry_length, (1.0 - crossing) * kL0, 1e-12);
    EXPECT_NEAR(band.load[0] + band.load[2], kBuoyancy * (1.0 - crossing) * kL0, 1e-12 * kBuoyancy * kL0);
  }
}

}  // namespace
}  // namespace cabledyn::line
