#include "cabledyn_core/line/hermite_friction.hpp"

#include "cabledyn_core/line/hermite_line.hpp"
#include "cabledyn_core/load/seabed_friction.hpp"

namespace cabledyn::line {
namespace {

load::FrictionNode friction_node(const HermiteLine& line, const Eigen::VectorXd& q, int node, double stiffness,
                                 double normal_force) {
  load::FrictionNode out;
  out.stiffness = stiffness;
  out.normal_force = normal_force;
  out.mu = line.environment().friction;
  out.axis = hermite_friction_axis(q, node);
  return out;
}

}  // namespace

Eigen::Vector2d hermite_friction_axis(const Eigen::VectorXd& q, int node) {
  return load::horizontal_axis(q.segment<3>(6 * node + 3));
}

HermiteNodeFriction hermite_node_friction(const HermiteLine& line, const Eigen::VectorXd& q, int node,
                                          double stiffness, const load::SurfaceContact& contact,
                                          const Eigen::Vector2d& anchor) {
  HermiteNodeFriction out;
  const load::FrictionNode law = friction_node(line, q, node, stiffness, contact.normal_force);
  const load::FrictionForce f = load::stick_slip_friction(law, q.segment<2>(6 * node) - anchor);
  out.force = f.force;
  out.sliding = f.sliding;
  // Position: through the stretch (the anchor is fixed within a step) and through N; velocity:
  // through N (its damper). The axis (m) is not differentiated.
  out.d_force_dq = f.d_force_d_normal * contact.d_normal_dq.transpose();
  out.d_force_dq.leftCols<2>() += f.d_force_d_stretch;
  out.d_force_dv = f.d_force_d_normal * contact.d_normal_dv.transpose();
  return out;
}

void hermite_rest_anchors(const HermiteLine& line, const Eigen::VectorXd& q, Eigen::VectorXd& anchors) {
  anchors.resize(2 * line.node_count());
  for (int i = 0; i < line.node_count(); ++i) anchors.segment<2>(2 * i) = q.segment<2>(6 * i);
}

void return_map_hermite_friction(const HermiteLine& line, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                 Eigen::VectorXd& anchors) {
  if (!line.has_friction()) return;
  const env::Environment& environment = line.environment();
  for (int i = 0; i < line.node_count(); ++i) {
    const Eigen::Vector3d x = q.segment<3>(6 * i);
    const load::SurfaceContact contact =
        load::evaluate_surface_contact(line.node_contact_stiffness()[i], line.node_contact_damping()[i],
                                       environment.floor_at(x.x(), x.y()), x, v.segment<3>(6 * i));
    const load::FrictionNode law =
        friction_node(line, q, i, line.node_contact_stiffness()[i], contact.normal_force);
    anchors.segment<2>(2 * i) = load::return_map_anchor(law, x.head<2>(), anchors.segment<2>(2 * i));
  }
}

}  // namespace cabledyn::line
