// Verification: the static force balance of free points (spec "Static equilibrium", "Rigid-
// body initial condition"). A clump weight hung between two lines is compared with an
// independent solve of the two closed-form elastic catenaries (math/catenary, verified in
// catenary_test.cpp) balanced against the clump's net weight: the finite-element position
// converges to it at second order in the element length, and its Richardson extrapolation
// from two meshes agrees to 1e-6 m. A buoy on a stiff taut line in a current converges from a
// poor start (the curved-valley rule); the KINSOL fallback, forced, finds the same balance.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/env/current.hpp"
#include "cabledyn_core/math/catenary.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/line_fixtures.hpp"

namespace cabledyn::model {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665;

line::TensionLineType chain() { return test::line_type(0.1, 50.0, 5e8); }

const Eigen::Vector3d kLeft(-60.0, 0.0, -20.0), kRight(50.0, 0.0, -10.0);
constexpr double kLeftLength = 70.0, kRightLength = 60.0;
constexpr double kClumpMass = 5000.0, kClumpVolume = 0.5;

ModelSpec clump_spec(int segments) {
  ModelSpec spec;
  spec.environment.water_density = kRho;
  spec.environment.gravity = kG;
  spec.points.push_back({1, PointKind::kFixed, kLeft, 0});
  spec.points.push_back({2, PointKind::kFixed, kRight, 0});
  PointSpec clump{3, PointKind::kFree, {0.0, 0.0, -50.0}, 0};
  clump.params = {kClumpMass, kClumpVolume, 0.0, 0.0};
  spec.points.push_back(clump);
  spec.lines.push_back({1, 1, 3, {{chain(), kLeftLength, segments}}, false, false, 0});
  spec.lines.push_back({2, 2, 3, {{chain(), kRightLength, segments * 6 / 7}}, false, false, 0});
  return spec;
}

// Force the closed-form catenary of one line exerts on its lower end at `lower` (global).
Eigen::Vector3d catenary_pull(const Eigen::Vector3d& upper, double length, const Eigen::Vector3d& lower) {
  const double w = (50.0 - kRho * 0.25 * M_PI * 0.01) * kG;
  math::CatenaryProblem problem;
  problem.segments = {{length, 5e8, w}};
  const Eigen::Vector2d horizontal = (upper - lower).head<2>();
  problem.horizontal_span = horizontal.norm();
  problem.vertical_rise = upper.z() - lower.z();
  const math::CatenarySolution solution = math::solve_catenary(problem);
  const Eigen::Vector2d e = horizontal / horizontal.norm();
  return {solution.anchor_force.x * e.x(), solution.anchor_force.x * e.y(), solution.anchor_force.z};
}

// The independent balance: the two catenary pulls and the net weight, by Newton on (x, z).
Eigen::Vector3d closed_form_clump() {
  const double weight = (kClumpMass - kRho * kClumpVolume) * kG;
  const auto residual = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector3d c(p.x(), 0.0, p.y());
    const Eigen::Vector3d f = catenary_pull(kLeft, kLeftLength, c) + catenary_pull(kRight, kRightLength, c);
    return Eigen::Vector2d(f.x(), f.z() - weight);
  };
  Eigen::Vector2d p(0.0, -50.0);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Vector2d r = residual(p);
    if (r.norm() < 1e-9 * weight) break;
    Eigen::Matrix2d j;
    const double h = 1e-6;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d plus = p, minus = p;
      plus[k] += h;
      minus[k] -= h;
      j.col(k) = (residual(plus) - residual(minus)) / (2 * h);
    }
    p -= j.lu().solve(r);
  }
  return {p.x(), 0.0, p.y()};
}

Eigen::Vector3d solved_clump(int segments, std::string* solver = nullptr, int trust_iterations = 200) {
  ModelSpec spec = clump_spec(segments);
  spec.point_statics.trust_region_iterations = trust_iterations;
  Model model(spec);
  model.solve_statics();
  if (solver) *solver = model.point_statics_report().solver;
  EXPECT_LE(model.point_statics_report().residual_norm, 1e-9 * model.point_statics_report().force_scale);
  return model.points()[2].motion.position;
}

TEST(PointsStatics, ClumpWeightConvergesToTheClosedFormCatenariesAtSecondOrder) {
  const Eigen::Vector3d exact = closed_form_clump();
  const Eigen::Vector3d coarse = solved_clump(28), fine = solved_clump(56);
  const double coarse_error = (coarse - exact).norm(), fine_error = (fine - exact).norm();
  const Eigen::Vector3d extrapolated = (4.0 * fine - coarse) / 3.0;
  const double extrapolated_error = (extrapolated - exact).norm();
  RecordProperty("coarse_error_m", std::to_string(coarse_error));
  RecordProperty("fine_error_m", std::to_string(fine_error));
  RecordProperty("extrapolated_error_m", std::to_string(extrapolated_error));
  std::printf("clump: closed form (%.9f, %.9f); errors %.3e (28), %.3e (56), extrapolated %.3e m; order %.3f\n",
              exact.x(), exact.z(), coarse_error, fine_error, extrapolated_error,
              std::log2(coarse_error / fine_error));
  EXPECT_NEAR(std::log2(coarse_error / fine_error), 2.0, 0.2);
  EXPECT_LT(extrapolated_error, 1e-6);
  EXPECT_NEAR(fine.y(), 0.0, 1e-9);
}

TEST(PointsStatics, KinsolFallbackFindsTheTrustRegionBalance) {
  std::string trust_solver, kinsol_solver;
  const Eigen::Vector3d trust = solved_clump(14, &trust_solver);
  const Eigen::Vector3d kinsol = solved_clump(14, &kinsol_solver, 0);  // trust region skipped
  EXPECT_EQ(trust_solver, "trust-region Newton");
  EXPECT_EQ(kinsol_solver, "KINSOL");
  EXPECT_LT((trust - kinsol).norm(), 1e-6);
}

// A buoy on a stiff, nearly weightless taut line in a current leans on a sphere about the anchor.
ModelSpec buoy_spec(const Eigen::Vector3d& start) {
  ModelSpec spec;
  spec.environment.water_density = kRho;
  spec.environment.gravity = kG;
  spec.current = env::SteadyCurrent::uniform({1.0, 0.0, 0.0});
  spec.points.push_back({1, PointKind::kFixed, {0.0, 0.0, -100.0}, 0});
  PointSpec buoy{2, PointKind::kFree, start, 0};
  buoy.params = {1000.0, 10.0, 40.0, 1.0};
  spec.points.push_back(buoy);
  line::TensionLineType rope = test::line_type(0.1, 9.0, 1e10);
  spec.lines.push_back({1, 2, 1, {{rope, 80.0, 20}}, false, false, 0});
  return spec;
}

TEST(PointsStatics, BuoyOnATautLineConvergesFromAPoorStart) {
  Model good(buoy_spec({20.0, 0.0, -22.0}));
  good.solve_statics();
  Model poor(buoy_spec({60.0, 30.0, -90.0}));  // slack line, far off the sphere
  poor.solve_statics();
  const Eigen::Vector3d a = good.points()[1].motion.position, b = poor.points()[1].motion.position;
  std::printf("buoy: (%.9f, %.9f, %.9f), %d and %d iterations (%s)\n", b.x(), b.y(), b.z(),
              good.point_statics_report().iterations, poor.point_statics_report().iterations,
              poor.point_statics_report().solver.c_str());
  EXPECT_EQ(poor.point_statics_report().solver, "trust-region Newton");
  EXPECT_LT((a - b).norm(), 1e-6);
  EXPECT_GT(b.x(), 0.0);
  // The drag 1/2 rho CdA U^2 against the net buoyancy sets the lean of the (nearly straight) line.
  const double drag = 0.5 * kRho * 40.0, lift = (kRho * 10.0 - 1000.0) * kG;
  const Eigen::Vector3d chord = b - Eigen::Vector3d(0, 0, -100);
  EXPECT_NEAR(std::atan2(chord.x(), chord.z()), std::atan2(drag, lift), 2e-3);
}

// A clump hung straight down on a line whose chord starts exactly at its unstretched length: the
// bottom element is slack there, the force does not change over a dead band w L^2 / 2EA wide
// and both the analytic and the difference Jacobian are singular (this once hung the trust
// region). The balance is exact for the lumped line: each element's tension is the load below
// its midpoint, so the chord is L + (W L + w L^2 / 2) / EA, the continuous closed form.
ModelSpec hanging_spec(double start_below_length) {
  ModelSpec spec;
  spec.environment.water_density = kRho;
  spec.environment.gravity = kG;
  spec.points.push_back({1, PointKind::kFixed, {0.0, 0.0, -10.0}, 0});
  PointSpec clump{2, PointKind::kFree, {0.0, 0.0, -10.0 - 50.0 - start_below_length}, 0};
  clump.params = {1000.0, 0.0, 1.0, 1.0};
  spec.points.push_back(clump);
  spec.lines.push_back({1, 1, 2, {{test::line_type(0.05, 10.0, 1e8), 50.0, 20}}, false, false, 0});
  return spec;
}

TEST(PointsStatics, ClumpHungAtExactlyTheUnstretchedLengthFindsTheClosedFormStretch) {
  const double w = (10.0 - kRho * 0.25 * M_PI * 0.05 * 0.05) * kG, weight = 1000.0 * kG;
  const double exact_z = -10.0 - 50.0 - (weight * 50.0 + 0.5 * w * 50.0 * 50.0) / 1e8;
  for (const double start : {0.0, -0.5, 0.2}) {  // at the length, slack, overstretched
    Model model(hanging_spec(start));
    model.solve_statics();
    const Eigen::Vector3d p = model.points()[1].motion.position;
    std::printf("hanging clump from %+.1f m: z = %.9f (closed form %.9f), %d iterations (%s)\n", start, p.z(),
                exact_z, model.point_statics_report().iterations, model.point_statics_report().solver.c_str());
    EXPECT_EQ(model.point_statics_report().solver, "trust-region Newton");
    EXPECT_NEAR(p.z(), exact_z, 1e-9);
    EXPECT_NEAR(p.head<2>().norm(), 0.0, 1e-9);
  }
}

TEST(PointsStatics, UnconvergedBalanceNamesThePoint) {
  ModelSpec spec = buoy_spec({60.0, 30.0, -90.0});
  spec.point_statics.trust_region_iterations = 1;
  spec.point_statics.use_kinsol = false;
  Model model(spec);
  try {
    model.solve_statics();
    FAIL() << "no error";
  } catch (const ConvergenceError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("point 2: static force balance was not found", 0), 0u) << error.what();
  }
}

}  // namespace
}  // namespace cabledyn::model
