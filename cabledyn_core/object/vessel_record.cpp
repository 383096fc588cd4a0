#include "cabledyn_core/object/vessel_record.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/LU>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/rotation.hpp"

namespace cabledyn::object {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// Columns: d omega / d(roll rate, pitch rate, yaw rate) = (Rz Ry e_x, Rz e_y, e_z).
Eigen::Matrix3d rate_map(const math::VesselAngles& angles) {
  const Eigen::Matrix3d Rz = math::rotation_z(angles.yaw), Ry = math::rotation_y(angles.pitch);
  Eigen::Matrix3d T;
  T.col(0) = Rz * Ry * Eigen::Vector3d::UnitX();
  T.col(1) = Rz * Eigen::Vector3d::UnitY();
  T.col(2) = Eigen::Vector3d::UnitZ();
  return T;
}

math::VesselAngles angles_of(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }
Eigen::Vector3d vector_of(const math::VesselAngles& a) { return {a.roll, a.pitch, a.yaw}; }

}  // namespace

void vessel_angle_rates(const math::VesselAngles& angles, const Eigen::Vector3d& omega, const Eigen::Vector3d& alpha,
                        math::VesselAngles& rates, math::VesselAngles& accelerations) {
  // det T = cos(pitch): the OrcaFlex angles are singular at pitch = +-90 deg.
  if (std::abs(std::cos(angles.pitch)) < 1e-8)
    throw InputError("vesselMotion", "pitch", "is at +-90 deg, where the Euler-angle rates are undefined",
                     format_value(math::radians_to_degrees(angles.pitch)));
  const Eigen::Matrix3d T = rate_map(angles);
  const Eigen::PartialPivLU<Eigen::Matrix3d> lu(T);
  rates = angles_of(lu.solve(omega));
  // alpha = T angles'' + (dT/dt) angles'; the second term is alpha at zero second rates.
  const Eigen::Vector3d centripetal = math::vessel_kinematics(angles, rates, {}).alpha_global;
  accelerations = angles_of(lu.solve(alpha - centripetal));
}

VesselRecord::VesselRecord(const std::vector<VesselRecordRow>& rows, const Eigen::Vector3d& reference,
                           const std::string& label)
    : reference_(reference) {
  if (rows.size() < 2) throw InputError(label, "", "needs at least two rows", std::to_string(rows.size()));
  Eigen::Vector3d previous_angles = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const VesselRecordRow& row = rows[k];
    const std::string where = "line " + std::to_string(row.line);
    if (k > 0 && !(row.time > rows[k - 1].time))
      throw InputError(label, where, "times must increase strictly", format_value(row.time));
    math::VesselAngles angles = math::vessel_angles_from_rotation(row.rotation);
    Eigen::Vector3d unwrapped = vector_of(angles);
    if (k > 0)  // nearest 2 pi branch to the previous row
      for (int j = 0; j < 3; ++j)
        unwrapped[j] -= 2 * std::numbers::pi * std::round((unwrapped[j] - previous_angles[j]) / (2 * std::numbers::pi));
    previous_angles = unwrapped;
    math::VesselAngles rates, accelerations;
    try {
      vessel_angle_rates(angles, row.omega, row.alpha, rates, accelerations);
    } catch (const InputError&) {
      throw InputError(label, where, "pitch is at +-90 deg, where the Euler-angle rates are undefined");
    }
    Vector6 q, v, a;
    q << row.displacement, unwrapped;
    v << row.velocity, vector_of(rates);
    a << row.acceleration, vector_of(accelerations);
    for (int j = 0; j < 6; ++j)
      if (!std::isfinite(q[j]) || !std::isfinite(v[j]) || !std::isfinite(a[j]))
        throw InputError(label, where, "has a non-finite value");
    times_.push_back(row.time);
    q_.push_back(q);
    v_.push_back(v);
    a_.push_back(a);
  }
}

RigidMotion VesselRecord::motion_of(const Vector6& q, const Vector6& v, const Vector6& a) const {
  const math::AttitudeKinematics attitude =
      math::vessel_kinematics(angles_of(q.tail<3>()), angles_of(v.tail<3>()), angles_of(a.tail<3>()));
  RigidMotion m;
  m.position = reference_ + q.head<3>();
  m.velocity = v.head<3>();
  m.acceleration = a.head<3>();
  m.rotation = attitude.R_global_body;
  m.omega = attitude.omega_global;
  m.alpha = attitude.alpha_global;
  return m;
}

RigidMotion VesselRecord::at(double t) const {
  if (t <= times_.front()) return motion_of(q_.front(), v_.front(), a_.front());
  if (t >= times_.back()) return motion_of(q_.back(), v_.back(), a_.back());
  const std::size_t k1 = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
  const std::size_t k0 = k1 - 1;
  const double h = times_[k1] - times_[k0];
  const double s = (t - times_[k0]) / h;
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  // Quintic Hermite basis (value, rate, second rate at both ends) and its two derivatives.
  const double h00 = 1 - 10 * s3 + 15 * s4 - 6 * s5, h01 = 10 * s3 - 15 * s4 + 6 * s5;
  const double h10 = s - 6 * s3 + 8 * s4 - 3 * s5, h11 = -4 * s3 + 7 * s4 - 3 * s5;
  const double h20 = 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5, h21 = 0.5 * s3 - s4 + 0.5 * s5;
  const double d00 = -30 * s2 + 60 * s3 - 30 * s4, d01 = -d00;
  const double d10 = 1 - 18 * s2 + 32 * s3 - 15 * s4, d11 = -12 * s2 + 28 * s3 - 15 * s4;
  const double d20 = s - 4.5 * s2 + 6 * s3 - 2.5 * s4, d21 = 1.5 * s2 - 4 * s3 + 2.5 * s4;
  const double e00 = -60 * s + 180 * s2 - 120 * s3, e01 = -e00;
  const double e10 = -36 * s + 96 * s2 - 60 * s3, e11 = -24 * s + 84 * s2 - 60 * s3;
  const double e20 = 1 - 9 * s + 18 * s2 - 10 * s3, e21 = 3 * s - 12 * s2 + 10 * s3;
  const Vector6 &q0 = q_[k0], &q1 = q_[k1], &v0 = v_[k0], &v1 = v_[k1], &a0 = a_[k0], &a1 = a_[k1];
  const Vector6 q = h00 * q0 + h01 * q1 + h * (h10 * v0 + h11 * v1) + h * h * (h20 * a0 + h21 * a1);
  const Vector6 v = (d00 * q0 + d01 * q1) / h + (d10 * v0 + d11 * v1) + h * (d20 * a0 + d21 * a1);
  const Vector6 a = (e00 * q0 + e01 * q1) / (h * h) + (e10 * v0 + e11 * v1) / h + (e20 * a0 + e21 * a1);
  return motion_of(q, v, a);
}

}  // namespace cabledyn::object
