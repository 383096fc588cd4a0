// A vessel's motion from a record of poses (option vesselMotion): rows of time, reference-point
// displacement, attitude (OrcaFlex roll/pitch/yaw, or a unit quaternion), velocity, angular
// velocity, acceleration and angular acceleration (global axes). spec: "Prescribed vessel
// motion"; docs/bodies_vessels.md.
//
// Between rows the motion is a quintic Hermite interpolant (C2) of the displacement and of the
// three Euler angles, matching value, rate and second rate at both rows; the angle rates are
// recovered exactly from omega and alpha through omega = T(angles) angles' (T singular only at
// pitch +-90 deg, refused). Velocities and accelerations returned are the exact time
// derivatives of the interpolated pose, so they are consistent with the positions to
// round-off. Angles are unwrapped row to row (a yaw crossing 180 deg is continuous).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/math/euler_angles.hpp"
#include "cabledyn_core/object/rigid_motion.hpp"

namespace cabledyn::object {

struct VesselRecordRow {
  double time{0.0};                                       ///< s
  Eigen::Vector3d displacement{Eigen::Vector3d::Zero()};  ///< of the reference point from vesselRef, m
  Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};  ///< R, vessel -> global
  Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};      ///< m/s
  Eigen::Vector3d omega{Eigen::Vector3d::Zero()};         ///< rad/s, global
  Eigen::Vector3d acceleration{Eigen::Vector3d::Zero()};  ///< m/s^2
  Eigen::Vector3d alpha{Eigen::Vector3d::Zero()};         ///< rad/s^2, global
  int line{0};                                            ///< file line, for messages
};

class VesselRecord final : public RigidMotionSource {
 public:
  /// reference = vesselRef (m). Throws InputError naming the file label and row line for fewer
  /// than two rows, times not strictly increasing, a non-finite value, or pitch at +-90 deg.
  VesselRecord(const std::vector<VesselRecordRow>& rows, const Eigen::Vector3d& reference,
               const std::string& label = "vesselMotion");

  /// Held at the first / last row outside the record's span.
  RigidMotion at(double t) const override;
  double first_time() const { return times_.front(); }
  double last_time() const { return times_.back(); }

 private:
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  RigidMotion motion_of(const Vector6& q, const Vector6& v, const Vector6& a) const;
  Eigen::Vector3d reference_;
  std::vector<double> times_;
  std::vector<Vector6> q_, v_, a_;  // displacement and angles (rad), their rates and second rates
};

/// Euler-angle rates and second rates from omega and alpha (global) at the given angles:
/// the exact inverse of math::vessel_kinematics. Throws InputError at pitch +-90 deg.
void vessel_angle_rates(const math::VesselAngles& angles, const Eigen::Vector3d& omega, const Eigen::Vector3d& alpha,
                        math::VesselAngles& rates, math::VesselAngles& accelerations);

}  // namespace cabledyn::object
