#include "cabledyn_core/model/node_loads.hpp"

#include <string>
#include <vector>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/line/hermite_node_loads.hpp"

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

HermiteNodeLoads committed_hermite_node_loads(const Model& model, int k) {
  if (k < 0 || k >= static_cast<int>(model.hermite_lines().size()))
    throw InputError(model.spec().name, "bending cable index", "is out of range", std::to_string(k));
  const HermiteLineResult& result = model.hermite_lines()[k];
  const line::HermiteLine& line = *result.line;
  const dynamics::HermiteLineState& state = *result.state;
  HermiteNodeLoads out;
  out.net.resize(static_cast<std::size_t>(line.node_count()));
  for (int i = 0; i < line.node_count(); ++i) out.net[i] = -state.force.segment<3>(6 * i);
  // The cable's dynamics always read a fluid (still water without one) and recover the
  // buoyancy above its surface (model/hermite_lines.cpp, dynamics/hermite_line_stepper).
  static const env::StillWater still_water;
  line::HermiteStaticOptions options;
  options.fluid = model.dynamic_fluid() ? model.dynamic_fluid() : &still_water;
  options.time = model.time();
  options.buoyancy_recovery = true;
  std::vector<line::Mat12> masses;
  line.step_masses(state.q, options, masses);
  out.mass = line::hermite_node_translational_mass(line, masses);
  return out;
}

}  // namespace cabledyn::model
