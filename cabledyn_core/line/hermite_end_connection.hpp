// End connections of a bending cable (EI > 0). spec: "End connections (Hermite lines)".
//
// A line end is pinned (no restraint on its tangent), carries an isotropic rotational spring
// U = 1/2 k theta^2 on the angle theta between its tangent m and the reference direction d0
// (only the direction of m is restrained; |m|, the axial stretch, stays free), or is Rigid: an
// exact two-coordinate constraint keeping m on the ray of d0 (not a large stiffness; the DOF
// map in line/hermite_dof_map.hpp eliminates the two coordinates). The moment the cable
// exerts on the holding object is M = m x g_m, with g_m the spring (or constraint) force on
// the tangent coordinates; at a static equilibrium it equals the end bending moment.
#pragma once

#include <Eigen/Core>

namespace cabledyn::line {

enum class HermiteEndKind { kPinned, kSpring, kRigid };

struct HermiteEndConnection {
  HermiteEndKind kind{HermiteEndKind::kPinned};
  double stiffness{0.0};  ///< k, N m/rad (kSpring)
  /// d0, unit, along the End A -> End B tangent, global axes at the reference pose
  /// (kSpring, kRigid). A moving end turns it with its object: d(t) = R(t) d0.
  Eigen::Vector3d direction{Eigen::Vector3d::UnitX()};
  bool restrained() const noexcept { return kind != HermiteEndKind::kPinned; }
};

/// End A (node 0) and End B (the last node). Default: both pinned.
struct HermiteEndConnections {
  HermiteEndConnection a, b;
  bool any_restrained() const noexcept { return a.restrained() || b.restrained(); }
};

/// The prescribed reference direction of a restrained end over time: d(t) and its exact first
/// and second time derivatives (omega x d and alpha x d + omega x d_dot for a turning object).
struct EndDirection {
  Eigen::Vector3d direction{Eigen::Vector3d::UnitX()};
  Eigen::Vector3d rate{Eigen::Vector3d::Zero()};
  Eigen::Vector3d acceleration{Eigen::Vector3d::Zero()};
};
struct EndDirections {
  EndDirection a, b;
};

/// The rotational spring at one state: U, dU/dm and d2U/dm2 in closed form, and theta.
struct RotationalSpring {
  double energy{0.0};
  double angle{0.0};  ///< theta, rad
  Eigen::Vector3d gradient{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d hessian{Eigen::Matrix3d::Zero()};
};

/// U = 1/2 k theta^2, theta the angle between m and the unit d. Smooth through theta = 0
/// (theta / sin theta and its derivative by their series there). Throws AdmissibilityError
/// (object `name`) when m vanishes or points against d (theta within 1e-6 of pi, where the
/// angle's gradient is undefined).
RotationalSpring evaluate_rotational_spring(double stiffness, const Eigen::Vector3d& m,
                                            const Eigen::Vector3d& d, const char* name = "end connection");

}  // namespace cabledyn::line
