// Unit: a free Rigid6 body's own loads and mass matrix (object/rigid_body), each against an
// independent statement of the same physics:
//  * the equivalent-sphere wetted fraction is 0 dry, 1 submerged, 1/2 at the centre, and equals
//    the spherical-cap volume over the sphere's computed by quadrature;
//  * the mass matrix about the reference point gives the kinetic energy of the CG motion,
//    1/2 xi^T M xi = 1/2 m |v + w x c|^2 + 1/2 w^T I_cg w, for random twists and offsets;
//  * the velocity terms are the rate of the momentum about the reference point at fixed
//    twist acceleration (central differences of the CG form along the rotation);
//  * the hydrostatic restoring is heading-free: a roll phi about the body x axis gives
//    -C44 phi along that axis whatever the yaw; a pure yaw gives none;
//  * EXTERNAL LOADS in body axes equal the global row rotated; the damping derivative matches
//    central differences.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/rotation.hpp"
#include "cabledyn_core/object/rigid_body.hpp"

namespace cabledyn::object {
namespace {

RigidBodyParams sample_body() {
  RigidBodyParams p;
  p.mass = 2.0e4;
  p.inertia = {3.0e5, 4.0e5, 5.0e5};
  p.center_of_gravity = {0.3, -0.2, -1.5};
  p.volume = 25.0;
  p.drag_area = 10.0;
  p.added_mass_coefficient = 0.5;
  return p;
}

TEST(RigidBodyLoads, SphereWettedFractionIsTheCapVolume) {
  const double volume = 10.0;
  const double r = std::cbrt(3.0 * volume / (4.0 * std::numbers::pi));
  EXPECT_EQ(sphere_wetted_fraction(volume, 5.0, 0.0), 0.0);
  EXPECT_NEAR(sphere_wetted_fraction(volume, -5.0, 0.0), 1.0, 1e-15);
  EXPECT_NEAR(sphere_wetted_fraction(volume, 0.0, 0.0), 0.5, 1e-15);
  // The volume below z = eta of a sphere of radius r centred at z_b, by the midpoint rule in z.
  for (const double z_b : {-0.7 * r, -0.2 * r, 0.4 * r, 0.9 * r}) {
    const int n = 20000;
    double wet = 0.0;
    for (int k = 0; k < n; ++k) {
      const double z = z_b - r + (k + 0.5) * 2.0 * r / n;
      if (z < 0.0) wet += std::numbers::pi * (r * r - (z - z_b) * (z - z_b)) * 2.0 * r / n;
    }
    EXPECT_NEAR(sphere_wetted_fraction(volume, z_b, 0.0), wet / volume, 1e-6) << "z_b " << z_b;
  }
}

TEST(RigidBodyMass, MassMatrixGivesTheKineticEnergyOfTheCgMotion) {
  const RigidBodyParams p = sample_body();
  std::srand(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Matrix3d R = math::so3_exp(Eigen::Vector3d::Random());
    const Eigen::Vector3d v = Eigen::Vector3d::Random(), w = Eigen::Vector3d::Random();
    Vector6 xi;
    xi << v, w;
    const Eigen::Vector3d c = R * p.center_of_gravity;
    const Eigen::Matrix3d inertia = R * p.inertia.asDiagonal() * R.transpose();
    const double expected = 0.5 * p.mass * (v + w.cross(c)).squaredNorm() + 0.5 * w.dot(inertia * w);
    const double energy = 0.5 * xi.dot(body_mass_matrix(p, R) * xi);
    EXPECT_NEAR(energy, expected, 1e-12 * expected);
  }
}

TEST(RigidBodyMass, VelocityTermsAreTheMomentumRateAtZeroAcceleration) {
  // Momentum about the (unaccelerated, fixed) reference point: p = m (v + w x c), h = c x p_cg
  // + I_cg w. With a = alpha = 0 the body turns at constant w, c' = w x c, I_cg' = [w]x I - I [w]x,
  // so F = dp/dt and M = dh/dt; the velocity terms are their negatives.
  const RigidBodyParams p = sample_body();
  const Eigen::Vector3d w(0.3, -0.5, 0.8);
  const Eigen::Matrix3d R0 = math::so3_exp(Eigen::Vector3d(0.2, 0.1, -0.4));
  const auto momentum = [&](double t) {
    const Eigen::Matrix3d R = math::so3_exp(w * t) * R0;
    const Eigen::Vector3d c = R * p.center_of_gravity;
    const Eigen::Vector3d linear = p.mass * w.cross(c);  // v = 0 at the reference point
    Vector6 out;
    out << linear, c.cross(linear) + R * p.inertia.asDiagonal() * R.transpose() * w;
    return out;
  };
  const double h = 1e-5;
  const Vector6 rate = (momentum(h) - momentum(-h)) / (2.0 * h);
  const Vector6 terms = body_velocity_terms(p, R0, w);
  EXPECT_LT((terms + rate).norm(), 1e-6 * rate.norm());
}

TEST(RigidBodyLoads, RestoringMomentDoesNotDependOnTheHeading) {
  RigidBodyParams p;
  p.mass = 1.0;
  p.inertia = {1.0, 1.0, 1.0};
  p.c33 = 1.0e6;
  p.c44 = 2.0e9;
  p.c55 = 3.0e9;
  env::Environment environment;
  environment.water_density = 0.0;
  const double phi = 0.01;
  for (const double yaw : {0.0, 0.7, 2.5}) {
    BodyPose pose;
    const Eigen::Matrix3d heading = math::rotation_z(yaw);
    pose.rotation = heading * math::rotation_x(phi);  // roll about the body x axis
    const BodyLoads roll = evaluate_body_loads(p, environment, pose, {});
    const Eigen::Vector3d x_axis = heading * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(roll.load.tail<3>().dot(x_axis), -p.c44 * phi, 1e-9 * p.c44 * phi) << "yaw " << yaw;
    EXPECT_LT((roll.load.tail<3>() - roll.load.tail<3>().dot(x_axis) * x_axis).norm(), 1e-6 * p.c44 * phi);
    pose.rotation = heading * math::rotation_y(phi);  // pitch about the body y axis
    const BodyLoads pitch = evaluate_body_loads(p, environment, pose, {});
    const Eigen::Vector3d y_axis = heading * Eigen::Vector3d::UnitY();
    EXPECT_NEAR(pitch.load.tail<3>().dot(y_axis), -p.c55 * phi, 1e-9 * p.c55 * phi);
    pose.rotation = heading;
    EXPECT_LT(evaluate_body_loads(p, environment, pose, {}).load.tail<3>().norm(), 1e-9);
  }
}

TEST(RigidBodyLoads, ExternalLoadsInBodyAxesAreTheGlobalRowRotated) {
  RigidBodyParams local = sample_body();
  local.volume = 0.0;
  local.drag_area = 0.0;
  local.external.push_back({true, {1.0e5, -2.0e4, 3.0e3}, {1.0e4, 2.0e4, 3.0e4}, {5.0e3, 6.0e3, 7.0e3}});
  env::Environment environment;
  BodyPose pose;
  pose.rotation = math::so3_exp(Eigen::Vector3d(0.1, -0.3, 1.2));
  pose.velocity = {0.4, -1.1, 0.25};
  const BodyLoads in_body = evaluate_body_loads(local, environment, pose, {});
  // The same row in global axes, from the body-axes velocity by hand.
  const Eigen::Vector3d vb = pose.rotation.transpose() * pose.velocity;
  const ExternalLoadParams& e = local.external.front();
  Eigen::Vector3d fb;
  for (int k = 0; k < 3; ++k)
    fb[k] = e.force[k] - e.linear_damping[k] * vb[k] - e.quadratic_damping[k] * std::abs(vb[k]) * vb[k];
  RigidBodyParams bare = local;
  bare.external.clear();
  const BodyLoads none = evaluate_body_loads(bare, environment, pose, {});
  EXPECT_LT((in_body.load.head<3>() - none.load.head<3>() - pose.rotation * fb).norm(), 1e-9 * fb.norm());
  // d load / d v against central differences.
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    BodyPose plus = pose, minus = pose;
    plus.velocity[k] += h;
    minus.velocity[k] -= h;
    const Eigen::Vector3d column = (evaluate_body_loads(local, environment, plus, {}).load.head<3>() -
                                    evaluate_body_loads(local, environment, minus, {}).load.head<3>()) /
                                   (2.0 * h);
    EXPECT_LT((in_body.d_load_dv.block<3, 1>(0, k) - column).norm(), 1e-5 * column.norm());
  }
}

TEST(RigidBodyLoads, BadParametersAreRefusedByName) {
  RigidBodyParams p = sample_body();
  p.inertia.y() = 0.0;
  try {
    validate(p, "body 4");
    FAIL() << "a zero Iyy was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("body 4"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("Iyy"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace cabledyn::object
