// The rotational spring of a Hermite line end against finite differences of its own energy,
// and the Rigid end's reduced coordinates (line/hermite_dof_map) against the dense reduction
// T^T K T. spec: "End connections (Hermite lines)".
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/line/hermite_dof_map.hpp"
#include "cabledyn_core/line/hermite_end_connection.hpp"

namespace cabledyn::line {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// A tangent of magnitude `length` at `angle` from the unit d, turned about d by `spin`.
Vector3d tangent_at(const Vector3d& d, double angle, double spin, double length) {
  const Vector3d normal = d.unitOrthogonal();
  const Vector3d binormal = d.cross(normal);
  const Vector3d across = std::cos(spin) * normal + std::sin(spin) * binormal;
  return length * (std::cos(angle) * d + std::sin(angle) * across);
}

TEST(HermiteEndConnection, SpringAngleEnergyAndMomentAreTheDefinitions) {
  const Vector3d d = Vector3d(1.0, 2.0, -2.0).normalized();
  const Vector3d m = tangent_at(d, 0.3, 1.1, 1.02);
  const RotationalSpring spring = evaluate_rotational_spring(250.0, m, d);
  EXPECT_NEAR(spring.angle, 0.3, 1e-14);
  EXPECT_NEAR(spring.energy, 0.5 * 250.0 * 0.09, 1e-12);
  // The gradient is normal to m (the spring does not touch the stretch) and its moment
  // m x dU/dm has the magnitude k theta about the axis d x m.
  EXPECT_NEAR(spring.gradient.dot(m), 0.0, 1e-12);
  const Vector3d moment = m.cross(spring.gradient);
  EXPECT_NEAR(moment.norm(), 250.0 * 0.3, 1e-11);
  EXPECT_NEAR(moment.normalized().dot(d.cross(m).normalized()), 1.0, 1e-12);
}

TEST(HermiteEndConnection, SpringGradientAndHessianMatchFiniteDifferences) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (double angle : {0.0, 1e-7, 3e-5, 0.01, 0.4, 1.5, 2.6}) {
    for (int trial = 0; trial < 4; ++trial) {
      const Vector3d d = Vector3d(unit(random), unit(random), unit(random)).normalized();
      const Vector3d m = tangent_at(d, angle, 3.0 * unit(random), 1.0 + 0.1 * unit(random));
      const double k = 1.0e3;
      const RotationalSpring spring = evaluate_rotational_spring(k, m, d);
      const double h = 1e-6;
      Vector3d gradient;
      Matrix3d hessian;
      for (int j = 0; j < 3; ++j) {
        Vector3d plus = m, minus = m;
        plus[j] += h;
        minus[j] -= h;
        const RotationalSpring up = evaluate_rotational_spring(k, plus, d);
        const RotationalSpring down = evaluate_rotational_spring(k, minus, d);
        gradient[j] = (up.energy - down.energy) / (2 * h);
        hessian.col(j) = (up.gradient - down.gradient) / (2 * h);
      }
      const double g_scale = std::max(spring.gradient.norm(), 1e-3 * k);
      EXPECT_LT((gradient - spring.gradient).norm(), 1e-7 * g_scale) << "angle " << angle;
      EXPECT_LT((hessian - spring.hessian).norm(), 1e-6 * spring.hessian.norm()) << "angle " << angle;
      EXPECT_LT((spring.hessian - spring.hessian.transpose()).norm(), 1e-12 * spring.hessian.norm());
    }
  }
}

TEST(HermiteEndConnection, SpringRefusesATangentAgainstItsDirection) {
  const Vector3d d = Vector3d::UnitX();
  EXPECT_THROW(evaluate_rotational_spring(1.0, -d, d), AdmissibilityError);
  EXPECT_THROW(evaluate_rotational_spring(1.0, Vector3d::Zero(), d), AdmissibilityError);
}

TEST(HermiteEndConnection, RigidEndReducesTheTangentToOneCoordinateAlongItsRay) {
  // Two elements (3 nodes, 18 DOFs), End A Rigid along d, both end positions held.
  HermiteEndConnections connections;
  connections.a.kind = HermiteEndKind::kRigid;
  connections.a.direction = Vector3d(0.3, -0.4, 0.5);
  HermiteDofMap map(3, true, true, connections, "test");
  const Vector3d d = connections.a.direction.normalized();
  EXPECT_EQ(map.free_count(), 18 - 6 - 2);
  EXPECT_TRUE(map.is_rigid_tangent(3) && map.is_rigid_tangent(5) && !map.is_rigid_tangent(9));
  // A random symmetric element block reduced through the map equals T^T B T assembled densely.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Mat12 block;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) block(i, j) = unit(random);
  block = (block + block.transpose()).eval();
  math::BandMatrix tangent(map.free_count(), 11, 11);
  tangent.zero();
  map.add_element_block(tangent, block, 0);
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(12, map.free_count());  // element DOF -> free coordinate
  for (int k = 0; k < 12; ++k) {
    const int index = map.index()[k];
    if (index < 0) continue;
    if (map.is_rigid_tangent(k)) T.block(3, index, 3, 1) = d;
    else T(k, index) = 1.0;
  }
  const Eigen::MatrixXd dense = T.transpose() * block * T;
  for (int i = 0; i < map.free_count(); ++i)
    for (int j = 0; j < map.free_count(); ++j)
      if (std::abs(i - j) <= 11) {
        EXPECT_NEAR(tangent.get(i, j), dense(i, j), 1e-13) << i << "," << j;
      }
  // gather/add_scaled are T^T and T; project puts m on the ray at its magnitude.
  Eigen::VectorXd full = Eigen::VectorXd::Random(18), reduced(map.free_count());
  map.gather(full, reduced);
  EXPECT_NEAR(reduced[map.index()[3]], d.dot(full.segment<3>(3)), 1e-15);
  Eigen::VectorXd q = Eigen::VectorXd::Random(18);
  map.project(q);
  EXPECT_LT(q.segment<3>(3).cross(d).norm(), 1e-15);
  const Vector3d before = q.segment<3>(3);
  map.add_scaled(reduced, 0.5, q);
  EXPECT_LT(q.segment<3>(3).cross(d).norm(), 1e-15);
  EXPECT_NEAR((q.segment<3>(3) - before).dot(d), 0.5 * reduced[map.index()[3]], 1e-15);
}

TEST(HermiteEndConnection, MapRefusesZeroDirectionsAndNegativeStiffness) {
  HermiteEndConnections connections;
  connections.b.kind = HermiteEndKind::kRigid;
  connections.b.direction = Vector3d::Zero();
  EXPECT_THROW(HermiteDofMap(4, true, true, connections, "L1"), InputError);
  connections.b.kind = HermiteEndKind::kSpring;
  connections.b.direction = Vector3d::UnitX();
  connections.b.stiffness = -1.0;
  EXPECT_THROW(HermiteDofMap(4, true, true, connections, "L1"), InputError);
}

}  // namespace
}  // namespace cabledyn::line
