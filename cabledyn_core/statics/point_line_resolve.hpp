// One line of a line system in statics: re-solved for moved ends, and its static stiffness
// condensed onto its two end nodes. spec: "Rigid-body initial condition" (each re-solve starts
// from the line's previous shape rotated and stretched onto the new chord, with the cold
// static solve as fallback; the analytic Jacobian from K_c = K_ee - K_ei K_ii^-1 K_ie).
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "cabledyn_core/base/message_sink.hpp"
#include "cabledyn_core/env/fluid_field.hpp"
#include "cabledyn_core/line/tension_line.hpp"
#include "cabledyn_core/math/band_matrix.hpp"
#include "cabledyn_core/statics/tension_line_statics.hpp"

namespace cabledyn::statics {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

/// The previous node positions q carried onto the chord end_a -> end_b: rotated by the
/// smallest rotation taking the old chord direction to the new one and stretched along the
/// new chord so that its ends land on end_a and end_b (the sag across the chord is kept).
Eigen::VectorXd carry_onto_chord(const Eigen::VectorXd& q, const Eigen::Vector3d& end_a,
                                 const Eigen::Vector3d& end_b);

/// S_EE - S_EF S_FF^-1 S_FE of a full operator (every DOF of the line, node by node), the
/// ends being the first and last three DOFs. Returns nothing if S_FF is singular.
std::optional<Matrix6> condense_onto_ends(const math::BandMatrix& full);

/// A line's static state for given end positions.
struct LineEndStatics {
  Eigen::VectorXd q;      ///< node positions
  Vector6 end_force{Vector6::Zero()};  ///< force the line exerts on End A, on End B (N)
  /// K_c, the condensed static stiffness: d(end_force)/d(end positions) = -K_c (N/m).
  Matrix6 stiffness{Matrix6::Zero()};
  bool stiffness_valid{false};  ///< false: S_FF singular (a slack line)
  bool cold{false};             ///< the cold static solve was needed
  StaticResult cold_result;     ///< that solve's result (seed, stage, friction), if cold
};

/// Re-solves a line for new end positions: Newton (compression-capable law, Armijo) from the
/// previous shape carried onto the new chord, accepted when it converges with every element
/// in tension; otherwise the cold static solve (solve_tension_line_statics). previous may be
/// null (cold solve). A line with seabed friction in a current is always solved cold (its
/// springs refer to the still-water laid shape). Throws what the cold solve throws.
LineEndStatics resolve_line_for_ends(const line::TensionLine& line, const Eigen::VectorXd* previous,
                                     const Eigen::Vector3d& end_a, const Eigen::Vector3d& end_b,
                                     const env::FluidField* current, MessageSink* messages);

/// The end forces and condensed static stiffness of a line at node positions q (tension-only
/// law, the steady current's drag at rest when current is given).
void line_end_statics_at(const line::TensionLine& line, const env::FluidField* current,
                         LineEndStatics& out);

}  // namespace cabledyn::statics
