#include "cabledyn_core/dynamics/line_end_blocks.hpp"

#include <vector>

#include "cabledyn_core/line/tension_element.hpp"
#include "cabledyn_core/math/band_matrix.hpp"

namespace cabledyn::dynamics {
namespace {

Eigen::Matrix3d block_of(const math::BandMatrix& matrix, int first) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = matrix.get(first + r, first + c);
  return out;
}

}  // namespace

LineEndBlocks line_end_blocks(const line::TensionLine& line, const TensionLineState& state,
                              const env::FluidField* fluid, double t) {
  const int n = line.dof_count();
  std::vector<env::FluidSample> samples(line.node_count());
  if (fluid) line.sample_fluid(*fluid, state.q, t, samples);
  line::EvaluationOptions options;
  options.time = t;
  if (line.has_friction()) options.friction = {line::FrictionMode::kStickSlip, &state.friction_anchors, nullptr};
  options.end_a_element = state.end_a_element;
  const std::vector<int> all = line.all_dofs_map();
  const int width = line.bandwidth(all);
  math::BandMatrix mass(n, width, width);
  Eigen::VectorXd residual(n);
  // Weights (1, 0, 0): the tangent is the mass matrix M(q), added mass included.
  line.evaluate({state.q, state.v, state.a}, samples, options, residual, &mass, all, {1.0, 0.0, 0.0}, {});

  LineEndBlocks out;
  const int first[2] = {0, n - 3};
  LineEndBlock* ends[2] = {&out.a, &out.b};
  for (int e = 0; e < 2; ++e) {
    LineEndBlock& end = *ends[e];
    end.mass = block_of(mass, first[e]);
    end.load = -residual.segment<3>(first[e]) + end.mass * state.a.segment<3>(first[e]);
  }
  // The end segments' own elastic tangent and axial damping, with respect to the end node: the
  // line keeps its committed End-A length outside a step, so the element parameters are its own.
  const auto& elements = line.elements();
  const int last = static_cast<int>(elements.size()) - 1;
  const int element_of[2] = {0, last};
  const int node_first[2] = {0, 3 * last};  // the element's first node DOF
  for (int e = 0; e < 2; ++e) {
    const int k = element_of[e];
    line::Vec6 q6, v6;
    q6 << state.q.segment<3>(3 * k), state.q.segment<3>(3 * k + 3);
    v6 << state.v.segment<3>(3 * k), state.v.segment<3>(3 * k + 3);
    const line::TensionElementForces forces =
        line::evaluate_tension_element(elements[k].params, options.law, q6, v6);
    const int row = first[e] - node_first[e];  // 0 for End A, 3 for End B within the element
    ends[e]->stiffness = forces.stiffness.block<3, 3>(row, row);
    ends[e]->damping = forces.damping.block<3, 3>(row, row);
  }
  return out;
}

}  // namespace cabledyn::dynamics
