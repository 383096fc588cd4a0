// Verification of the H -> 0 static seed on a seabed that keeps falling past the fairlead (spec
// "Static equilibrium" / "EI = 0 path", step 1): a grounded line longer than span plus rise whose
// anchor is uphill. The excess cannot lie slack on a frictionless slope: it slides down past the
// fairlead's foot and folds back, with zero tension at the fold. The closed-form facts checked on
// the equilibrium: the lowest tension is zero (to the solver tolerance) at a fold beyond the
// foot (in a slack element across the fold), and on both laid legs the tension grows up the
// slope by w sin(theta) per metre; the state is at rest in the march.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "cabledyn_core/dynamics/tension_line_stepper.hpp"
#include "cabledyn_core/statics/static_seeds.hpp"
#include "cabledyn_core/statics/tension_line_statics.hpp"
#include "support/line_fixtures.hpp"

namespace cabledyn {
namespace {

constexpr const char* kFolded = "H -> 0 limit folded down the slope past the fairlead";

// z = -100 + slope_x x on a grid that spans the line and the fold (bilinear: exactly planar).
std::shared_ptr<const env::BathymetryGrid> planar(double slope_x) {
  const std::vector<double> x{-150.0, 300.0, 900.0}, y{-200.0, 200.0};
  std::vector<double> z;
  for (int j = 0; j < 2; ++j)
    for (double xi : x) z.push_back(-100.0 + slope_x * xi);
  return std::make_shared<env::BathymetryGrid>(x, y, z);
}

line::TensionLine chain_on(std::shared_ptr<const env::BathymetryGrid> grid, double length, int elements) {
  env::Environment environment;
  environment.bathymetry = std::move(grid);
  return test::single_section_line(test::line_type(0.1, 80.0, 5.0e8, -0.5), length, elements, environment);
}

TEST(SeabedFoldSeed, ExcessSlidesDownTheSlopePastTheFairleadAndFoldsWithZeroTension) {
  // 600 m of chain from a fairlead 125 m above the floor beneath it, anchor 400 m away and 35 m
  // up a 5 degree slope: span plus rise is about 527 m, so about 73 m is excess.
  // 50 and 60 elements: on 60 the energy line search of the tension-only stages used to stall
  // beside the slack fold (its energy steps below round-off); the residual fallback converges it.
  for (const int elements : {50, 60}) {
  const double theta = 5.0 * M_PI / 180.0;
  const line::TensionLine line = chain_on(planar(-std::tan(theta)), 600.0, elements);
  const Eigen::Vector3d fairlead(400.0, 0.0, -10.0), anchor(0.0, 0.0, -100.0);

  std::vector<std::string> notes;
  const std::vector<statics::Seed> seeds = statics::static_seeds(line, fairlead, anchor, notes);
  bool folded_seed = false, slack_seed = false;
  for (const statics::Seed& seed : seeds) {
    folded_seed = folded_seed || seed.name == kFolded;
    slack_seed = slack_seed || seed.name == "H -> 0 limit";
  }
  EXPECT_TRUE(folded_seed);
  EXPECT_FALSE(slack_seed);  // a slope falling past the fairlead: no slack H -> 0 seed

  const auto result = statics::solve_tension_line_statics(line, fairlead, anchor, nullptr);
  const double w = line.elements()[0].submerged_weight, L0 = line.elements()[0].params.unstretched_length;
  const double step_expected = w * std::sin(theta) * L0;
  double lowest = 1e300, furthest = 0.0;
  int fold = -1;
  for (int e = 0; e < line.element_count(); ++e)
    if (result.element_tension[e] < lowest) lowest = result.element_tension[e], fold = e;
  for (int i = 0; i < line.node_count(); ++i) furthest = std::max(furthest, result.q[3 * i]);
  ASSERT_GT(fold, 3);
  ASSERT_LT(fold, line.element_count() - 7);
  // Tension steps on both laid legs next to the fold, each w sin(theta) L0 up the slope. The
  // lower leg is a long grounded run: its steps are held to 1e-8. The return leg between the
  // touchdown and the fold is short: its one step lies next to the touchdown, where the element
  // toward End A is not yet parallel to the slope (measured 8e-7 and 1.9e-6), held to 1e-5.
  const double upper = result.element_tension[fold - 2] - result.element_tension[fold - 1];
  const double upper_error = std::abs(upper / step_expected - 1.0);
  double worst = 0.0;
  for (int k = 1; k <= 5; ++k) {
    const double lower = result.element_tension[fold + k + 1] - result.element_tension[fold + k];
    worst = std::max(worst, std::abs(lower / step_expected - 1.0));
  }

  // At rest in the march: 50 s with the ends held.
  dynamics::TensionLineState state{result.q, Eigen::VectorXd::Zero(line.dof_count()),
                                   Eigen::VectorXd::Zero(line.dof_count()), result.friction_anchors};
  dynamics::TensionLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(0.4), {}, nullptr, true);
  const dynamics::EndMotions ends = test::ends_of(state);
  stepper.initialize(state, ends, 0.0);
  for (int step = 0; step < 500; ++step) ASSERT_TRUE(stepper.advance(state, 0.1 * step, 0.1, ends, ends).converged);
  const double moved = (state.q - result.q).lpNorm<Eigen::Infinity>();

  std::printf("fold past the fairlead, %d elements: seed [%s], stage [%s]; lowest tension %.3e N at element %d, %.2f m past the "
              "foot; steps %.4f N expected, lower leg worst %.1e, return leg %.1e; 50 s at rest: nodes moved %.1e m\n",
              elements, result.seed.c_str(), result.stage.c_str(), lowest, fold, furthest - fairlead.x(), step_expected, worst,
              upper_error, moved);
  EXPECT_GE(lowest, 0.0);
  EXPECT_LT(lowest, 1e-6 * result.end_force.head<3>().norm());
  EXPECT_GT(furthest - fairlead.x(), 10.0);  // the fold lies down the slope, past the foot
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(upper_error, 1e-5);
  EXPECT_LT(moved, 1e-6);
  }
}

}  // namespace
}  // namespace cabledyn
