// Verification: adaptive_mesh True (statics/hermite_adaptive_mesh, docs/theory_hermite_cable.md
// "adaptive_mesh"). On the Gulf of Mexico 80 m lazy wave meshed coarsely, the refined state
// approaches the deck's own fine mesh (1024 elements, the converged discretisation: its peak
// curvature is OrcaFlex's 0.0968 1/m to 0.04 %), closer than the coarse mesh it started from;
// no element is left fragile; a cap is reported, not hidden; a resolved mesh is left alone. The
// contact-chatter diagnosis is checked on constructed states.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "cabledyn_core/statics/hermite_adaptive_mesh.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"
#include "support/gomex80_lazy_wave.hpp"

namespace cabledyn::statics {
namespace {

using Eigen::Vector3d;

double peak_curvature(const HermiteCableStatics& solved) {
  return *std::max_element(solved.node_curvature.begin(), solved.node_curvature.end());
}

HermiteCableStatics solve(const line::HermiteLine& line, bool adaptive, int passes = 4) {
  HermiteCableStaticsSettings settings;
  settings.adaptive_mesh = adaptive;
  settings.adaptive_passes = passes;
  return solve_hermite_cable_statics(line, test::kGomex80HangOff, test::kGomex80Anchor, settings);
}

TEST(HermiteAdaptiveMesh, RefinedLazyWaveApproachesTheFineMesh) {
  const line::HermiteLine fine_line = test::gomex80_lazy_wave();
  const HermiteCableStatics fine = solve(fine_line, false);
  const double kappa_fine = peak_curvature(fine);
  const double tension_fine = fine.end_a_force.norm();
  // The fine mesh itself is converged against OrcaFlex's published 0.0968 1/m (1 % gate of the
  // issue; it sits within 0.1 %).
  EXPECT_NEAR(kappa_fine, 0.0968, 1e-3 * 0.0968);
  for (const auto& [a, b, c] : {std::tuple{14, 10, 8}, std::tuple{20, 14, 12}}) {
    const line::HermiteLine coarse_line = test::gomex80_lazy_wave(a, b, c);
    const HermiteCableStatics coarse = solve(coarse_line, false);
    const HermiteCableStatics refined = solve(coarse_line, true);
    ASSERT_TRUE(diagnose_mesh_fragility(coarse_line, coarse.q).fragile()) << "the case must start fragile";
    ASSERT_TRUE(refined.mesh) << "adaptive_mesh kept the coarse mesh of " << coarse_line.element_count();
    const line::HermiteLine& mesh = *refined.mesh;
    const MeshFragility left = diagnose_mesh_fragility(mesh, refined.q);
    EXPECT_FALSE(left.fragile()) << left.largest_turn;
    EXPECT_LE(left.largest_turn, kFragileTurn);
    EXPECT_GE(refined.adaptive_passes, 1);
    EXPECT_NE(refined.route.find("adaptively refined"), std::string::npos) << refined.route;
    const double coarse_error = std::abs(peak_curvature(coarse) - kappa_fine);
    const double refined_error = std::abs(peak_curvature(refined) - kappa_fine);
    std::printf("[ figures  ] %d elements: peak curvature error %.3e 1/m (%.3f %%); adaptive, %d elements in %d "
                "passes: %.3e 1/m (%.3f %%); fairlead tension error %.3f N -> %.3f N\n",
                coarse_line.element_count(), coarse_error, 100.0 * coarse_error / kappa_fine, mesh.element_count(),
                refined.adaptive_passes, refined_error, 100.0 * refined_error / kappa_fine,
                std::abs(coarse.end_a_force.norm() - tension_fine), std::abs(refined.end_a_force.norm() - tension_fine));
    EXPECT_LT(refined_error, 0.5 * coarse_error);
    EXPECT_LT(refined_error, 2e-3 * kappa_fine);
    EXPECT_LT(std::abs(refined.end_a_force.norm() - tension_fine), 2e-4 * tension_fine);
  }
}

TEST(HermiteAdaptiveMesh, ACapIsReportedAndAResolvedMeshIsLeftAlone) {
  // 14/10/8 needs two passes; with one allowed the state of the first is kept and named.
  const line::HermiteLine coarse_line = test::gomex80_lazy_wave(14, 10, 8);
  const HermiteCableStatics capped = solve(coarse_line, true, 1);
  EXPECT_EQ(capped.adaptive_passes, 1);
  ASSERT_TRUE(capped.mesh);
  EXPECT_TRUE(diagnose_mesh_fragility(*capped.mesh, capped.q).fragile());
  const auto note = std::find_if(capped.notes.begin(), capped.notes.end(), [](const std::string& text) {
    return text.find("adaptive_mesh stopped at 1 refinement passes") != std::string::npos;
  });
  ASSERT_NE(note, capped.notes.end());
  EXPECT_NE(note->find("still fragile"), std::string::npos) << *note;
  // 56/40/32 elements turn by at most 0.14: nothing to refine, the deck mesh stays.
  const HermiteCableStatics resolved = solve(test::gomex80_lazy_wave(56, 40, 32), true);
  EXPECT_FALSE(resolved.mesh);
  EXPECT_EQ(resolved.adaptive_passes, 0);
}

// A straight cable along x lying at given heights above a flat seabed at z = -80 (tangents along
// x): contact runs are whatever the heights say.
Eigen::VectorXd laid_state(const line::HermiteLine& line, const std::vector<double>& heights) {
  Eigen::VectorXd q(line.dof_count());
  for (int i = 0; i < line.node_count(); ++i) {
    q.segment<3>(6 * i) = Vector3d(line.node_arc_length()[i], 0.0, -80.0 + heights[static_cast<std::size_t>(i)]);
    q.segment<3>(6 * i + 3) = Vector3d::UnitX();
  }
  return q;
}

TEST(HermiteAdaptiveMesh, ContactChatterIsARunOfFewerThanThreeNodes) {
  const line::HermiteLine line = test::gomex80_lazy_wave(4, 3, 3);  // 11 nodes
  constexpr double on = -0.01, off = 0.01;
  // One node off the seabed between grounded runs: an island; its two elements split.
  MeshFragility one = diagnose_mesh_fragility(line, laid_state(line, {on, on, on, on, off, on, on, on, on, on, on}));
  EXPECT_EQ(one.contact_islands, 1);
  EXPECT_EQ(one.elements, (std::vector<int>{3, 4}));
  // Two grounded nodes between suspended ones, a lone grounded and a lone suspended node.
  MeshFragility two = diagnose_mesh_fragility(line, laid_state(line, {off, off, off, on, on, off, off, off, on, off, on}));
  EXPECT_EQ(two.contact_islands, 3);  // {3,4} on, {8} on, {9} off
  // Runs of three or more, and runs at the line's ends, are resolved.
  MeshFragility none = diagnose_mesh_fragility(line, laid_state(line, {on, off, off, off, on, on, on, off, off, off, on}));
  EXPECT_EQ(none.contact_islands, 0);
  EXPECT_TRUE(none.elements.empty());
}

}  // namespace
}  // namespace cabledyn::statics
