// Node quantities of a bending cable (EI > 0) at a state, for hosts that ask for them node by
// node (the MoorDyn face's GetLineNodeBendStiff and GetLineNodeM, docs/capi.md): the part of
// the elements' internal force that the bending energy gives the nodal positions, and the
// translational lumped mass of each node. spec: "The cubic-Hermite bending element".
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/line/hermite_line.hpp"

namespace cabledyn::line {

/// Per node (End A first, N): -dU_b/dr_i, minus the derivative of the elements' bending
/// energy with respect to the node's position, i.e. the element forces evaluated with their EI
/// less the same with EI = 0 (the axial and damping parts cancel), summed over the node's
/// elements. q, v: the 6-per-node state. Throws AdmissibilityError as evaluate_hermite_element.
std::vector<Eigen::Vector3d> hermite_node_bending_force(const HermiteLine& line, const Eigen::VectorXd& q,
                                                        const Eigen::VectorXd& v);

/// Per node (kg): the translational lumped mass, the node's position block row of the element
/// masses summed over the position columns of the element's two nodes, i.e. the mass a rigid
/// translation of the cable (every r moved alike, every tangent m unchanged) sees at the node;
/// the nodes' masses sum to the line's. masses: one 12x12 per element (HermiteLine::step_masses,
/// structural plus added mass, or HermiteLine::element_mass).
std::vector<Eigen::Matrix3d> hermite_node_translational_mass(const HermiteLine& line, const std::vector<Mat12>& masses);

}  // namespace cabledyn::line
