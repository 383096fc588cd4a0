// Unit: the loads of a free point: weight and buoyancy everywhere, Morison drag, fluid inertia
// and added mass only below the surface, and the drag's velocity derivative against central
// differences.
#include <gtest/gtest.h>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/object/point.hpp"

namespace cabledyn::object {
namespace {

const PointFluid kFluid{1025.0, 9.81};

TEST(PointLoad, WeightAndBuoyancyAreRhoVMinusMTimesG) {
  const PointParams params{2000.0, 0.5, 0.0, 0.0};
  const PointLoad load = evaluate_point_load(params, kFluid, {0, 0, -10}, Eigen::Vector3d::Zero(), {});
  EXPECT_DOUBLE_EQ(load.force.z(), (1025.0 * 0.5 - 2000.0) * 9.81);
  EXPECT_DOUBLE_EQ(load.force.x(), 0.0);
  EXPECT_DOUBLE_EQ(net_weight(params, kFluid), (2000.0 - 1025.0 * 0.5) * 9.81);
}

TEST(PointLoad, MorisonTermsActOnlyBelowTheSurface) {
  const PointParams params{100.0, 2.0, 3.0, 0.8};
  env::FluidSample sample;
  sample.velocity = {1.0, 0.0, 0.0};
  sample.acceleration = {0.0, 0.2, 0.0};
  const PointLoad wet = evaluate_point_load(params, kFluid, {0, 0, -1}, Eigen::Vector3d::Zero(), sample);
  EXPECT_DOUBLE_EQ(wet.force.x(), 0.5 * 1025.0 * 3.0 * 1.0);
  EXPECT_DOUBLE_EQ(wet.force.y(), 1025.0 * 2.0 * 1.8 * 0.2);
  EXPECT_DOUBLE_EQ(wet.added_mass, 1025.0 * 2.0 * 0.8);
  const PointLoad dry = evaluate_point_load(params, kFluid, {0, 0, 1}, Eigen::Vector3d::Zero(), sample);
  EXPECT_EQ(dry.force.x(), 0.0);
  EXPECT_EQ(dry.force.y(), 0.0);
  EXPECT_EQ(dry.added_mass, 0.0);
  EXPECT_DOUBLE_EQ(dry.force.z(), wet.force.z());
}

TEST(PointLoad, DragVelocityDerivativeMatchesCentralDifferences) {
  const PointParams params{10.0, 0.1, 2.5, 1.0};
  env::FluidSample sample;
  sample.velocity = {0.7, -0.3, 0.1};
  const Eigen::Vector3d x(0, 0, -5), v(0.2, 0.4, -0.6);
  const PointLoad load = evaluate_point_load(params, kFluid, x, v, sample);
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d plus = v, minus = v;
    plus[k] += h;
    minus[k] -= h;
    const Eigen::Vector3d difference = (evaluate_point_load(params, kFluid, x, plus, sample).force -
                                        evaluate_point_load(params, kFluid, x, minus, sample).force) / (2 * h);
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(load.d_force_dv(r, k), difference[r], 1e-6) << r << k;
  }
}

// The host's fields (C ABI UpdatePointFluidFields): the hydrodynamics take the host's density
// and its waterline (wetted at z <= waterline_z), weight and buoyancy keep the deck's rho_w.
TEST(PointLoad, HostFieldsTakeTheHostDensityAndWaterline) {
  const PointParams params{100.0, 2.0, 3.0, 0.8};
  env::FluidSample sample;
  sample.velocity = {1.0, 0.0, 0.0};
  sample.acceleration = {0.0, 0.2, 0.0};
  sample.surface_z = -1.0;
  const double rho = 1000.0;
  const Eigen::Vector3d velocity(0.25, 0.0, 0.0);
  const PointLoad wet = evaluate_host_point_load(params, kFluid, {0, 0, -1}, velocity, sample, rho);  // at the waterline
  EXPECT_DOUBLE_EQ(wet.force.x(), 0.5 * rho * 3.0 * 0.75 * 0.75);
  EXPECT_DOUBLE_EQ(wet.force.y(), rho * 2.0 * 1.8 * 0.2);
  EXPECT_DOUBLE_EQ(wet.force.z(), (1025.0 * 2.0 - 100.0) * 9.81);
  EXPECT_DOUBLE_EQ(wet.added_mass, rho * 2.0 * 0.8);
  EXPECT_DOUBLE_EQ(wet.d_force_dv(0, 0), -rho * 3.0 * 0.75);  // d/dv of 1/2 rho CdA |u - v| (u - v)
  const PointLoad dry = evaluate_host_point_load(params, kFluid, {0, 0, -0.999}, velocity, sample, rho);
  EXPECT_EQ(dry.force.x(), 0.0);
  EXPECT_EQ(dry.force.y(), 0.0);
  EXPECT_EQ(dry.added_mass, 0.0);
  EXPECT_DOUBLE_EQ(dry.force.z(), wet.force.z());
}

TEST(PointLoad, NegativePropertyIsAnInputErrorNamingThePoint) {
  try {
    validate({-1.0, 0.0, 0.0, 0.0}, "point 4");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "point 4: Mass must be finite and non-negative (value: -1)");
  }
}

}  // namespace
}  // namespace cabledyn::object
