// The per-node load breakdown of a model's EI = 0 line at its committed state: the line's
// state, the model time and the fluid its dynamics read (the deck's sea or current, or the
// host's held samples), through line::evaluate_node_loads. Read-only: nothing is stepped or
// cached. Used by the MoorDyn face's node getters (docs/capi.md, "The MoorDyn face").
#pragma once

#include "cabledyn_core/line/tension_line_node_loads.hpp"
#include "cabledyn_core/model/model.hpp"

namespace cabledyn::model {

/// The node loads of model.lines()[k] as its dynamics evaluate that state: hydrodynamics on,
/// the tension-only law, stick-slip friction to the committed anchors (no friction while the
/// state has none, before the dynamics start). Throws InputError for k out of range.
line::NodeLoads committed_node_loads(const Model& model, int k);

}  // namespace cabledyn::model
