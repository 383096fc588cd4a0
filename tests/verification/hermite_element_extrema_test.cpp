// Verification: the element extrema of .elements.out (the peak curvature and the least and
// greatest axial resultant inside an element, located by the spec's sampling-and-bisection
// search) against a brute-force scan of the same cubic field at 200 001 points, on strongly
// bent, stretched and partly compressed random elements; the constant-strain element; and the
// Gulf of Mexico lazy wave, whose element peaks bound its nodal curvature and reproduce
// OrcaFlex's peak curvature (Lozon et al. 2025: 0.0968 1/m) within 1 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "cabledyn_core/line/hermite_element.hpp"
#include "cabledyn_core/line/hermite_element_extrema.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"
#include "support/gomex80_lazy_wave.hpp"

namespace cabledyn::line {
namespace {

struct Scan {
  double peak_curvature{0.0}, peak_xi{0.0};
  double min_axial{1e300}, min_xi{0.0}, max_axial{-1e300}, max_xi{0.0};
};

Scan brute_force(const Vec12& q, double L0, double ea) {
  Scan out;
  constexpr int kSamples = 200000;
  for (int k = 0; k <= kSamples; ++k) {
    const double xi = static_cast<double>(k) / kSamples;
    const HermitePoint p = hermite_point(q, xi, L0);
    const double kappa = std::sqrt(p.curvature_squared()), n = ea * p.strain();
    if (kappa > out.peak_curvature) out = {kappa, xi, out.min_axial, out.min_xi, out.max_axial, out.max_xi};
    if (n < out.min_axial) { out.min_axial = n; out.min_xi = xi; }
    if (n > out.max_axial) { out.max_axial = n; out.max_xi = xi; }
  }
  return out;
}

// A random element of length L0: nodes about L0 apart, tangents of length 0.8 .. 1.2 turned
// up to about 60 deg from the chord, so the curvature and the strain vary strongly inside it.
Vec12 random_element(std::mt19937& random, double L0) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), stretch(0.8, 1.2);
  const Eigen::Vector3d r1(unit(random), unit(random), unit(random));
  const Eigen::Vector3d chord = Eigen::Vector3d(1.0, 0.3 * unit(random), 0.3 * unit(random)).normalized();
  const Eigen::Vector3d r2 = r1 + L0 * stretch(random) * chord;
  auto tangent = [&]() -> Eigen::Vector3d {  // a value: an Eigen expression would dangle
    return (chord + 0.9 * Eigen::Vector3d(unit(random), unit(random), unit(random))).normalized() * stretch(random);
  };
  const Eigen::Vector3d m1 = tangent(), m2 = tangent();
  Vec12 q;
  q << r1, m1, r2, m2;
  return q;
}

TEST(HermiteElementExtrema, SearchFindsTheExtremaOfABruteForceScan) {
  std::mt19937 random(20261213);
  const double L0 = 2.5, ea = 1.0e8;
  double worst_curvature = 0.0, worst_axial = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const Vec12 q = random_element(random, L0);
    const Scan scan = brute_force(q, L0, ea);
    const ElementExtreme peak = hermite_peak_curvature(q, L0);
    const AxialForceRange axial = hermite_axial_force_range(q, L0, ea);
    // The search value is the field at its xi, and never exceeds the scan's extreme by more
    // than the scan's own resolution; it must come within 1e-4 of it.
    const double scale = std::max(std::abs(scan.max_axial), std::abs(scan.min_axial));
    worst_curvature = std::max(worst_curvature, (scan.peak_curvature - peak.value) / scan.peak_curvature);
    worst_axial = std::max({worst_axial, (axial.minimum.value - scan.min_axial) / scale,
                            (scan.max_axial - axial.maximum.value) / scale});
    EXPECT_NEAR(peak.value, std::sqrt(hermite_point(q, peak.xi, L0).curvature_squared()), 1e-12 * peak.value);
    EXPECT_NEAR(axial.minimum.value, ea * hermite_point(q, axial.minimum.xi, L0).strain(), 1e-9 * scale);
    EXPECT_LE(axial.minimum.value, axial.maximum.value);
  }
  std::printf("element extrema vs a 200001-point scan, 40 random elements: worst shortfall "
              "curvature %.2e, axial %.2e (relative)\n", worst_curvature, worst_axial);
  EXPECT_LT(worst_curvature, 1e-4);
  EXPECT_LT(worst_axial, 1e-4);
  EXPECT_GT(worst_curvature, -1e-9);  // nothing above the true maximum
}

TEST(HermiteElementExtrema, UniformlyStretchedStraightElementHasOneAxialValue) {
  const double L0 = 3.0, ea = 5.0e7, strain = 2.0e-3;
  Vec12 q;
  const Eigen::Vector3d e(0.6, 0.0, 0.8);
  q << Eigen::Vector3d::Zero(), (1 + strain) * e, L0 * (1 + strain) * e, (1 + strain) * e;
  const AxialForceRange axial = hermite_axial_force_range(q, L0, ea);
  EXPECT_NEAR(axial.minimum.value, ea * strain, 1e-6 * ea * strain);
  EXPECT_NEAR(axial.maximum.value, ea * strain, 1e-6 * ea * strain);
  EXPECT_NEAR(hermite_peak_curvature(q, L0).value, 0.0, 1e-12);
}

TEST(HermiteElementExtrema, LazyWavePeaksBoundTheNodalCurvatureAndMatchOrcaFlex) {
  const line::HermiteLine cable = test::gomex80_lazy_wave(112, 80, 64);
  const statics::HermiteCableStatics statics =
      statics::solve_hermite_cable_statics(cable, test::kGomex80HangOff, test::kGomex80Anchor);
  const std::vector<HermiteElementExtrema> rows = hermite_element_extrema(cable, statics.q);
  ASSERT_EQ(static_cast<int>(rows.size()), cable.element_count());
  const std::vector<double> nodal = cable.node_curvature(statics.q);
  double peak = 0.0;
  for (std::size_t e = 0; e < rows.size(); ++e) {
    // Its own end values are candidates of the search (the nodal value takes the larger of
    // the two elements' one-sided values, the curvature jumping at a node).
    const Vec12 dofs = cable.element_dofs(statics.q, static_cast<int>(e));
    const double L0 = cable.elements()[e].params.unstretched_length;
    const double ends = std::sqrt(std::max(hermite_point(dofs, 0.0, L0).curvature_squared(),
                                           hermite_point(dofs, 1.0, L0).curvature_squared()));
    EXPECT_GE(rows[e].peak_curvature.value, ends) << "element " << e + 1;
    EXPECT_NEAR(rows[e].arc_end - rows[e].arc_start, cable.elements()[e].params.unstretched_length, 1e-9);
    peak = std::max(peak, rows[e].peak_curvature.value);
  }
  const double nodal_peak = *std::max_element(nodal.begin(), nodal.end());
  EXPECT_GE(peak, nodal_peak);
  std::printf("Gomex80 lazy wave (256 el.): peak element curvature %.7f 1/m, peak nodal %.7f 1/m, "
              "OrcaFlex 0.0968\n", peak, nodal_peak);
  EXPECT_NEAR(peak, 0.0968, 0.01 * 0.0968);
}

}  // namespace
}  // namespace cabledyn::line
