// The seabed part of the EI = 0 line: normal contact at every node on the level floor or the
// bathymetry surface, and the friction springs (spec: "Seabed contact"). The node-level laws are
// load/seabed_contact and load/seabed_friction; this file chooses the friction law of an
// evaluation, evaluates each node's axis and assembles forces and their exact derivatives.
#include <array>

#include "cabledyn_core/line/tension_line.hpp"
#include "cabledyn_core/load/seabed_contact.hpp"

namespace cabledyn::line {
namespace {

load::SurfaceContact contact_at(const TensionLine& line, const LineKinematicsView& state, int i,
                                double load_factor) {
  const Eigen::Vector3d x = state.q.segment<3>(3 * i);
  const Eigen::Vector3d v = state.v.segment<3>(3 * i);
  return load::evaluate_surface_contact(load_factor * line.node_contact_stiffness()[i],
                                        line.node_contact_damping()[i],
                                        line.environment().floor_at(x.x(), x.y()), x, v);
}

// The same with node i's stiffness given (an evaluation with the End-A element overridden);
// the damping keeps the cBot / kBot ratio.
load::SurfaceContact contact_at(const TensionLine& line, const LineKinematicsView& state, int i,
                                double load_factor, double stiffness) {
  const Eigen::Vector3d x = state.q.segment<3>(3 * i);
  const Eigen::Vector3d v = state.v.segment<3>(3 * i);
  const env::Environment& environment = line.environment();
  const double damping = stiffness * (environment.seabed_damping / environment.seabed_stiffness);
  return load::evaluate_surface_contact(load_factor * stiffness, damping, environment.floor_at(x.x(), x.y()), x, v);
}

// Whether node i carries friction in this evaluation: in contact, or on a capped spring whose
// capacity is frozen (a potential that acts wherever the node goes).
bool carries_friction(const TensionLine& line, const EvaluationOptions& options,
                      const load::SurfaceContact& contact) {
  if (!line.has_friction()) return false;
  const FrictionEvaluation& friction = options.friction;
  if (friction.mode == FrictionMode::kNone) return false;
  if (friction.mode == FrictionMode::kCapped && friction.frozen_capacity) return true;
  return contact.active;
}

load::FrictionForce friction_at(const EvaluationOptions& options, const load::FrictionNode& node,
                                const Eigen::Vector2d& position, int i) {
  const FrictionEvaluation& friction = options.friction;
  switch (friction.mode) {
    case FrictionMode::kStickSlip:
      return load::stick_slip_friction(node, position - friction.anchors->segment<2>(2 * i));
    case FrictionMode::kCapped: {
      const Eigen::Vector2d d = position - friction.anchors->segment<2>(2 * i);
      if (friction.frozen_capacity)
        return load::capped_friction_frozen(node.stiffness, (*friction.frozen_capacity)[i], d);
      return load::capped_friction(node, d);
    }
    case FrictionMode::kMobilised:
      return load::mobilised_friction(node, node.axis);
    case FrictionMode::kNone:
      break;
  }
  return {};
}

}  // namespace

Eigen::Vector2d TensionLine::friction_axis(const Eigen::VectorXd& q, int node) const {
  const int last = node_count() - 1;
  const int before = node > 0 ? node - 1 : 0;
  const int after = node < last ? node + 1 : last;
  return load::horizontal_axis(q.segment<3>(3 * after) - q.segment<3>(3 * before));
}

load::FrictionNode TensionLine::friction_node(const LineKinematicsView& state, int node,
                                              double load_factor) const {
  load::FrictionNode out;
  out.stiffness = load_factor * contact_k_[node];
  if (environment_.has_seabed()) out.normal_force = contact_at(*this, state, node, load_factor).normal_force;
  out.mu = environment_.friction;
  out.axis = friction_axis(state.q, node);
  return out;
}

void TensionLine::horizontal_positions(const Eigen::VectorXd& q, Eigen::VectorXd& anchors) const {
  anchors.resize(2 * node_count());
  for (int i = 0; i < node_count(); ++i) anchors.segment<2>(2 * i) = q.segment<2>(3 * i);
}

void TensionLine::add_seabed(const LineKinematicsView& state, const EvaluationOptions& options,
                             Eigen::Ref<Eigen::VectorXd> residual, math::BandMatrix* tangent,
                             std::span<const int> dof_map, const TangentWeights& weights) const {
  const double lambda = options.load_factor;
  for (int i = 0; i < node_count(); ++i) {
    const double stiffness = contact_stiffness_in(i, options);
    const load::SurfaceContact contact = contact_at(*this, state, i, lambda, stiffness);
    const bool friction = carries_friction(*this, options, contact);
    if (!contact.active && !friction) continue;
    residual.segment<3>(3 * i) -= contact.force;
    Eigen::Matrix3d block = -(weights.stiffness * contact.d_force_dq + weights.damping * contact.d_force_dv);
    if (friction) {
      load::FrictionNode node;
      node.stiffness = lambda * stiffness;
      node.normal_force = contact.normal_force;
      node.mu = environment_.friction;
      node.axis = friction_axis(state.q, i);
      const load::FrictionForce f = friction_at(options, node, state.q.segment<2>(3 * i), i);
      residual.segment<2>(3 * i) -= f.force;
      // Position: through the stretch and through N; velocity: through N (its damper).
      Eigen::Matrix<double, 2, 3> jq = f.d_force_d_normal * contact.d_normal_dq.transpose();
      jq.leftCols<2>() += f.d_force_d_stretch;
      const Eigen::Matrix<double, 2, 3> jv = f.d_force_d_normal * contact.d_normal_dv.transpose();
      block.topRows<2>() -= weights.stiffness * jq + weights.damping * jv;
    }
    if (tangent) {
      const std::array<int, 3> dofs{dof_map[3 * i], dof_map[3 * i + 1], dof_map[3 * i + 2]};
      tangent->add_block(block, dofs);
    }
  }
}

void TensionLine::friction_forces(const LineKinematicsView& state, const EvaluationOptions& options,
                                  Eigen::VectorXd& force) const {
  force = Eigen::VectorXd::Zero(2 * node_count());
  if (!environment_.has_seabed()) return;
  for (int i = 0; i < node_count(); ++i) {
    const load::SurfaceContact contact = contact_at(*this, state, i, options.load_factor);
    if (!carries_friction(*this, options, contact)) continue;
    load::FrictionNode node;
    node.stiffness = options.load_factor * contact_k_[i];
    node.normal_force = contact.normal_force;
    node.mu = environment_.friction;
    node.axis = friction_axis(state.q, i);
    force.segment<2>(2 * i) = friction_at(options, node, state.q.segment<2>(3 * i), i).force;
  }
}

void TensionLine::friction_capacities(const LineKinematicsView& state, const EvaluationOptions& options,
                                      Eigen::VectorXd& capacity) const {
  capacity = Eigen::VectorXd::Zero(node_count());
  if (!has_friction() || !environment_.has_seabed() || options.friction.anchors == nullptr) return;
  for (int i = 0; i < node_count(); ++i) {
    const load::FrictionNode node = friction_node(state, i, options.load_factor);
    const Eigen::Vector2d d = state.q.segment<2>(3 * i) - options.friction.anchors->segment<2>(2 * i);
    capacity[i] = load::friction_coefficient(node, d) * node.normal_force;
  }
}

void TensionLine::return_map_friction(const LineKinematicsView& state, Eigen::VectorXd& anchors) const {
  if (!has_friction() || !environment_.has_seabed()) return;
  for (int i = 0; i < node_count(); ++i) {
    const load::FrictionNode node = friction_node(state, i, 1.0);
    anchors.segment<2>(2 * i) =
        load::return_map_anchor(node, state.q.segment<2>(3 * i), anchors.segment<2>(2 * i));
  }
}

}  // namespace cabledyn::line
