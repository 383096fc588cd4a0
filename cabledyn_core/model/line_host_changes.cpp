// A host's changes to a built EI = 0 line (model.hpp "A host's changes to a built EI = 0 line";
// docs/line_control.md "Whole-line length"): the whole line's unstretched length as a linear law
// in time (MoorDyn's SetLineUnstretchedLength / SetLineUnstretchedLengthVel) and a new EA
// (SetLineConstantEA). Both are committed state: the length through the line's committed
// command (dynamics/line_state_io), the EA through the checkpoint's host-EA part.
#include <cmath>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/model/model_runtime.hpp"

namespace cabledyn::model {

void Model::set_line_length_law(int k, double length, double rate) {
  LineRuntime& runtime = *lines_.at(static_cast<std::size_t>(k));
  control_.set_length_law(k, "line " + std::to_string(runtime.spec.id), length, rate, time_);
  // The committed state takes the length at once (MoorDyn sets its segment lengths at the
  // call); positions, velocities and accelerations are kept.
  const line::ElementLength command{true, length, rate, true};
  runtime.committed.end_a_element = command;
  runtime.trial.end_a_element = command;
  refresh_results();
}

void Model::set_line_axial_stiffness(int k, double axial_stiffness) {
  LineRuntime& runtime = *lines_.at(static_cast<std::size_t>(k));
  if (std::isnan(axial_stiffness))
    runtime.line->reset_axial_stiffness();
  else
    runtime.line->set_axial_stiffness(axial_stiffness);
  refresh_results();
}

}  // namespace cabledyn::model
