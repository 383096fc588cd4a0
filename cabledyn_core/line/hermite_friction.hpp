// Seabed friction of a bending cable (EI > 0) in the dynamics: every node's horizontal position
// holds the stick-slip spring of load/seabed_friction to its anchor, capped by mu(d) N with N
// the node's total normal reaction (damping included). spec: "Seabed contact" (the stick-slip
// spring "on the EI = 0 and the finite-EI lines alike", the return mapping, anisotropic
// friction with "the nodal tangent on the finite-EI path" as the axis, and "On the Hermite path
// the contact acts on the nodal position DOFs only").
//
// The node-level law is the EI = 0 line's (load/seabed_friction); this file supplies what the
// Hermite path feeds it: the node's stiffness (its normal contact stiffness), N and dN/dq,
// dN/dv from the contact already evaluated, and the axis, the horizontal projection of the
// nodal tangent m. The force and its derivatives act on the node's position DOFs only; the
// dependence of the capacity on the axis (on m) is not differentiated (spec).
//
// The anchors (2 per node, x and y) are the cable's state (dynamics::HermiteLineState): a step
// holds the committed anchors, and the converged end-of-step state maps them
// (return_map_hermite_friction). In statics without a current the anchors are the static node
// positions (hermite_rest_anchors), the springs at rest.
#pragma once

#include <Eigen/Core>

#include "cabledyn_core/load/seabed_contact.hpp"

namespace cabledyn::line {

class HermiteLine;

/// The friction on one node's horizontal position and its derivatives in the node's position
/// and velocity (x, y, z columns; the z columns through N).
struct HermiteNodeFriction {
  Eigen::Vector2d force{Eigen::Vector2d::Zero()};                     ///< N
  Eigen::Matrix<double, 2, 3> d_force_dq{Eigen::Matrix<double, 2, 3>::Zero()};  ///< N/m
  Eigen::Matrix<double, 2, 3> d_force_dv{Eigen::Matrix<double, 2, 3>::Zero()};  ///< N s/m
  bool sliding{false};
};

/// Unit horizontal projection of node i's tangent m_i in the 6-per-node state q (zero when m_i
/// is vertical: the law then takes mu_n).
Eigen::Vector2d hermite_friction_axis(const Eigen::VectorXd& q, int node);

/// Node i's stick-slip friction at state q given its contact at (q, v) (with the stiffness
/// `stiffness` the evaluation used, the load factor applied) and its anchor.
HermiteNodeFriction hermite_node_friction(const HermiteLine& line, const Eigen::VectorXd& q, int node,
                                          double stiffness, const load::SurfaceContact& contact,
                                          const Eigen::Vector2d& anchor);

/// The anchors at rest on the nodes of q: each node's horizontal position (2 n).
void hermite_rest_anchors(const HermiteLine& line, const Eigen::VectorXd& q, Eigen::VectorXd& anchors);

/// Return mapping at a committed state (q, v): a sliding spring's anchor moves to the capacity
/// distance behind its node, a node off the seabed takes its anchor along, a sticking one
/// keeps it (load::return_map_anchor with N at (q, v)). No-op on a line without friction.
void return_map_hermite_friction(const HermiteLine& line, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                 Eigen::VectorXd& anchors);

}  // namespace cabledyn::line
