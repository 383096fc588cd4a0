// The MD_C face's one 6-DOF interface node (OpenFAST's MoorDyn C binding) and its rigid map
// onto the coupled points: the node's pose is x, y, z and ZYX Euler angles (Rx, Ry, Rz),
// R = Rz(Rz) Ry(Ry) Rx(Rx) (OpenFAST's EulerConstructZYX is R^T, a change of basis), its
// velocity and acceleration are global, the angular ones included. A coupled point at
// platform-frame offset p sits at x = r + R p (md_c_binding derives p from the deck position
// and the initial pose); the loads of the lines on those points map back to a force and a
// moment about the node's position r.
#pragma once

#include <Eigen/Core>

#include "cabledyn_core/dynamics/tension_line_stepper.hpp"

namespace cabledyn::capi::md_c {

/// The interface node's motion, in double precision (the binding passes floats).
struct NodeMotion {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};              ///< m
  Eigen::Vector3d angles{Eigen::Vector3d::Zero()};                ///< Rx, Ry, Rz, rad (ZYX)
  Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};              ///< m/s
  Eigen::Vector3d angular_velocity{Eigen::Vector3d::Zero()};      ///< rad/s, global
  Eigen::Vector3d acceleration{Eigen::Vector3d::Zero()};          ///< m/s^2
  Eigen::Vector3d angular_acceleration{Eigen::Vector3d::Zero()};  ///< rad/s^2, global
};

/// The node motion from the binding's three float[6] arrays.
/// @throws InputError naming the function, the array and the index of a NULL array or a
///         value that is not finite.
NodeMotion node_motion_from_floats(const float* positions, const float* velocities, const float* accelerations,
                                   const char* function);

/// R_global_platform = Rz(angles.z) Ry(angles.y) Rx(angles.x).
Eigen::Matrix3d platform_rotation(const Eigen::Vector3d& angles);

/// Position, velocity and acceleration of the point at platform-frame offset p:
/// x = r + R p, v = v_r + w x (R p), a = a_r + alpha x (R p) + w x (w x (R p)).
dynamics::EndMotion carried_point_motion(const NodeMotion& node, const Eigen::Matrix3d& R_global_platform,
                                         const Eigen::Vector3d& offset);

/// Force and moment on the node, the moment about its position.
struct NodeLoads {
  Eigen::Vector3d force{Eigen::Vector3d::Zero()};   ///< N
  Eigen::Vector3d moment{Eigen::Vector3d::Zero()};  ///< N m
};

/// Adds a point force f acting at x to loads about the node position r.
void add_point_load(NodeLoads& loads, const Eigen::Vector3d& node_position, const Eigen::Vector3d& point_position,
                    const Eigen::Vector3d& force);

}  // namespace cabledyn::capi::md_c
