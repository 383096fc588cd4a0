// MoorDyn's coupled vector over the face's model (docs/capi.md, "The MoorDyn face"): the
// Coupled bodies first (6 entries each, BODIES order), then the Coupled/Vessel points (3 each,
// POINTS order), as MoorDyn2.cpp lays out x, xd and f (it would put rods between them; rods
// are refused). A Coupled body's points are Coupled points of the model that the face moves
// rigidly with the body, as MoorDyn's Body::setDependentStates does:
//   x_k = r + R p_k,  v_k = v_r + w x (R p_k),  a_k = a_r + alpha x (R p_k) + w x (w x (R p_k)),
// with R = Rx(rx) Ry(ry) Rz(rz) (MoorDyn's Euler2Quat), the angles moved linearly over the
// step at the rates xd[3..5], which MoorDyn also takes as the global angular velocity w.
// The body's loads are its points' loads summed, with their moment about r.
#include <string>
#include <vector>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/euler_angles.hpp"
#include "md_c_platform.hpp"
#include "moordyn_system.hpp"

namespace cabledyn::moordyn_face {
namespace {

using Vector6d = CoupledBody::Vector6d;

Eigen::Matrix3d rotation_of(const Vector6d& pose) {
  return math::rigid6_rotation(math::Rigid6Angles{pose[3], pose[4], pose[5]});
}

// The body's motion as the MD_C face's rigid map takes it: pose, its rates and accelerations.
capi::md_c::NodeMotion node_motion(const Vector6d& pose, const Vector6d& rate, const Vector6d& acceleration) {
  capi::md_c::NodeMotion node;
  node.position = pose.head<3>();
  node.angles = pose.tail<3>();
  node.velocity = rate.head<3>();
  node.angular_velocity = rate.tail<3>();
  node.acceleration = acceleration.head<3>();
  node.angular_acceleration = acceleration.tail<3>();
  return node;
}

Vector6d six(const double* data) {
  Vector6d out;
  for (int c = 0; c < 6; ++c) out[c] = data[c];
  return out;
}

}  // namespace

model::ModelSpec host_driven_spec(const System& system) {
  model::ModelSpec spec = system.spec;
  for (const CoupledBody& body : system.coupled_bodies) {
    const Eigen::Matrix3d R0 = rotation_of(body.deck_pose);
    for (std::size_t j = 0; j < body.points.size(); ++j) {
      model::PointSpec& point = spec.points[body.points[j]];
      point.kind = model::PointKind::kCoupled;
      point.position = body.deck_pose.head<3>() + R0 * body.offsets[j];
      point.body = 0;
    }
    std::erase_if(spec.bodies, [&](const model::BodySpec& b) { return b.id == body.id; });
  }
  return spec;
}

void collect_coupled_bodies(System& system, const deck::Deck& deck) {
  for (const deck::Body& row : deck.bodies) {
    if (row.kind != deck::BodyKind::kCoupled) continue;  // the others are refused by deck_to_spec
    CoupledBody body;
    body.id = row.id;
    body.deck_line = row.line;
    const math::Rigid6Angles angles =
        math::rigid6_angles_from_degrees(row.attitude_deg[0], row.attitude_deg[1], row.attitude_deg[2]);
    body.deck_pose << row.position[0], row.position[1], row.position[2], angles.rx, angles.ry, angles.rz;
    body.x = body.deck_pose;
    for (std::size_t k = 0; k < system.spec.points.size(); ++k) {
      const model::PointSpec& point = system.spec.points[k];
      if (point.kind != model::PointKind::kBody || point.body != row.id) continue;
      body.points.push_back(static_cast<int>(k));
      body.offsets.push_back(point.position);
    }
    system.coupled_bodies.push_back(std::move(body));
  }
  // A restrained bending-cable end keeps its direction in the frame of what holds it; the
  // face's body points are Coupled points (global axes), so only pinned ends are carried.
  for (const model::HermiteLineSpec& cable : system.spec.hermite_lines)
    for (int end = 0; end < 2; ++end) {
      const line::HermiteEndConnection& connection = end == 0 ? cable.connections.a : cable.connections.b;
      const int point_id = end == 0 ? cable.end_a_point : cable.end_b_point;
      if (!connection.restrained()) continue;
      for (const model::PointSpec& point : system.spec.points)
        if (point.id == point_id && point.kind == model::PointKind::kBody)
          throw InputError("deck line " + std::to_string(cable.deck_line),
                           "LINE " + std::to_string(cable.id) + " End " + (end == 0 ? "A" : "B"),
                           "is a restrained (spring or Rigid) bending-cable end on Coupled body " +
                               std::to_string(point.body) +
                               "'s point, which the MoorDyn face does not carry (only pinned ends)");
    }
}

void committed_coupled_state(const System& system, double* x, double* xd) {
  for (std::size_t b = 0; b < system.coupled_bodies.size(); ++b)
    for (int c = 0; c < 6; ++c) {
      x[6 * b + c] = system.coupled_bodies[b].x[c];
      xd[6 * b + c] = system.coupled_bodies[b].xd[c];
    }
  const unsigned first = system.first_point_dof();
  for (std::size_t p = 0; p < system.coupled_points.size(); ++p) {
    const dynamics::EndMotion& motion =
        system.model().host_motion().current(static_cast<std::size_t>(system.coupled_points[p]));
    for (int c = 0; c < 3; ++c) {
      x[first + 3 * p + c] = motion.position[c];
      xd[first + 3 * p + c] = motion.velocity[c];
    }
  }
}

void set_coupled_current(System& system, model::Model& model, const double* x, const double* xd) {
  for (std::size_t b = 0; b < system.coupled_bodies.size(); ++b) {
    CoupledBody& body = system.coupled_bodies[b];
    const Vector6d pose = six(x + 6 * b);
    Vector6d rate = Vector6d::Zero();
    if (xd) rate = six(xd + 6 * b);
    const capi::md_c::NodeMotion node = node_motion(pose, rate, Vector6d::Zero());
    const Eigen::Matrix3d R = rotation_of(pose);
    for (std::size_t j = 0; j < body.points.size(); ++j)
      model.host_motion().set_current(static_cast<std::size_t>(body.points[j]),
                                      capi::md_c::carried_point_motion(node, R, body.offsets[j]));
  }
  const unsigned first = system.first_point_dof();
  for (std::size_t p = 0; p < system.coupled_points.size(); ++p) {
    dynamics::EndMotion motion;
    for (int c = 0; c < 3; ++c) {
      motion.position[c] = x[first + 3 * p + c];
      motion.velocity[c] = xd ? xd[first + 3 * p + c] : 0.0;
    }
    model.host_motion().set_current(static_cast<std::size_t>(system.coupled_points[p]), motion);
  }
}

void set_coupled_targets(const System& system, model::Model& model, const double* x, const double* xd,
                         const double* previous_xd, double tau, double interval) {
  for (std::size_t b = 0; b < system.coupled_bodies.size(); ++b) {
    const CoupledBody& body = system.coupled_bodies[b];
    const Vector6d start = six(x + 6 * b), rate = six(xd + 6 * b);
    const Vector6d pose = start + rate * tau;
    const Vector6d acceleration = (rate - six(previous_xd + 6 * b)) / interval;
    const capi::md_c::NodeMotion node = node_motion(pose, rate, acceleration);
    const Eigen::Matrix3d R = rotation_of(pose);
    for (std::size_t j = 0; j < body.points.size(); ++j)
      model.host_motion().set_target(static_cast<std::size_t>(body.points[j]),
                                     capi::md_c::carried_point_motion(node, R, body.offsets[j]));
  }
  const unsigned first = system.first_point_dof();
  for (std::size_t p = 0; p < system.coupled_points.size(); ++p) {
    dynamics::EndMotion motion;
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = first + 3 * p + c;
      motion.position[c] = x[k] + xd[k] * tau;
      motion.velocity[c] = xd[k];
      motion.acceleration[c] = (xd[k] - previous_xd[k]) / interval;
    }
    model.host_motion().set_target(static_cast<std::size_t>(system.coupled_points[p]), motion);
  }
}

namespace {

// The lines' loads on every model point's block (capi::coupled_loads), or zero for a point
// no line end is attached to.
Eigen::Vector3d point_load(const capi::Session& session, const std::vector<double>& all, int point) {
  const int block = session.block_of_point[static_cast<std::size_t>(point)];
  return block < 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(all[3 * block], all[3 * block + 1], all[3 * block + 2]);
}

Vector6d body_loads_from(const System& system, const std::vector<double>& all, std::size_t b) {
  const capi::Session& session = *system.session;
  const CoupledBody& body = system.coupled_bodies[b];
  capi::md_c::NodeLoads loads;
  for (const int point : body.points)
    capi::md_c::add_point_load(loads, body.x.head<3>(),
                               session.model->host_motion().current(static_cast<std::size_t>(point)).position,
                               point_load(session, all, point));
  Vector6d out;
  out << loads.force, loads.moment;
  return out;
}

std::vector<double> all_point_loads(System& system) {
  capi::Session& session = *system.session;
  std::vector<double> all(static_cast<std::size_t>(session.coupled_dof_count()), 0.0);
  capi::coupled_loads(session, all.data());
  return all;
}

}  // namespace

void coupled_loads(System& system, double* f) {
  const std::vector<double> all = all_point_loads(system);
  for (std::size_t b = 0; b < system.coupled_bodies.size(); ++b) {
    const Vector6d loads = body_loads_from(system, all, b);
    for (int c = 0; c < 6; ++c) f[6 * b + c] = loads[c];
  }
  const unsigned first = system.first_point_dof();
  for (std::size_t p = 0; p < system.coupled_points.size(); ++p) {
    const Eigen::Vector3d load = point_load(*system.session, all, system.coupled_points[p]);
    for (int c = 0; c < 3; ++c) f[first + 3 * p + c] = load[c];
  }
}

Vector6d body_loads(System& system, std::size_t b) { return body_loads_from(system, all_point_loads(system), b); }

}  // namespace cabledyn::moordyn_face
