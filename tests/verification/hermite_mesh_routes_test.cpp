// Verification: the routes of the Hermite statics beyond the continuation on the deck mesh
// (spec "Static equilibrium / Hermite path", steps 3 and 4 and the fallback list) reach the
// equilibrium that the same discretisation gives directly:
// - a deck mesh too coarse for the bending length, refined, against the fine mesh given
//   directly (the same equations, so positions to the solver tolerance);
// - a mesh graded toward a clamped end against a uniformly fine mesh (the discretisation
//   error of the boundary layer);
// - the fallbacks (continuation in buoyancy, mesh sequencing), forced by the test hook,
//   against the main route on the Gulf of Mexico lazy wave (the spec quotes 2e-5 m and
//   1e-6 1/m on the Lozon cables);
// - the splitting of a compressed window before rejecting it, and the named errors.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include <gtest/gtest.h>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/base/message_sink.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"
#include "cabledyn_core/statics/hermite_mesh.hpp"
#include "support/gomex80_lazy_wave.hpp"

namespace cabledyn::statics {
namespace {

using Eigen::Vector3d;

// Largest node position difference (m) and node curvature difference (1/m) of two solutions
// on meshes with the same nodes.
struct Gap {
  double position{0.0};
  double curvature{0.0};
};

Gap gap_between(const HermiteCableStatics& a, const HermiteCableStatics& b) {
  Gap gap;
  EXPECT_EQ(a.q.size(), b.q.size());
  if (a.q.size() != b.q.size()) return {HUGE_VAL, HUGE_VAL};
  for (Eigen::Index i = 0; i < a.q.size() / 6; ++i)
    gap.position = std::max(gap.position, (a.q.segment<3>(6 * i) - b.q.segment<3>(6 * i)).norm());
  for (std::size_t i = 0; i < a.node_curvature.size(); ++i)
    gap.curvature = std::max(gap.curvature, std::abs(a.node_curvature[i] - b.node_curvature[i]));
  return gap;
}

HermiteCableStatics solve(const line::HermiteLine& line, const HermiteCableStaticsSettings& settings = {},
                          MessageSink* messages = nullptr) {
  return solve_hermite_cable_statics(line, test::kGomex80HangOff, test::kGomex80Anchor, settings, messages);
}

TEST(HermiteMeshRoutes, CoarseDeckMeshIsRefinedToTheFineMeshEquilibrium) {
  // 17 m elements against a 5 m bending length: the route on the deck mesh fails (a fold or
  // a stalled continuation), is repeated on the mesh refined 8 times (2.1 m elements, at most
  // half the bending length), and gives the equilibrium of that mesh given directly.
  const line::HermiteLine coarse = test::gomex80_lazy_wave(4, 3, 3);
  MessageSink messages;
  const HermiteCableStatics refined = solve(coarse, {}, &messages);
  ASSERT_TRUE(refined.mesh);
  EXPECT_EQ(refined.mesh->element_count(), 80);
  const HermiteCableStatics direct = solve(test::gomex80_lazy_wave(32, 24, 24));
  EXPECT_FALSE(direct.mesh);
  const Gap gap = gap_between(refined, direct);
  EXPECT_LT(gap.position, 2e-5);
  EXPECT_LT(gap.curvature, 1e-6);
  EXPECT_NEAR(refined.end_a_force.norm(), direct.end_a_force.norm(), 1e-6 * direct.end_a_force.norm());
  // The refinement is reported, naming the line and the element count.
  bool reported = false;
  for (const Message& message : messages.messages())
    reported |= message.text.find("line 1: finite-EI statics on a remeshed line of 80 elements (deck mesh 10 elements") !=
                std::string::npos;
  EXPECT_TRUE(reported);
  std::cout << "refined route: " << refined.route << "; gap " << gap.position << " m, " << gap.curvature
            << " 1/m; FairTen " << refined.end_a_force.norm() << " N\n";
  RecordProperty("position_gap_m", std::to_string(gap.position));
  RecordProperty("curvature_gap_per_m", std::to_string(gap.curvature));
}

TEST(HermiteMeshRoutes, GradedMeshTowardAClampMatchesAUniformlyFineMesh) {
  // The hang-off clamped (Rigid) 30 deg off its pinned static tangent on 14 / 10 / 8 elements
  // (4.9 m at End A, against a boundary layer sqrt(EI/T) = 1.46 m): the route on the deck mesh
  // does not converge, and is repeated on the mesh graded toward End A (first element half the
  // layer, ratio 1.3). Against the same cable on a uniform mesh 8 times finer: the clamp
  // moment and the end forces.
  const line::HermiteLine base = test::gomex80_lazy_wave(14, 10, 8);
  HermiteCableStaticsSettings settings;
  settings.connections.a.kind = line::HermiteEndKind::kRigid;
  settings.connections.a.direction =
      Eigen::AngleAxisd(-30.0 * std::numbers::pi / 180.0, Vector3d::UnitY()) * Vector3d(0.1461, 0.0, -0.9893);
  MessageSink messages;
  const HermiteCableStatics graded = solve(base, settings, &messages);
  ASSERT_TRUE(graded.mesh);
  EXPECT_EQ(graded.route, "continuation on a mesh graded toward End A");
  ASSERT_FALSE(graded.routes_failed.empty());
  EXPECT_EQ(graded.routes_failed.front().rfind("continuation on the deck mesh (32 elements)", 0), 0u)
      << graded.routes_failed.front();
  const line::HermiteLine& mesh = *graded.mesh;
  const double layer = std::sqrt(1.99e4 / graded.end_a_force.norm());
  EXPECT_LT(mesh.elements().front().params.unstretched_length, 0.55 * layer);
  EXPECT_EQ(mesh.elements().back().params.unstretched_length, base.elements().back().params.unstretched_length);
  const HermiteCableStatics fine = solve(test::gomex80_lazy_wave(112, 80, 64), settings);
  ASSERT_FALSE(fine.mesh);
  const double reference = fine.end_a_moment.norm();
  const double moment_error = std::abs(graded.end_a_moment.norm() - reference) / reference;
  const double tension_error = std::abs(graded.end_a_force.norm() - fine.end_a_force.norm()) / fine.end_a_force.norm();
  std::cout << "graded toward the clamp (" << mesh.element_count() << " elements, first "
            << mesh.elements().front().params.unstretched_length << " m): clamp moment " << graded.end_a_moment.norm()
            << " N m against " << reference << " N m on 256 uniform elements (" << moment_error << "), FairTen "
            << graded.end_a_force.norm() << " against " << fine.end_a_force.norm() << " N (" << tension_error << ")\n";
  // The interior keeps the deck's 4.9 m elements (one bending length), whose own error is
  // 8e-4 of the fairlead tension on the pinned cable (9312.7 N against 9320.2 N): the bands
  // are set above it, the moment's at ten times the tension's relative band.
  EXPECT_LT(moment_error, 2e-2);
  EXPECT_LT(tension_error, 2e-3);
  RecordProperty("graded_moment_error", std::to_string(moment_error));
  RecordProperty("graded_tension_error", std::to_string(tension_error));
}

TEST(HermiteMeshRoutes, CompressionAtAClampedEndGradesTheMeshTowardIt) {
  // The anchor clamped (Rigid) 20 and 30 deg up from the seabed on 20 / 14 / 12 elements: the
  // boundary layer sqrt(EI/T) = 3.71 m at End B is shorter than its 4.34 m element, and the
  // deck mesh converges with that element in compression (spec step 3: "which shows as a
  // polish that does not converge or a compression at that end"). The route is repeated on the
  // mesh graded toward End B. Against the same clamp on 160 / 112 / 96 uniform elements (within
  // 0.06 % of 736 elements): the clamp moment and FairTen, with the deck mesh alone (grading
  // switched off) for comparison.
  for (const double angle : {20.0, 30.0}) {
    HermiteCableStaticsSettings settings;
    settings.connections.b.kind = line::HermiteEndKind::kRigid;
    settings.connections.b.direction =
        Eigen::AngleAxisd(angle * std::numbers::pi / 180.0, Vector3d::UnitY()) * Vector3d::UnitX();
    const line::HermiteLine base = test::gomex80_lazy_wave(20, 14, 12);
    const HermiteCableStatics graded = solve(base, settings);
    ASSERT_TRUE(graded.mesh);
    EXPECT_EQ(graded.route, "continuation on a mesh graded toward End B");
    ASSERT_FALSE(graded.routes_failed.empty());
    EXPECT_EQ(graded.routes_failed.front().rfind("continuation on the deck mesh (46 elements): compressed at End B", 0),
              0u)
        << graded.routes_failed.front();
    EXPECT_GT(graded.element_mean_axial_force.back(), 0.0);
    settings.grade_compressed_restrained_end = false;
    const HermiteCableStatics deck = solve(base, settings);
    ASSERT_FALSE(deck.mesh);
    EXPECT_LT(deck.element_mean_axial_force.back(), 0.0);
    settings.grade_compressed_restrained_end = true;
    const HermiteCableStatics fine = solve(test::gomex80_lazy_wave(160, 112, 96), settings);
    ASSERT_FALSE(fine.mesh);
    const double reference = fine.end_b_moment.norm();
    const double graded_error = std::abs(graded.end_b_moment.norm() - reference) / reference;
    const double deck_error = std::abs(deck.end_b_moment.norm() - reference) / reference;
    const double tension_error = std::abs(graded.end_a_force.norm() - fine.end_a_force.norm()) / fine.end_a_force.norm();
    std::cout << "anchor clamp " << angle << " deg: end element " << deck.element_mean_axial_force.back() << " N -> "
              << graded.element_mean_axial_force.back() << " N; clamp moment " << deck.end_b_moment.norm() << " ("
              << deck_error << ") -> " << graded.end_b_moment.norm() << " N m (" << graded_error << ") against "
              << reference << " N m on 368 elements; FairTen " << graded.end_a_force.norm() << " against "
              << fine.end_a_force.norm() << " N (" << tension_error << ")\n";
    EXPECT_LT(graded_error, 0.3 * deck_error);
    EXPECT_LT(graded_error, 5e-2);
    EXPECT_LT(tension_error, 5e-4);
  }
}

TEST(HermiteMeshRoutes, CompressedWindowOfACoarseMeshIsSplitAndRelieved) {
  // On 14 / 10 / 12 elements over a stiff seabed (kBot 1e6) the touchdown element of the
  // coarse mesh dips into compression between tensile neighbours (its three-element mean
  // below the band -min(2e-6 EA, 1e-3 peak)); with tensile_safety True the window and its
  // neighbours are split and the state polished again, and the compression goes (spec step 4:
  // "a coarse element can dip where the line is in tension"). The split state against the
  // same cable on a uniform mesh 4 times finer.
  env::Environment environment;
  environment.water_depth = 80.0;
  environment.seabed_stiffness = 1e6;
  auto cable = [&](int a, int b, int c) {
    return line::HermiteLine("line 1",
                             {test::gomex80_section("bare", 0.160, 36.70, 68.114, a),
                              test::gomex80_section("buoy", 0.290, 59.53, 50.0, b),
                              test::gomex80_section("bare", 0.160, 36.70, 52.101, c)},
                             environment);
  };
  const line::HermiteLine coarse = cable(14, 10, 12);
  const HermiteCableStatics admitted = solve(coarse);
  const double band = std::min(2e-6 * 4.69e8, 1e-3 * *std::max_element(admitted.element_mean_axial_force.begin(),
                                                                        admitted.element_mean_axial_force.end()));
  EXPECT_LT(admitted.most_compressive_mean, -band);
  HermiteCableStaticsSettings settings;
  settings.reject_compression = true;
  const HermiteCableStatics split = solve(coarse, settings);
  ASSERT_TRUE(split.mesh);
  EXPECT_GT(split.split_passes, 0);
  EXPECT_GT(split.mesh->element_count(), coarse.element_count());
  EXPECT_GT(split.most_compressive_mean, -band);
  const HermiteCableStatics fine = solve(cable(56, 40, 48));
  EXPECT_GT(fine.most_compressive_mean, -band);
  const double tension_gap = std::abs(split.end_a_force.norm() - fine.end_a_force.norm()) / fine.end_a_force.norm();
  std::cout << "split: " << split.split_passes << " passes, " << coarse.element_count() << " -> "
            << split.mesh->element_count() << " elements; least three-element mean " << admitted.most_compressive_mean
            << " N -> " << split.most_compressive_mean << " N (band -" << band << " N; fine mesh "
            << fine.most_compressive_mean << " N); FairTen " << split.end_a_force.norm() << " against "
            << fine.end_a_force.norm() << " N (" << tension_gap << ")\n";
  EXPECT_LT(tension_gap, 2e-3);  // the 4.9 m interior elements' error (8e-4 on the pinned cable)
  RecordProperty("split_elements", std::to_string(split.mesh->element_count()));
}

TEST(HermiteMeshRoutes, CompressionThatSplittingDoesNotRelieveIsNamed) {
  // The anchor clamped 60 deg up from the seabed on 28 / 20 / 16 elements: the clamp pushes
  // the grounded run into compression near End B. Admissible (and reported) by default; with
  // tensile_safety True the compressed windows are split twice and the compression is then
  // named with its element, mean and band.
  const line::HermiteLine base = test::gomex80_lazy_wave(28, 20, 16);
  HermiteCableStaticsSettings settings;
  settings.connections.b.kind = line::HermiteEndKind::kRigid;
  settings.connections.b.direction =
      Eigen::AngleAxisd(60.0 * std::numbers::pi / 180.0, Vector3d::UnitY()) * Vector3d::UnitX();
  const HermiteCableStatics admitted = solve(base, settings);
  EXPECT_LT(admitted.most_compressive_mean, -10.0);
  settings.reject_compression = true;
  try {
    (void)solve(base, settings);
    FAIL() << "a compressed state was accepted with tensile_safety True";
  } catch (const AdmissibilityError& error) {
    const std::string text = error.what();
    std::cout << text << "\n";
    EXPECT_EQ(text.rfind("line 1", 0), 0u) << text;
    EXPECT_NE(text.find("is compressed at element"), std::string::npos) << text;
    EXPECT_NE(text.find("after 2 splitting passes (tensile_safety True)"), std::string::npos) << text;
  }
}

TEST(HermiteMeshRoutes, FallbacksForcedByTheTestHookReachTheMainRouteEquilibrium) {
  // The spec: on the Lozon cables the routes agree to the solver tolerance (positions within
  // 2e-5 m, curvature within 1e-6 1/m). The Gulf of Mexico cable at half its deck mesh.
  const line::HermiteLine line = test::gomex80_lazy_wave(224, 160, 128);
  const HermiteCableStatics main = solve(line);
  EXPECT_EQ(main.route, "continuation on the deck mesh");
  HermiteCableStaticsSettings forced;
  forced.skip_continuation_route_for_test = true;
  const HermiteCableStatics buoyancy = solve(line, forced);
  EXPECT_EQ(buoyancy.route, "continuation in buoyancy");
  const Gap buoyancy_gap = gap_between(buoyancy, main);
  EXPECT_LT(buoyancy_gap.position, 2e-5);
  EXPECT_LT(buoyancy_gap.curvature, 1e-6);
  HermiteCableStaticsSettings sequenced;
  sequenced.route = HermiteStaticsRoute::kSequenced;
  const HermiteCableStatics by_levels = solve(line, sequenced);
  EXPECT_EQ(by_levels.route.rfind("mesh sequencing", 0), 0u) << by_levels.route;
  EXPECT_FALSE(by_levels.mesh);  // polished finally on the user mesh
  const Gap sequenced_gap = gap_between(by_levels, main);
  EXPECT_LT(sequenced_gap.position, 2e-5);
  EXPECT_LT(sequenced_gap.curvature, 1e-6);
  std::cout << "buoyancy continuation: " << buoyancy_gap.position << " m, " << buoyancy_gap.curvature
            << " 1/m; mesh sequencing (" << by_levels.route << ", " << by_levels.seed << "): " << sequenced_gap.position
            << " m, " << sequenced_gap.curvature << " 1/m\n";
  RecordProperty("buoyancy_position_gap_m", std::to_string(buoyancy_gap.position));
  RecordProperty("sequenced_position_gap_m", std::to_string(sequenced_gap.position));
}

}  // namespace
}  // namespace cabledyn::statics
