// The per-node load breakdown of a model's EI = 0 line at its committed state: the line's
// state, the model time and the fluid its dynamics read (the deck's sea or current, or the
// host's held samples), through line::evaluate_node_loads. Read-only: nothing is stepped or
// cached. Used by the MoorDyn face's node getters (docs/capi.md, "The MoorDyn face").
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/line/tension_line_node_loads.hpp"
#include "cabledyn_core/model/model.hpp"

namespace cabledyn::model {

/// The node loads of model.lines()[k] as its dynamics evaluate that state: hydrodynamics on,
/// the tension-only law, stick-slip friction to the committed anchors (no friction while the
/// state has none, before the dynamics start). Throws InputError for k out of range.
line::NodeLoads committed_node_loads(const Model& model, int k);

/// What a bending cable's nodes carry at the committed state (node order End A -> End B).
struct HermiteNodeLoads {
  /// N: the net force on each node's position, f_ext - f_int of the committed dynamic force
  /// (HermiteLineState::force, the stepper's evaluation of that state), no inertia.
  std::vector<Eigen::Vector3d> net;
  /// kg: the translational lumped mass (line::hermite_node_translational_mass) of the masses
  /// the next step holds: structural plus added mass at the committed positions, model time
  /// and fluid (still water without a deck or host fluid).
  std::vector<Eigen::Matrix3d> mass;
};

/// The node loads of model.hermite_lines()[k]. Throws InputError for k out of range.
HermiteNodeLoads committed_hermite_node_loads(const Model& model, int k);

}  // namespace cabledyn::model
