// The linearly implicit blocks of an EI = 0 line's end nodes, for a point advanced around the
// line step (spec "Attached objects and line ends", Free points; the staggered scheme of
// docs/points.md): the end node's own mass (structural and Morison added mass) and its end
// segment's elastic tangent and axial damping enter the point's equation implicitly, while the
// coupling to the first interior node, drag and seabed contact stay at the step-start state.
#pragma once

#include <Eigen/Core>

#include "cabledyn_core/dynamics/tension_line_stepper.hpp"
#include "cabledyn_core/env/fluid_field.hpp"
#include "cabledyn_core/line/tension_line.hpp"

namespace cabledyn::dynamics {

/// One end node at a state. Linearised about that state, the force the line exerts on the end's
/// holder when the end node moves to (q, v, a) is
///   f = load - mass a - stiffness (q - q0) - damping (v - v0).
struct LineEndBlock {
  /// -(M_EF a_F + f_int - f_ext) at the end rows: the reaction without the end node's own
  /// inertia M_EE a_E (N).
  Eigen::Vector3d load{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d mass{Eigen::Matrix3d::Zero()};       ///< M_EE, structural + added mass, kg
  Eigen::Matrix3d stiffness{Eigen::Matrix3d::Zero()};  ///< end element dR_E/dq_E, N/m
  Eigen::Matrix3d damping{Eigen::Matrix3d::Zero()};    ///< end element dR_E/dv_E, N s/m
};

struct LineEndBlocks {
  LineEndBlock a, b;  ///< End A (node 0), End B (the last node)
};

/// The blocks of both ends of `line` at `state` and time t, the fluid (null: still water)
/// sampled at the node positions and seabed friction on the state's anchors, as a line step
/// evaluates them. Allocates (one evaluation of the line).
LineEndBlocks line_end_blocks(const line::TensionLine& line, const TensionLineState& state,
                              const env::FluidField* fluid, double t);

}  // namespace cabledyn::dynamics
