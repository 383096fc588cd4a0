#include "cabledyn_core/model/node_loads.hpp"

#include <string>
#include <vector>

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::model {

line::NodeLoads committed_node_loads(const Model& model, int k) {
  if (k < 0 || k >= static_cast<int>(model.lines().size()))
    throw InputError(model.spec().name, "line index", "is out of range", std::to_string(k));
  const LineResult& result = model.lines()[k];
  const line::TensionLine& line = *result.line;
  const dynamics::TensionLineState& state = *result.state;
  // The stepper's evaluation of a committed state (TensionLineStepper::evaluate_residual):
  // the fluid sampled at the nodes at the model time, still water without a field.
  std::vector<env::FluidSample> fluid(static_cast<std::size_t>(line.node_count()));
  if (const env::FluidField* field = model.dynamic_fluid()) line.sample_fluid(*field, state.q, model.time(), fluid);
  line::EvaluationOptions options;
  options.time = model.time();
  if (line.has_friction() && state.friction_anchors.size() == 2 * line.node_count())
    options.friction = {line::FrictionMode::kStickSlip, &state.friction_anchors, nullptr};
  return line::evaluate_node_loads(line, {state.q, state.v, state.a}, fluid, options);
}

}  // namespace cabledyn::model
