// The loads on each node of an EI = 0 line at a state, split by kind (tension, weight, drag,
// Froude-Krylov, seabed) with each node's lumped mass: a read-only query over the same element
// and load kernels that TensionLine::evaluate assembles (line/tension_line.cpp), for hosts that
// ask for a node's force breakdown (the MoorDyn face's GetLineNode* calls, docs/capi.md).
// spec: "The EI = 0 tension element", "Hydrodynamic loads", "Seabed contact".
//
// The split of TensionLine::evaluate's external and internal forces, per node (N):
//   tension        -f_int: the elastic and damping force of the node's elements;
//   weight         the submerged weight, the dry part's buoyancy given back (wetted fraction);
//   drag           the Morison drag of the node's half elements, relative velocity u - v;
//   froude_krylov  the fluid inertia (1 + Ca) rho A L0 of the consistent weighting on du/dt;
//   seabed         normal contact (spring and damper) plus friction;
//   net            their sum, f_ext - f_int = M a - R (R the residual of evaluate()).
// The added-mass reaction -M_a a is not a load here: it sits with the structural mass in
// `mass` (MoorDyn's convention, where Fnet = M a at a free node).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/env/fluid_field.hpp"
#include "cabledyn_core/line/tension_line.hpp"

namespace cabledyn::line {

/// Per-node loads and masses of one state (node order End A -> End B, as the line's DOFs).
struct NodeLoads {
  std::vector<Eigen::Vector3d> tension, weight, drag, froude_krylov, seabed, net;
  /// Lumped node mass (kg): the node's 3x3 block row of the consistent structural plus added
  /// mass summed over the columns, i.e. sum over its elements of L0/2 (rho_A I
  /// + f rho A (Ca_n (I - t t^T) + Ca_t t t^T)), t the element's chord, f its wetted fraction.
  std::vector<Eigen::Matrix3d> mass;
};

/// The loads of `state` with the fluid sampled at its nodes (one sample per node; empty:
/// still water, no hydrodynamics), under options as TensionLine::evaluate takes them (the
/// friction mode and anchors, the time, the compression law, the load factor). The line's own
/// End-A element is used (options.end_a_element is ignored: outside a step the model keeps the
/// line at its committed length). Throws AdmissibilityError if an element's nodes coincide,
/// InputError if the fluid has neither 0 nor node_count() samples.
NodeLoads evaluate_node_loads(const TensionLine& line, const LineKinematicsView& state,
                              std::span<const env::FluidSample> fluid, const EvaluationOptions& options);

}  // namespace cabledyn::line
