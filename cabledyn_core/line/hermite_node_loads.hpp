// The bending force on each node of a bending cable (EI > 0) at a state: the part of the
// elements' internal force that the bending energy gives the nodal positions, for hosts that
// ask for a node's bending-stiffness force (the MoorDyn face's GetLineNodeBendStiff,
// docs/capi.md). spec: "The cubic-Hermite bending element".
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

}  // namespace cabledyn::line
