// The meshes the Hermite statics builds (statics/hermite_mesh): refinement by powers of two,
// geometric grading toward an end, splitting, coarsening, and the prolongation of a state
// through the Hermite interpolant (exact for a cubic centreline).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/statics/hermite_mesh.hpp"
#include "support/gomex80_lazy_wave.hpp"

namespace cabledyn::statics {
namespace {

using Eigen::Vector3d;

double sum_of(const std::vector<double>& values) { return std::accumulate(values.begin(), values.end(), 0.0); }

// A cubic centreline and its arc-length derivative.
Vector3d cubic(double s) { return {s, 0.02 * s * s - 1.0, 1e-3 * s * s * s + 0.5 * s}; }
Vector3d cubic_slope(double s) { return {1.0, 0.04 * s, 3e-3 * s * s + 0.5}; }

Eigen::VectorXd cubic_state(const line::HermiteLine& line) {
  Eigen::VectorXd q(line.dof_count());
  for (int i = 0; i < line.node_count(); ++i) {
    const double s = line.node_arc_length()[i];
    q.segment<3>(6 * i) = cubic(s);
    q.segment<3>(6 * i + 3) = cubic_slope(s);
  }
  return q;
}

TEST(HermiteMesh, RefinementFactorMakesElementsAtMostHalfTheBendingLength) {
  // Gomex80 bare: w = (36.7 - 1025 pi/4 0.16^2) g = 157.8 N/m, EI 1.99e4: (EI/w)^(1/3) = 5.01 m.
  const line::HermiteLine coarse = test::gomex80_lazy_wave(4, 3, 3);  // 17.0 / 16.7 / 17.4 m elements
  const double bare_w = (36.7 - 1025.0 * 0.25 * std::numbers::pi * 0.16 * 0.16) * 9.80665;
  EXPECT_NEAR(bending_length(coarse.elements().front()), std::cbrt(1.99e4 / bare_w), 1e-12);
  const int factor = refinement_factor(coarse);
  EXPECT_EQ(factor, 8);
  for (const auto& element : coarse.elements())
    EXPECT_LE(element.params.unstretched_length / factor, 0.5 * bending_length(element));
  // A mesh that resolves it already needs none (2.43 / 2.50 / 2.37 m elements against half
  // bending lengths of 2.51 / 3.15 / 2.51 m); one section too coarse sets the factor.
  EXPECT_EQ(refinement_factor(test::gomex80_lazy_wave(28, 20, 22)), 1);
  EXPECT_EQ(refinement_factor(test::gomex80_lazy_wave(28, 20, 16)), 2);
  // Equal sections stay equal: the refined mesh is the deck mesh with NumSegs x factor.
  const std::vector<line::HermiteSection> refined = refined_sections(coarse.sections(), factor);
  EXPECT_EQ(refined[0].segments, 32);
  EXPECT_TRUE(refined[0].element_lengths.empty());
  EXPECT_EQ(refined[2].segments, 24);
}

TEST(HermiteMesh, GradedSectionStartsAtTheGivenLengthAndGrowsGeometrically) {
  const line::HermiteLine line = test::gomex80_lazy_wave(28, 20, 16);
  for (int end : {0, 1}) {
    const std::vector<line::HermiteSection> graded = graded_sections(line.sections(), end, 0.2, 1.3);
    const line::HermiteSection& section = end == 0 ? graded.front() : graded.back();
    std::vector<double> lengths = section.element_lengths;
    if (end == 1) std::reverse(lengths.begin(), lengths.end());
    const double base = end == 0 ? 68.114 / 28 : 52.101 / 16;
    EXPECT_DOUBLE_EQ(lengths.front(), 0.2);
    EXPECT_NEAR(lengths[1] / lengths[0], 1.3, 1e-12);
    for (double h : lengths) EXPECT_LE(h, base * (1.0 + 1e-12));
    EXPECT_NEAR(sum_of(lengths), section.length, 1e-12 * section.length);
    const auto mesh = line_on(line, graded);
    EXPECT_NEAR(mesh->unstretched_length(), line.unstretched_length(), 1e-9);
    // The other sections are untouched.
    EXPECT_EQ(graded[1].segments, 20);
  }
}

TEST(HermiteMesh, SplitHalvesTheListedElementsAndKeepsTheRest) {
  const line::HermiteLine line = test::gomex80_lazy_wave(4, 3, 3);
  const auto split = line_on(line, split_sections(line, {0, 4, 9}));
  ASSERT_EQ(split->element_count(), 13);
  EXPECT_NEAR(split->elements()[0].params.unstretched_length, 0.5 * 68.114 / 4, 1e-12);
  EXPECT_NEAR(split->elements()[1].params.unstretched_length, 0.5 * 68.114 / 4, 1e-12);
  EXPECT_NEAR(split->elements()[2].params.unstretched_length, 68.114 / 4, 1e-12);
  EXPECT_NEAR(split->unstretched_length(), line.unstretched_length(), 1e-9);
  // Section interfaces stay nodes: the section of each element is kept.
  EXPECT_EQ(split->elements()[6].section, 1);
  EXPECT_EQ(split->elements().back().section, 2);
}

TEST(HermiteMesh, CoarseningHalvesEverySectionDownToOneElement) {
  std::vector<line::HermiteSection> sections = test::gomex80_lazy_wave(5, 2, 1).sections();
  sections = coarsened_sections(sections);
  EXPECT_EQ(sections[0].segments, 3);
  EXPECT_EQ(sections[1].segments, 1);
  EXPECT_EQ(sections[2].segments, 1);
}

TEST(HermiteMesh, ProlongationIsExactForACubicCentreline) {
  // One element holds a cubic exactly, so carrying a cubic state to any finer (or other) mesh
  // reproduces the cubic at the new nodes to round-off.
  const line::HermiteLine coarse = test::gomex80_lazy_wave(1, 1, 1);
  const Eigen::VectorXd q = cubic_state(coarse);
  for (const auto& sections : {refined_sections(coarse.sections(), 4), graded_sections(coarse.sections(), 0, 0.3)}) {
    const auto fine = line_on(coarse, sections);
    const Eigen::VectorXd carried = prolong_state(coarse, q, *fine);
    const Eigen::VectorXd exact = cubic_state(*fine);
    EXPECT_LT((carried - exact).cwiseAbs().maxCoeff(), 1e-11 * exact.cwiseAbs().maxCoeff());
  }
  // Shared nodes are copied, not re-evaluated.
  const auto four = line_on(coarse, refined_sections(coarse.sections(), 4));
  const Eigen::VectorXd carried = prolong_state(coarse, q, *four);
  EXPECT_EQ(carried.segment<6>(6 * 4), q.segment<6>(6 * 1));
  // A mesh of another length is refused by name.
  std::vector<line::HermiteSection> other = coarse.sections();
  other[0].length += 1.0;
  EXPECT_THROW(prolong_state(coarse, q, *line_on(coarse, other)), InputError);
}

TEST(HermiteMesh, ExplicitElementLengthsAreValidatedByName) {
  std::vector<line::HermiteSection> sections = test::gomex80_lazy_wave(2, 1, 1).sections();
  sections[0].element_lengths = {30.0, 30.0};  // sums to 60, not 68.114
  try {
    (void)line::HermiteLine("line 7", sections, env::Environment{});
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("line 7, section 1"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("must sum to the section length"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace cabledyn::statics
