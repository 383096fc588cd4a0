// Verification: the prescribed vessel's kinematics (spec "Prescribed vessel motion").
//  * Central differences (Richardson-extrapolated) of the carried points' positions reproduce
//    their velocities, and of the velocities their accelerations, to 1e-8, for the RAO motion
//    inside and after the ramp and for the vesselMotion record between its rows.
//  * The record's interpolant passes exactly through the rows, and its omega is the rotation's
//    own rate: (dR/dt) R^T = hat(omega) by differences.
//  * The RAO motion spectrum is S_xi = A^2 S_eta component by component: on a sea of
//    commensurate components the DFT of each DOF's history, bin by bin, equals the tabulated
//    RAO amplitude squared times the DFT of the wave elevation at vesselRef, each component at
//    its own heading.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/env/airy_wave.hpp"
#include "cabledyn_core/env/dispersion.hpp"
#include "cabledyn_core/math/euler_angles.hpp"
#include "cabledyn_core/math/rotation.hpp"
#include "cabledyn_core/object/vessel_rao.hpp"
#include "cabledyn_core/object/vessel_record.hpp"

namespace cabledyn::object {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDepth = 200.0, kGravity = 9.80665;

// Richardson-extrapolated central difference of f at t.
template <class F>
Eigen::Vector3d derivative(F f, double t, double h) {
  const Eigen::Vector3d d1 = (f(t + h) - f(t - h)) / (2 * h);
  const Eigen::Vector3d d2 = (f(t + h / 2) - f(t - h / 2)) / h;
  return (4 * d2 - d1) / 3;
}

// Checks v = dx/dt and a = dv/dt for points carried at a few offsets, at the given times.
void expect_consistent(const RigidMotionSource& vessel, const std::vector<double>& times, double tolerance) {
  const std::vector<Eigen::Vector3d> offsets{{0, 0, 0}, {40.0, -25.0, -12.0}, {-60.0, 10.0, 5.0}};
  for (const Eigen::Vector3d& p : offsets)
    for (const double t : times) {
      const CarriedPoint point = carry(vessel.at(t), p);
      const auto x = [&](double s) { return carry(vessel.at(s), p).position; };
      const auto v = [&](double s) { return carry(vessel.at(s), p).velocity; };
      const double h = 1e-3;
      EXPECT_LT((derivative(x, t, h) - point.velocity).norm(), tolerance) << "t = " << t << " p = " << p.transpose();
      EXPECT_LT((derivative(v, t, h) - point.acceleration).norm(), tolerance) << "t = " << t << " p = " << p.transpose();
    }
}

RaoBlock rao_block(double heading) {
  RaoBlock b;
  b.heading_deg = heading;
  const double deg = kPi / 180.0;
  for (double period : {4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 20.0}) {
    b.periods.push_back(period);
    const double c = std::cos(heading * deg), s = std::sin(heading * deg), q = period / 20.0;
    RaoValues v;
    v[0] = std::polar(0.8 * q * std::abs(c) + 0.01, 90.0 * deg);
    v[1] = std::polar(0.8 * q * std::abs(s) + 0.01, 80.0 * deg);
    v[2] = std::polar(0.2 + 0.9 * q, (10.0 + heading / 10.0) * deg);
    v[3] = std::polar(2.0 * q * std::abs(s) * deg + 1e-4, 200.0 * deg);
    v[4] = std::polar(1.5 * q * std::abs(c) * deg + 1e-4, 270.0 * deg);
    v[5] = std::polar(0.3 * q * deg, (45.0 + period) * deg);
    b.values.push_back(v);
  }
  return b;
}

RaoTable sample_table() {
  std::vector<RaoBlock> blocks;
  for (int h = 0; h <= 330; h += 30) blocks.push_back(rao_block(h));
  return RaoTable(blocks);
}

std::vector<RaoWave> waves_of(const std::vector<env::WaveComponent>& components) {
  std::vector<RaoWave> out;
  for (const env::WaveComponent& c : components)
    out.push_back({c.amplitude, c.omega, c.phase, c.heading, env::solve_wavenumber(c.omega, kDepth, kGravity)});
  return out;
}

TEST(VesselKinematics, RaoMotionDerivativesMatchDifferencesInAndAfterTheRamp) {
  const std::vector<env::WaveComponent> components{
      {1.5, 2 * kPi / 11.0, 0.3, 0.0}, {0.8, 2 * kPi / 7.3, 1.9, 35.0 * kPi / 180.0}, {0.6, 2 * kPi / 15.2, -0.7, 4.0}};
  const RaoVesselMotion vessel(sample_table(), waves_of(components), {12.0, -4.0, 0.0}, env::Ramp(20.0));
  expect_consistent(vessel, {3.1, 9.7, 17.3, 25.0, 61.4}, 1e-8);
}

TEST(VesselKinematics, RecordInterpolantIsExactAtRowsAndConsistentBetween) {
  // An analytic 6-DOF motion sampled every 0.5 s with its exact rates.
  const auto angles = [](double t) {
    return math::VesselAngles{0.08 * std::sin(0.7 * t), 0.05 * std::cos(0.4 * t + 0.2), 3.0 + 0.6 * t};
  };
  const auto rates = [](double t) {
    return math::VesselAngles{0.056 * std::cos(0.7 * t), -0.02 * std::sin(0.4 * t + 0.2), 0.6};
  };
  const auto second = [](double t) {
    return math::VesselAngles{-0.0392 * std::sin(0.7 * t), -0.008 * std::cos(0.4 * t + 0.2), 0.0};
  };
  std::vector<VesselRecordRow> rows;
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.5 * k;
    const math::AttitudeKinematics att = math::vessel_kinematics(angles(t), rates(t), second(t));
    VesselRecordRow row;
    row.time = t;
    row.displacement = {2.0 * std::sin(0.5 * t), -1.0 + std::cos(0.3 * t), 0.4 * t};
    row.velocity = {std::cos(0.5 * t), -0.3 * std::sin(0.3 * t), 0.4};
    row.acceleration = {-0.5 * std::sin(0.5 * t), -0.09 * std::cos(0.3 * t), 0.0};
    row.rotation = att.R_global_body;
    row.omega = att.omega_global;
    row.alpha = att.alpha_global;
    row.line = k + 1;
    rows.push_back(row);
  }
  const Eigen::Vector3d reference{5.0, 0.0, -3.0};
  const VesselRecord vessel(rows, reference);
  // Yaw grows through +-180 deg: the unwrapping keeps the interpolant continuous.
  for (const VesselRecordRow& row : rows) {
    const RigidMotion m = vessel.at(row.time);
    EXPECT_LT((m.position - reference - row.displacement).norm(), 1e-12);
    EXPECT_LT((m.rotation - row.rotation).norm(), 1e-12);
    EXPECT_LT((m.omega - row.omega).norm(), 1e-12);
    EXPECT_LT((m.alpha - row.alpha).norm(), 1e-12);
  }
  expect_consistent(vessel, {0.13, 4.77, 8.31, 12.9, 19.6}, 1e-8);
  // omega is the rate of the interpolated rotation.
  for (const double t : {1.3, 7.45, 16.2}) {
    const double h = 1e-5;
    const Eigen::Matrix3d dR = (vessel.at(t + h).rotation - vessel.at(t - h).rotation) / (2 * h);
    const Eigen::Vector3d omega = math::vee(dR * vessel.at(t).rotation.transpose());
    EXPECT_LT((omega - vessel.at(t).omega).norm(), 1e-8);
  }
}

TEST(VesselKinematics, RecordRejectsNonIncreasingTimesAndGimbalLock) {
  std::vector<VesselRecordRow> rows(2);
  rows[1].time = 0.0;
  EXPECT_THROW(VesselRecord(rows, Eigen::Vector3d::Zero()), InputError);
  rows[1].time = 1.0;
  rows[1].rotation = math::rotation_y(kPi / 2);
  EXPECT_THROW(VesselRecord(rows, Eigen::Vector3d::Zero()), InputError);
}

TEST(VesselKinematics, RaoMotionSpectrumIsRaoSquaredTimesWaveSpectrum) {
  // Commensurate components omega_i = i d_omega on one period of the record, at tabulated
  // periods' neighbourhood and alternating headings; the ramp is off.
  const double d_omega = 2 * kPi / 512.0;
  const Eigen::Vector3d reference{30.0, -20.0, 0.0};
  const RaoTable table = sample_table();
  std::vector<env::WaveComponent> components;
  for (int i = 25; i <= 200; i += 5) {
    const double heading = (i % 2 == 0 ? 30.0 : 200.0) * kPi / 180.0;
    components.push_back({0.3 + 0.001 * i, i * d_omega, 0.37 * i, heading});
  }
  const RaoVesselMotion vessel(table, waves_of(components), reference, env::Ramp(0.0));
  const env::LinearWaveField sea(components, kDepth, kGravity);
  const int n = 2048;
  const double dt = 512.0 / n;
  std::vector<Eigen::Matrix<double, 6, 1>> xi(n);
  std::vector<double> eta(n);
  for (int k = 0; k < n; ++k) {
    Eigen::Matrix<double, 6, 1> xd, xdd;
    vessel.dofs(k * dt, xi[k], xd, xdd);
    eta[k] = sea.elevation(reference.x(), reference.y(), k * dt);
  }
  double worst = 0.0;
  for (std::size_t c = 0; c < components.size(); ++c) {
    const int bin = 25 + 5 * static_cast<int>(c);
    std::complex<double> e_eta = 0.0;
    std::array<std::complex<double>, 6> e_xi{};
    for (int k = 0; k < n; ++k) {
      const std::complex<double> w = std::polar(1.0, -2 * kPi * bin * k / n);
      e_eta += eta[k] * w;
      for (int j = 0; j < 6; ++j) e_xi[j] += xi[k][j] * w;
    }
    const double s_eta = std::norm(e_eta);
    const RaoValues rao = table.at(2 * kPi / components[c].omega, components[c].heading * 180.0 / kPi);
    for (int j = 0; j < 6; ++j) {
      const double expected = std::norm(rao[j]) * s_eta;
      worst = std::max(worst, std::abs(std::norm(e_xi[j]) - expected) / (expected + 1e-30));
      // The phase lag too: xi_j lags eta by P_j (H = A e^{-iP}).
      const std::complex<double> ratio = e_xi[j] / e_eta;
      EXPECT_LT(std::abs(ratio - rao[j]), 1e-9 * (std::abs(rao[j]) + 1e-12)) << "component " << c << " dof " << j;
    }
  }
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace cabledyn::object
