#include "cabledyn_core/model/model_outputs.hpp"

#include <cmath>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/io/node_geometry.hpp"
#include "cabledyn_core/math/euler_angles.hpp"

namespace cabledyn::model {
namespace {

std::span<const double> positions_of(const LineResult& line) {
  return {line.state->q.data(), static_cast<std::size_t>(line.state->q.size())};
}

int axis(io::Component component) {
  switch (component) {
    case io::Component::kX: return 0;
    case io::Component::kY: return 1;
    case io::Component::kZ: return 2;
    case io::Component::kNone: break;
  }
  return 0;
}

const LineResult& line_of(const Model& model, const io::ChannelSpec& channel) {
  const int index = model.line_index(channel.object_id);
  if (index < 0)
    throw InputError("deck line " + std::to_string(channel.deck_line), "OUTPUTS channel \"" + channel.token + "\"",
                     "names a line that does not exist");
  return model.lines()[index];
}

constexpr double kGroundedClearance = 1e-6;  // m: a node this close to the bed is grounded

// The touchdown point of a line: where its centreline first reaches the bed walking from the
// suspended end, interpolated linearly in clearance across the element.
struct Touchdown {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  double arc_length{0.0};  // deformed, from End A
  int suspended_end{0};    // node index of the suspended end (0 = End A)
};

std::vector<double> clearances(const Model& model, const Eigen::VectorXd& q) {
  const int n = static_cast<int>(q.size() / 3);
  std::vector<double> clearance(n);
  for (int i = 0; i < n; ++i)
    clearance[i] = q[3 * i + 2] - model.spec().environment.floor_at(q[3 * i], q[3 * i + 1]).z;
  return clearance;
}

// The end that is grounded at t = 0 (the static state); the other is the suspended end.
int suspended_end_of(const Model& model, const LineResult& line, const io::ChannelSpec& channel) {
  const std::vector<double> clearance = clearances(model, line.static_positions);
  const bool a = clearance.front() <= kGroundedClearance, b = clearance.back() <= kGroundedClearance;
  if (!model.spec().environment.has_seabed() || a == b)
    throw InputError("deck line " + std::to_string(channel.deck_line), "OUTPUTS channel \"" + channel.token + "\"",
                     "needs line " + std::to_string(line.id) + " grounded at exactly one end in its static state");
  return a ? static_cast<int>(clearance.size()) - 1 : 0;
}

Touchdown touchdown(const Model& model, const LineResult& line, const Eigen::VectorXd& q, int suspended) {
  const std::vector<double> clearance = clearances(model, q);
  const int n = static_cast<int>(clearance.size());
  const int step = suspended == 0 ? 1 : -1;
  const std::vector<double> arc = io::deformed_arc_lengths(std::span<const double>(q.data(), static_cast<std::size_t>(q.size())));
  Touchdown out;
  out.suspended_end = suspended;
  int grounded = suspended == 0 ? n - 1 : 0;  // lifted off everywhere: the grounded end itself
  for (int i = suspended; i >= 0 && i < n; i += step)
    if (clearance[i] <= kGroundedClearance) {
      grounded = i;
      break;
    }
  const int previous = grounded - step;
  if (grounded == suspended || previous < 0 || previous >= n) {
    out.position = q.segment<3>(3 * grounded);
    out.arc_length = arc[grounded];
    return out;
  }
  const double f = (clearance[previous] - kGroundedClearance) / (clearance[previous] - clearance[grounded]);
  out.position = (1.0 - f) * q.segment<3>(3 * previous) + f * q.segment<3>(3 * grounded);
  out.arc_length = (1.0 - f) * arc[previous] + f * arc[grounded];
  (void)line;
  return out;
}

double touchdown_value(const Model& model, const io::ChannelSpec& channel, const LineResult& line) {
  const int suspended = suspended_end_of(model, line, channel);
  const Touchdown now = touchdown(model, line, line.state->q, suspended);
  const Eigen::Vector3d end = line.state->q.segment<3>(3 * suspended);
  switch (channel.kind) {
    case io::ChannelKind::kTouchdownArcLength: return now.arc_length;
    case io::ChannelKind::kTouchdownPosition: return now.position[axis(channel.component)];
    case io::ChannelKind::kTouchdownLayback: return std::hypot(end.x() - now.position.x(), end.y() - now.position.y());
    case io::ChannelKind::kTouchdownExcursion: {
      const Touchdown initial = touchdown(model, line, line.static_positions, suspended);
      const Eigen::Vector3d initial_end = line.static_positions.segment<3>(3 * suspended);
      Eigen::Vector2d direction(initial_end.x() - initial.position.x(), initial_end.y() - initial.position.y());
      if (direction.norm() == 0.0) return 0.0;
      direction.normalize();
      return direction.dot(Eigen::Vector2d(now.position.x() - initial.position.x(), now.position.y() - initial.position.y()));
    }
    default: io::refuse_unevaluated(channel);
  }
}

// A prescribed body's channel: pose and rates (angles x-y'-z'' in deg, angular rates in deg/s
// and deg/s^2, global components) and the line load on it about its reference point.
double body_value(const Model& model, const io::ChannelSpec& channel) {
  using io::ChannelKind;
  const BodyResult* body = nullptr;
  for (const BodyResult& candidate : model.bodies())
    if (candidate.id == channel.object_id) body = &candidate;
  if (!body) io::refuse_unevaluated(channel);
  const int k = axis(channel.component);
  const object::RigidMotion& m = body->motion;
  switch (channel.kind) {
    case ChannelKind::kBodyPosition: return m.position[k];
    case ChannelKind::kBodyAttitude: {
      const math::Rigid6Angles angles = math::rigid6_angles_from_rotation(m.rotation);
      return math::radians_to_degrees(k == 0 ? angles.rx : k == 1 ? angles.ry : angles.rz);
    }
    case ChannelKind::kBodyVelocity: return m.velocity[k];
    case ChannelKind::kBodyAngularVelocity: return math::radians_to_degrees(m.omega[k]);
    case ChannelKind::kBodyAcceleration: return m.acceleration[k];
    case ChannelKind::kBodyAngularAcceleration: return math::radians_to_degrees(m.alpha[k]);
    case ChannelKind::kBodyForce: return body->force[k];
    case ChannelKind::kBodyMoment: return body->moment[k];
    default: io::refuse_unevaluated(channel);
  }
}

}  // namespace

io::OutputCatalog output_catalog(const Model& model) {
  io::OutputCatalog catalog;
  for (const LineResult& line : model.lines())
    catalog.lines.push_back({line.id, line.line->node_count(), false});
  for (const PointResult& point : model.points()) catalog.point_ids.push_back(point.id);
  for (const BodyResult& body : model.bodies()) catalog.body_ids.push_back(body.id);
  catalog.has_seabed = model.spec().environment.has_seabed();
  return catalog;
}

void require_evaluable(std::span<const io::ChannelSpec> channels) {
  for (const io::ChannelSpec& channel : channels) {
    const io::ChannelFamily family = io::channel_family(channel.kind);
    // Body channels exist only for the model's prescribed bodies (the catalog lists no other).
    if (family == io::ChannelFamily::kRod) io::refuse_unevaluated(channel);
  }
}

std::vector<double> node_tensions(const LineResult& line) {
  const int nodes = line.line->node_count();
  std::vector<double> tension(nodes);
  tension.front() = line.end_force.head<3>().norm();
  tension.back() = line.end_force.tail<3>().norm();
  for (int i = 1; i + 1 < nodes; ++i)
    tension[i] = 0.5 * (line.element_tension[i - 1] + line.element_tension[i]);
  return tension;
}

double channel_value(const Model& model, const io::ChannelSpec& channel) {
  using io::ChannelKind;
  switch (channel.kind) {
    case ChannelKind::kFairTension: return line_of(model, channel).end_force.head<3>().norm();
    case ChannelKind::kAnchorTension: return line_of(model, channel).end_force.tail<3>().norm();
    case ChannelKind::kFairInclination:
    case ChannelKind::kFairDeclination:
    case ChannelKind::kAnchorInclination:
    case ChannelKind::kAnchorDeclination: {
      const LineResult& line = line_of(model, channel);
      const bool at_a = channel.kind == ChannelKind::kFairInclination ||
                        channel.kind == ChannelKind::kFairDeclination;
      const io::TangentAngles angles =
          io::node_tangent_angles(positions_of(line), at_a ? 0 : line.line->node_count() - 1);
      const bool inclination = channel.kind == ChannelKind::kFairInclination ||
                               channel.kind == ChannelKind::kAnchorInclination;
      return inclination ? angles.inclination : angles.declination;
    }
    case ChannelKind::kNodeTension: {
      const LineResult& line = line_of(model, channel);
      const int node = *channel.node - 1;
      const int nodes = line.line->node_count();
      if (node == 0) return line.end_force.head<3>().norm();
      if (node == nodes - 1) return line.end_force.tail<3>().norm();
      return 0.5 * (line.element_tension[node - 1] + line.element_tension[node]);
    }
    case ChannelKind::kNodeCurvature:
      return io::node_curvatures(positions_of(line_of(model, channel)))[*channel.node - 1];
    case ChannelKind::kNodeBendMoment: return 0.0;  // EI = 0 lines carry no bending moment
    case ChannelKind::kNodePosition:
      return line_of(model, channel).state->q[3 * (*channel.node - 1) + axis(channel.component)];
    case ChannelKind::kNodeVelocity:
      return line_of(model, channel).state->v[3 * (*channel.node - 1) + axis(channel.component)];
    case ChannelKind::kNodeAcceleration:
      return line_of(model, channel).state->a[3 * (*channel.node - 1) + axis(channel.component)];
    case ChannelKind::kNodeDeclination:
      return io::node_tangent_angles(positions_of(line_of(model, channel)), *channel.node - 1).declination;
    case ChannelKind::kNodeAzimuth:
      return io::node_tangent_angles(positions_of(line_of(model, channel)), *channel.node - 1).azimuth;
    case ChannelKind::kPointPosition:
    case ChannelKind::kPointForce:
    case ChannelKind::kPointHorizontalForce: {
      const int index = model.point_index(channel.object_id);
      const PointResult& point = model.points()[index];
      if (channel.kind == ChannelKind::kPointPosition) return point.motion.position[axis(channel.component)];
      if (channel.kind == ChannelKind::kPointForce) return point.force[axis(channel.component)];
      return std::hypot(point.force.x(), point.force.y());
    }
    case ChannelKind::kBodyPosition:
    case ChannelKind::kBodyAttitude:
    case ChannelKind::kBodyVelocity:
    case ChannelKind::kBodyAngularVelocity:
    case ChannelKind::kBodyAcceleration:
    case ChannelKind::kBodyAngularAcceleration:
    case ChannelKind::kBodyForce:
    case ChannelKind::kBodyMoment:
      return body_value(model, channel);
    case ChannelKind::kTouchdownArcLength:
    case ChannelKind::kTouchdownPosition:
    case ChannelKind::kTouchdownLayback:
    case ChannelKind::kTouchdownExcursion:
      return touchdown_value(model, channel, line_of(model, channel));
    default:
      io::refuse_unevaluated(channel);
  }
}

void channel_values(const Model& model, std::span<const io::ChannelSpec> channels,
                    std::vector<double>& values) {
  values.resize(channels.size());
  for (std::size_t k = 0; k < channels.size(); ++k) values[k] = channel_value(model, channels[k]);
}

std::vector<io::StaticProfileLine> static_profile(const Model& model) {
  std::vector<io::StaticProfileLine> profile;
  for (const LineResult& line : model.lines()) {
    io::StaticProfileLine row;
    row.line_id = line.id;
    const std::span<const double> positions = positions_of(line);
    row.positions.assign(positions.begin(), positions.end());
    row.arc_length = io::deformed_arc_lengths(positions);
    row.tension = node_tensions(line);
    row.curvature = io::node_curvatures(positions);
    row.bend_moment.assign(line.line->node_count(), 0.0);
    for (int i = 0; i < line.line->node_count(); ++i) {
      const io::TangentAngles angles = io::node_tangent_angles(positions, i);
      row.declination.push_back(angles.declination);
      row.azimuth.push_back(angles.azimuth);
    }
    profile.push_back(std::move(row));
  }
  return profile;
}

io::StaticsReport statics_report(const Model& model) {
  io::StaticsReport report;
  const env::Environment& environment = model.spec().environment;
  for (const LineResult& line : model.lines()) {
    io::StaticsLine out;
    out.id = line.id;
    const int n = line.line->node_count();
    const Eigen::VectorXd& q = line.state->q;
    for (int k = 0; k < 3; ++k) {
      out.end_a.position[k] = q[k];
      out.end_b.position[k] = q[3 * (n - 1) + k];
      out.end_a.force[k] = line.end_force[k];
      out.end_b.force[k] = line.end_force[3 + k];
    }
    out.end_a.tension = line.end_force.head<3>().norm();
    out.end_b.tension = line.end_force.tail<3>().norm();
    out.nodes.assign(q.data(), q.data() + q.size());
    out.node_tension = node_tensions(line);
    if (environment.has_seabed()) {
      std::vector<double> floor(n);
      for (int i = 0; i < n; ++i) floor[i] = environment.floor_at(q[3 * i], q[3 * i + 1]).z;
      out.seabed_length = io::seabed_length(positions_of(line), floor);
    }
    report.lines.push_back(std::move(out));
  }
  for (const PointResult& point : model.points()) {
    io::StaticsPoint out;
    out.id = point.id;
    for (int k = 0; k < 3; ++k) {
      out.position[k] = point.motion.position[k];
      out.force[k] = point.force[k];
    }
    report.points.push_back(out);
  }
  return report;
}

}  // namespace cabledyn::model
