// The prescribed rigid motion of a vessel or a Coupled/Fixed body, and what it gives the points
// it carries. spec: "Prescribed vessel motion": a point at the body-frame offset p from the
// reference point r(t), with R(t) from body to global axes and omega, alpha in global axes, has
//   x = r + R p,  v = r' + omega x (R p),  a = r'' + alpha x (R p) + omega x (omega x (R p)).
// The loads the carried points take from their lines sum to a force and a moment about r.
#pragma once

#include <span>

#include <Eigen/Core>

namespace cabledyn::object {

/// Pose and its first two time derivatives of a rigid body at one time (global frame, SI).
struct RigidMotion {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};      ///< r, the reference point, m
  Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};      ///< r', m/s
  Eigen::Vector3d acceleration{Eigen::Vector3d::Zero()};  ///< r'', m/s^2
  Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};  ///< R, body axes -> global axes
  Eigen::Vector3d omega{Eigen::Vector3d::Zero()};         ///< angular velocity, global, rad/s
  Eigen::Vector3d alpha{Eigen::Vector3d::Zero()};         ///< d omega / dt, global, rad/s^2
};

/// Position, velocity and acceleration of a carried point.
struct CarriedPoint {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};
  Eigen::Vector3d acceleration{Eigen::Vector3d::Zero()};
};

/// The point at body-frame offset p (m) from the reference point, by the formulas above.
CarriedPoint carry(const RigidMotion& motion, const Eigen::Vector3d& offset);

/// A source of prescribed rigid motion (a vessel record, an RAO response, a held pose).
class RigidMotionSource {
 public:
  virtual ~RigidMotionSource() = default;
  /// The motion at time t (s); exact time derivatives of the pose the source defines.
  virtual RigidMotion at(double t) const = 0;
};

/// A pose held for all time (a Fixed body, or a Coupled body standalone with no motion).
class HeldPose final : public RigidMotionSource {
 public:
  HeldPose(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation);
  RigidMotion at(double t) const override;

 private:
  RigidMotion motion_;
};

/// Resultant of point forces about the reference point: force = sum f_k, moment =
/// sum (x_k - r) x f_k (N, N m), with x_k the global positions of the points.
struct BodyLoad {
  Eigen::Vector3d force{Eigen::Vector3d::Zero()};
  Eigen::Vector3d moment{Eigen::Vector3d::Zero()};
};
BodyLoad resultant_about(const Eigen::Vector3d& reference, std::span<const Eigen::Vector3d> positions,
                         std::span<const Eigen::Vector3d> forces);

}  // namespace cabledyn::object
