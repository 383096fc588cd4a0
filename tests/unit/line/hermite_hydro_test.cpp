// Morison loads on the cubic-Hermite element against closed forms (a straight element in
// uniform normal and axial flow: the drag per deformed length times the exact integrals of the
// shapes), central differences of the loads in q and v at bent states, and the total added mass.
#include "cabledyn_core/line/hermite_hydro.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace cabledyn::line {
namespace {

using Eigen::Vector3d;
constexpr double kRho = 1025.0;

load::HydroCoefficients coefficients() { return {0.2, 1.2, 0.08, 1.0, 0.1}; }

Vec12 straight(const Vector3d& t, double L0, double stretch) {
  Vec12 q;
  q << Vector3d(1, 2, -30), stretch * t, Vector3d(1, 2, -30) + stretch * L0 * t, stretch * t;
  return q;
}

std::array<env::FluidSample, kHermiteHydroPoints> uniform(const Vector3d& velocity, const Vector3d& acceleration) {
  std::array<env::FluidSample, kHermiteHydroPoints> fluid;
  for (auto& sample : fluid) {
    sample.velocity = velocity;
    sample.acceleration = acceleration;
  }
  return fluid;
}

TEST(HermiteHydro, StraightElementInNormalAndAxialFlowHasTheClosedFormDrag) {
  const load::HydroCoefficients c = coefficients();
  const double L0 = 2.0, stretch = 1.002;
  const Vector3d t = Vector3d(1, 1, 0).normalized();
  const Vec12 q = straight(t, L0, stretch);
  const double deformed = stretch * L0;
  for (const Vector3d& u : {Vector3d(0, 0, 1.3), Vector3d(0.9 * t)}) {
    const bool normal = std::abs(u.dot(t)) < 1e-12;
    const double coefficient = normal ? 0.5 * kRho * c.diameter * c.cd_normal
                                      : 0.5 * kRho * std::numbers::pi * c.diameter * c.cd_tangential;
    const Vector3d f = coefficient * u.norm() * u;  // per deformed length
    const HermiteHydroLoads loads = evaluate_hermite_hydro(c, kRho, L0, q, Vec12::Zero(), uniform(u, Vector3d::Zero()));
    // int H1 = int H3 = 1/2, int H2 = L0/12, int H4 = -L0/12 (exact with three points).
    EXPECT_LE((loads.force.segment<3>(0) - 0.5 * deformed * f).norm(), 1e-12 * f.norm() * deformed);
    EXPECT_LE((loads.force.segment<3>(6) - 0.5 * deformed * f).norm(), 1e-12 * f.norm() * deformed);
    EXPECT_LE((loads.force.segment<3>(3) - deformed * L0 / 12 * f).norm(), 1e-12 * f.norm() * deformed * L0);
    EXPECT_LE((loads.force.segment<3>(9) + deformed * L0 / 12 * f).norm(), 1e-12 * f.norm() * deformed * L0);
  }
}

TEST(HermiteHydro, FluidInertiaAndAddedMassOfAStraightElement) {
  const load::HydroCoefficients c = coefficients();
  const double L0 = 1.5, area = 0.25 * std::numbers::pi * c.diameter * c.diameter;
  const Vector3d t = Vector3d::UnitX();
  const Vec12 q = straight(t, L0, 1.0);
  const Vector3d a_fluid(0.3, 0.0, -0.7);
  const HermiteHydroLoads loads = evaluate_hermite_hydro(c, kRho, L0, q, Vec12::Zero(), uniform(Vector3d::Zero(), a_fluid));
  const Vector3d per_length = kRho * area * Vector3d((1 + c.ca_tangential) * a_fluid.x(), 0.0, (1 + c.ca_normal) * a_fluid.z());
  EXPECT_LE((loads.force.segment<3>(0) + loads.force.segment<3>(6) - L0 * per_length).norm(), 1e-12 * per_length.norm());
  // The translational added mass sums to rho A Ca L per direction (H1 + H3 = 1).
  const Mat12 added = hermite_added_mass(c, kRho, L0, q, uniform(Vector3d::Zero(), Vector3d::Zero()));
  double normal_total = 0.0, axial_total = 0.0;
  for (int i : {0, 6})
    for (int j : {0, 6}) {
      normal_total += added(i + 2, j + 2);
      axial_total += added(i, j);
    }
  EXPECT_NEAR(normal_total, kRho * area * c.ca_normal * L0, 1e-12 * normal_total);
  EXPECT_NEAR(axial_total, kRho * area * c.ca_tangential * L0, 1e-12 * axial_total);
  EXPECT_LE((added - added.transpose()).norm(), 1e-12 * added.norm());
}

TEST(HermiteHydro, DerivativesMatchCentralDifferences) {
  const load::HydroCoefficients c = coefficients();
  const double L0 = 2.5;
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 12; ++k) {
    const Vector3d axis = Vector3d(u(gen), u(gen), u(gen)).normalized();
    const Vector3d kick = Vector3d(u(gen), u(gen), u(gen)).cross(axis).normalized();
    Vec12 q, v;
    q << Vector3d(0, 0, -50), (axis + 0.4 * kick).normalized(), Vector3d(0, 0, -50) + L0 * axis,
        (axis - 0.3 * kick).normalized();
    for (int i = 0; i < 12; ++i) v[i] = 0.5 * u(gen);
    std::array<env::FluidSample, kHermiteHydroPoints> fluid;
    for (auto& sample : fluid) {
      sample.velocity = Vector3d(u(gen), u(gen), u(gen));
      sample.acceleration = Vector3d(u(gen), u(gen), u(gen));
    }
    const HermiteHydroLoads loads = evaluate_hermite_hydro(c, kRho, L0, q, v, fluid);
    Mat12 dq, dv;
    for (int j = 0; j < 12; ++j) {
      const double h = 1e-6;
      Vec12 qp = q, qm = q, vp = v, vm = v;
      qp[j] += h;
      qm[j] -= h;
      vp[j] += h;
      vm[j] -= h;
      dq.col(j) = (evaluate_hermite_hydro(c, kRho, L0, qp, v, fluid).force -
                   evaluate_hermite_hydro(c, kRho, L0, qm, v, fluid).force) / (2 * h);
      dv.col(j) = (evaluate_hermite_hydro(c, kRho, L0, q, vp, fluid).force -
                   evaluate_hermite_hydro(c, kRho, L0, q, vm, fluid).force) / (2 * h);
    }
    EXPECT_LE((loads.d_force_dq - dq).norm(), 1e-6 * std::max(1.0, dq.norm())) << "state " << k;
    EXPECT_LE((loads.d_force_dv - dv).norm(), 1e-6 * std::max(1.0, dv.norm())) << "state " << k;
  }
}

TEST(HermiteHydro, AGaussPointAboveTheSurfaceCarriesNoLoad) {
  const load::HydroCoefficients c = coefficients();
  Vec12 q = straight(Vector3d::UnitX(), 2.0, 1.0);
  auto fluid = uniform(Vector3d(0, 0, 2.0), Vector3d(0, 0, 1.0));
  for (auto& sample : fluid) sample.surface_z = -40.0;  // the element at z = -30 is dry
  EXPECT_EQ(evaluate_hermite_hydro(c, kRho, 2.0, q, Vec12::Zero(), fluid).force.norm(), 0.0);
  EXPECT_EQ(hermite_added_mass(c, kRho, 2.0, q, fluid).norm(), 0.0);
}

}  // namespace
}  // namespace cabledyn::line
