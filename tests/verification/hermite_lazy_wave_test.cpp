// The Gulf of Mexico 80 m lazy-wave power cable of Lozon et al. (2025) (tests/support): its static equilibrium against OrcaFlex's published hang-off tension 9.32 kN and sag-bend
// curvature 0.0968 1/m (the issue asks 1 %), and the original's own printed figures.
// spec: "Static equilibrium / Hermite path".
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "cabledyn_core/line/hermite_line.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"
#include "support/gomex80_lazy_wave.hpp"

namespace cabledyn {
namespace {

using Eigen::Vector3d;

line::HermiteLine gomex80(int mesh_divisor) {
  return test::gomex80_lazy_wave(448 / mesh_divisor, 320 / mesh_divisor, 256 / mesh_divisor);
}

TEST(HermiteLazyWave, Gomex80StaticMatchesOrcaFlexAndTheOriginal) {
  const line::HermiteLine line = gomex80(1);
  const statics::HermiteCableStatics result =
      statics::solve_hermite_cable_statics(line, Vector3d(5.0, 0.0, -14.0), Vector3d(125.0, 0.0, -80.0));
  const double fairlead_tension = result.end_a_force.norm();
  const double peak_curvature = *std::max_element(result.node_curvature.begin(), result.node_curvature.end());
  // OrcaFlex 11.6d (Lozon et al. 2025 and the original's VALIDATION.md): 9.32 kN, 0.0968 1/m.
  EXPECT_NEAR(fairlead_tension, 9320.0, 0.01 * 9320.0);
  EXPECT_NEAR(peak_curvature, 0.0968, 0.01 * 0.0968);
  // The force on End A points toward End B and down; the horizontal tension is the same at both
  // ends (the only horizontal loads in still water are the end reactions).
  EXPECT_GT(result.end_a_force.x(), 0.0);
  EXPECT_LT(result.end_a_force.z(), 0.0);
  EXPECT_NEAR(result.end_a_force.x(), -result.end_b_force.x(), 1e-6 * fairlead_tension);
  EXPECT_NEAR(result.end_a_force.y(), 0.0, 1e-6);
  // Tensile cable: the element-mean force stays tensile everywhere.
  EXPECT_GT(result.most_compressive_mean, 0.0);
  // The original CableDyn's printed results for this deck (doc/tutorial_lazy_wave.rst: FairTen1
  // 9.32017E+003 N, force [1.32690E+003, 0, -9.22523E+003] N, Curv1N383 9.6834389E-002 1/m;
  // channel nodes count from 1 at End A, so N383 is node index 382), an independent
  // implementation of the same discretisation: agreement to their printed digits.
  EXPECT_NEAR(fairlead_tension, 9320.17, 0.006);
  EXPECT_NEAR(result.end_a_force.x(), 1326.90, 0.006);
  EXPECT_NEAR(result.end_a_force.z(), -9225.23, 0.006);
  EXPECT_NEAR(result.node_curvature[382], 9.6834389e-2, 6e-10);
  // Its horizontal anchor tension 1.3269019E+003 N is the common horizontal tension.
  EXPECT_NEAR(-result.end_b_force.x(), 1326.9019, 6e-5);
  RecordProperty("fairlead_tension_N", std::to_string(fairlead_tension));
  RecordProperty("fairlead_force_x_N", std::to_string(result.end_a_force.x()));
  RecordProperty("fairlead_force_z_N", std::to_string(result.end_a_force.z()));
  RecordProperty("anchor_tension_N", std::to_string(result.end_b_force.norm()));
  RecordProperty("curvature_N383", std::to_string(result.node_curvature[382]));
  RecordProperty("peak_curvature", std::to_string(peak_curvature));
  RecordProperty("grounded_nodes", std::to_string(result.grounded_nodes));
  RecordProperty("stages_iterations", std::to_string(result.stages) + " " + std::to_string(result.iterations));
}

}  // namespace
}  // namespace cabledyn

namespace cabledyn {
namespace {

TEST(HermiteLazyWave, Gomex80HalvedMeshKeepsTensionAndPeakCurvature) {
  // The original's tutorial, exercise 3: halving every NumSegs changes the hang-off tension by
  // less than 0.001 N and keeps the peak curvature at 0.0968 1/m.
  auto solve = [](int divisor) {
    return statics::solve_hermite_cable_statics(gomex80(divisor), Vector3d(5.0, 0.0, -14.0),
                                                Vector3d(125.0, 0.0, -80.0));
  };
  const statics::HermiteCableStatics fine = solve(1), coarse = solve(2);
  const double fine_peak = *std::max_element(fine.node_curvature.begin(), fine.node_curvature.end());
  const double coarse_peak = *std::max_element(coarse.node_curvature.begin(), coarse.node_curvature.end());
  EXPECT_NEAR(coarse.end_a_force.norm(), fine.end_a_force.norm(), 1e-3);
  EXPECT_NEAR(coarse_peak, fine_peak, 5e-4 * fine_peak);
}

}  // namespace
}  // namespace cabledyn
