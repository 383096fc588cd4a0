// Verification: the static pose of a free Rigid6 body on three lines (spec "Rigid-body initial
// condition"), against an independent solve: the three closed-form elastic catenaries
// (math/catenary, verified in catenary_test.cpp) pulling at the attachment points of a pose
// (r, R), with the body's weight, buoyancy, waterplane restoring (-C33 dz; -C44 tau_1 h_1 -
// C55 tau_2 h_2 written here from the spec) and an EXTERNAL LOADS force, balanced in force and
// moment by Newton on the six pose unknowns. The finite-element pose converges to it at second
// order in the element length, and the model's own balance (its line-end forces plus the body
// loads evaluated here) closes to 1e-6 of the force scale.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

#include "cabledyn_core/math/catenary.hpp"
#include "cabledyn_core/math/rotation.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/line_fixtures.hpp"

namespace cabledyn::model {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665;
constexpr double kMass = 8.0e5, kVolume = 900.0, kC33 = 3.0e6, kC44 = 4.0e8, kC55 = 5.0e8;
constexpr double kLength = 110.0;
const Eigen::Vector3d kThrust(4.0e5, 1.5e5, 0.0);
constexpr double kLinearMass = 80.0, kDiameter = 0.1, kEA = 8.0e8;

const Eigen::Vector3d kOffsets[3] = {{12.0, 0.0, -5.0}, {-6.0, 10.392, -5.0}, {-6.0, -10.392, -5.0}};
const Eigen::Vector3d kAnchors[3] = {{90.0, 0.0, -60.0}, {-45.0, 77.94, -60.0}, {-45.0, -77.94, -60.0}};

object::RigidBodyParams body_params() {
  object::RigidBodyParams p;
  p.mass = kMass;
  p.inertia = {1e8, 1e8, 2e8};
  p.volume = kVolume;
  p.c33 = kC33;
  p.c44 = kC44;
  p.c55 = kC55;
  p.external.push_back({false, kThrust, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  return p;
}

ModelSpec body_spec(int segments) {
  ModelSpec spec;
  spec.environment.water_density = kRho;
  spec.environment.gravity = kG;
  BodySpec body;
  body.id = 1;
  body.motion = std::make_shared<object::HeldPose>(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  body.free = FreeBodySpec{body_params(), true, true, false};
  spec.bodies.push_back(body);
  for (int k = 0; k < 3; ++k) {
    PointSpec fairlead{k + 1, PointKind::kBody, kOffsets[k], 0};
    fairlead.body = 1;
    spec.points.push_back(fairlead);
    spec.points.push_back({k + 11, PointKind::kFixed, kAnchors[k], 0});
    spec.lines.push_back({k + 1, k + 1, k + 11, {{test::line_type(kDiameter, kLinearMass, kEA), kLength, segments}},
                          false, false, 0});
  }
  return spec;
}

// Force the closed-form catenary exerts on its fairlead at `fairlead` (global).
Eigen::Vector3d catenary_pull(const Eigen::Vector3d& fairlead, const Eigen::Vector3d& anchor) {
  const double w = (kLinearMass - kRho * 0.25 * M_PI * kDiameter * kDiameter) * kG;
  math::CatenaryProblem problem;
  problem.segments = {{kLength, kEA, w}};
  const Eigen::Vector2d horizontal = (fairlead - anchor).head<2>();
  problem.horizontal_span = horizontal.norm();
  problem.vertical_rise = fairlead.z() - anchor.z();
  const math::CatenarySolution solution = math::solve_catenary(problem);
  const Eigen::Vector2d e = horizontal / horizontal.norm();
  return {solution.fairlead_force.x * e.x(), solution.fairlead_force.x * e.y(), solution.fairlead_force.z};
}

// The body's own static loads, from the spec's statement (deck pose: origin, level).
Eigen::Matrix<double, 6, 1> own_loads(const Eigen::Vector3d& r, const Eigen::Matrix3d& R) {
  Eigen::Matrix<double, 6, 1> out = Eigen::Matrix<double, 6, 1>::Zero();
  out.head<3>() = kThrust;
  out.z() += (kRho * kVolume - kMass) * kG - kC33 * r.z();
  const Eigen::Vector3d up = R.col(2);
  const double angle = std::acos(std::clamp(up.z(), -1.0, 1.0));
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(up);
  const Eigen::Vector3d tau = axis.norm() > 0.0 ? Eigen::Vector3d(axis.normalized() * angle) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d h1 = Eigen::Vector3d(R(0, 0), R(1, 0), 0.0).normalized();
  const Eigen::Vector3d h2 = Eigen::Vector3d::UnitZ().cross(h1);
  out.tail<3>() = -kC44 * tau.dot(h1) * h1 - kC55 * tau.dot(h2) * h2;
  return out;
}

Eigen::Matrix<double, 6, 1> closed_form_residual(const Eigen::Matrix<double, 6, 1>& x) {
  const Eigen::Vector3d r = x.head<3>();
  const Eigen::Matrix3d R = math::so3_exp(x.tail<3>());
  Eigen::Matrix<double, 6, 1> residual = own_loads(r, R);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d arm = R * kOffsets[k];
    const Eigen::Vector3d f = catenary_pull(r + arm, kAnchors[k]);
    residual.head<3>() += f;
    residual.tail<3>() += arm.cross(f);
  }
  return residual;
}

Eigen::Matrix<double, 6, 1> closed_form_pose() {
  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Eigen::Matrix<double, 6, 1> r = closed_form_residual(x);
    if (r.norm() < 1e-7) break;
    Eigen::Matrix<double, 6, 6> j;
    for (int k = 0; k < 6; ++k) {
      const double h = k < 3 ? 1e-6 : 1e-8;
      Eigen::Matrix<double, 6, 1> plus = x, minus = x;
      plus[k] += h;
      minus[k] -= h;
      j.col(k) = (closed_form_residual(plus) - closed_form_residual(minus)) / (2 * h);
    }
    x -= j.fullPivLu().solve(r);
  }
  return x;
}

struct Solved {
  Eigen::Vector3d position;
  Eigen::Vector3d rotation;  // log R
};

Solved solved_pose(int segments) {
  Model model(body_spec(segments));
  model.solve_statics();
  const object::RigidMotion& m = model.bodies()[0].motion;
  // The model's balance: its line-end forces on the fairleads and the body loads above.
  Eigen::Matrix<double, 6, 1> balance = own_loads(m.position, m.rotation);
  double scale = kMass * kG;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d f = model.lines()[k].end_force.head<3>();
    const Eigen::Vector3d arm = model.points()[model.point_index(k + 1)].motion.position - m.position;
    balance.head<3>() += f;
    balance.tail<3>() += arm.cross(f);
    scale = std::max(scale, f.norm());
  }
  const double arm_scale = kOffsets[0].norm();
  EXPECT_LT(balance.head<3>().lpNorm<Eigen::Infinity>(), 1e-6 * scale) << segments << " segments";
  EXPECT_LT(balance.tail<3>().lpNorm<Eigen::Infinity>() / arm_scale, 1e-6 * scale) << segments << " segments";
  return {m.position, math::so3_log(m.rotation)};
}

TEST(Rigid6Statics, PoseOnThreeLinesConvergesToTheClosedFormCatenaries) {
  const Eigen::Matrix<double, 6, 1> exact = closed_form_pose();
  const Solved coarse = solved_pose(20), fine = solved_pose(40);
  const double coarse_error = (coarse.position - exact.head<3>()).norm();
  const double fine_error = (fine.position - exact.head<3>()).norm();
  const double coarse_turn = (coarse.rotation - exact.tail<3>()).norm();
  const double fine_turn = (fine.rotation - exact.tail<3>()).norm();
  const Eigen::Vector3d extrapolated = (4.0 * fine.position - coarse.position) / 3.0;
  std::printf("body statics: closed form r = (%.6f, %.6f, %.6f) m, theta = (%.3e, %.3e, %.3e) rad; position errors "
              "%.3e (20), %.3e (40) m, order %.3f; rotation errors %.3e %.3e rad; extrapolated %.3e m\n",
              exact[0], exact[1], exact[2], exact[3], exact[4], exact[5], coarse_error, fine_error,
              std::log2(coarse_error / fine_error), coarse_turn, fine_turn, (extrapolated - exact.head<3>()).norm());
  EXPECT_GT(exact.head<2>().norm(), 1.0);  // the thrust moves the body: the test can fail
  EXPECT_NEAR(std::log2(coarse_error / fine_error), 2.0, 0.25);
  EXPECT_LT(fine_turn, 1e-3 * exact.tail<3>().norm() + 1e-6);
  EXPECT_LT((extrapolated - exact.head<3>()).norm(), 0.1 * fine_error);
}

}  // namespace
}  // namespace cabledyn::model
