#include "cabledyn_core/model/model_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/io/node_geometry.hpp"
#include "cabledyn_core/line/hermite_element_extrema.hpp"
#include "cabledyn_core/math/euler_angles.hpp"

namespace cabledyn::model {
namespace {

// One line as the channels see it, EI = 0 or bending cable: node centreline values (3 per
// node), end forces, element tensions, and for a bending cable its exact nodal tangents,
// curvature and bending moment.
struct LineView {
  int id{0};
  int nodes{0};
  const Eigen::VectorXd* q{nullptr};  // 3 n positions
  const Eigen::VectorXd* v{nullptr};
  const Eigen::VectorXd* a{nullptr};
  const Eigen::VectorXd* static_q{nullptr};
  const std::vector<double>* element_tension{nullptr};
  Eigen::Matrix<double, 6, 1> end_force{Eigen::Matrix<double, 6, 1>::Zero()};
  const HermiteLineResult* hermite{nullptr};
  const LineResult* tension_line{nullptr};

  std::span<const double> positions() const { return {q->data(), static_cast<std::size_t>(q->size())}; }
  io::TangentAngles angles(int node) const {
    // A bending cable carries its tangent m_i exactly; an EI = 0 line takes it from the nodes.
    if (hermite) return io::tangent_angles(hermite->state->q.segment<3>(6 * node + 3));
    return io::node_tangent_angles(positions(), node);
  }
  std::vector<double> curvature() const {
    return hermite ? hermite->node_curvature : io::node_curvatures(positions());
  }
  double curvature_at(int node) const {
    return hermite ? hermite->node_curvature[node] : io::node_curvatures(positions())[node];
  }
  double bend_moment_at(int node) const { return hermite ? hermite->node_bend_moment[node] : 0.0; }
  std::vector<double> bend_moment() const {
    return hermite ? hermite->node_bend_moment : std::vector<double>(nodes, 0.0);
  }
  // Ten<L>N<J>: the line-end force at the ends; inside, the mean of the two neighbouring element
  // tensions (length-weighted on a bending cable).
  double node_tension(int node) const {
    if (node == 0) return end_force.head<3>().norm();
    if (node == nodes - 1) return end_force.tail<3>().norm();
    const std::vector<double>& t = *element_tension;
    if (!hermite) return 0.5 * (t[node - 1] + t[node]);
    const auto& elements = hermite->line->elements();
    const double l0 = elements[node - 1].params.unstretched_length, l1 = elements[node].params.unstretched_length;
    return (l0 * t[node - 1] + l1 * t[node]) / (l0 + l1);
  }
  std::vector<double> node_tensions() const {
    std::vector<double> out(nodes);
    for (int i = 0; i < nodes; ++i) out[i] = node_tension(i);
    return out;
  }
};

LineView view_of(const LineResult& line) {
  LineView view;
  view.id = line.id;
  view.nodes = line.line->node_count();
  view.q = &line.state->q;
  view.v = &line.state->v;
  view.a = &line.state->a;
  view.static_q = &line.static_positions;
  view.element_tension = &line.element_tension;
  view.end_force = line.end_force;
  view.tension_line = &line;
  return view;
}

LineView view_of(const HermiteLineResult& line) {
  LineView view;
  view.id = line.id;
  view.nodes = line.line->node_count();
  view.q = &line.positions;
  view.v = &line.velocities;
  view.a = &line.accelerations;
  view.static_q = &line.static_positions;
  view.element_tension = &line.element_tension;
  view.end_force = line.end_force;
  view.hermite = &line;
  return view;
}

// Every line of the model in deck order of kind: the EI = 0 lines, then the bending cables.
std::vector<LineView> all_lines(const Model& model) {
  std::vector<LineView> views;
  for (const LineResult& line : model.lines()) views.push_back(view_of(line));
  for (const HermiteLineResult& line : model.hermite_lines()) views.push_back(view_of(line));
  std::stable_sort(views.begin(), views.end(), [](const LineView& a, const LineView& b) { return a.id < b.id; });
  return views;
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

LineView line_of(const Model& model, const io::ChannelSpec& channel) {
  const int index = model.line_index(channel.object_id);
  if (index >= 0) return view_of(model.lines()[index]);
  const int cable = model.hermite_line_index(channel.object_id);
  if (cable >= 0) return view_of(model.hermite_lines()[cable]);
  throw InputError("deck line " + std::to_string(channel.deck_line), "OUTPUTS channel \"" + channel.token + "\"",
                   "names a line that does not exist");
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
int suspended_end_of(const Model& model, const LineView& line, const io::ChannelSpec& channel) {
  const std::vector<double> clearance = clearances(model, *line.static_q);
  const bool a = clearance.front() <= kGroundedClearance, b = clearance.back() <= kGroundedClearance;
  if (!model.spec().environment.has_seabed() || a == b)
    throw InputError("deck line " + std::to_string(channel.deck_line), "OUTPUTS channel \"" + channel.token + "\"",
                     "needs line " + std::to_string(line.id) + " grounded at exactly one end in its static state");
  return a ? static_cast<int>(clearance.size()) - 1 : 0;
}

Touchdown touchdown(const Model& model, const Eigen::VectorXd& q, int suspended) {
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
  return out;
}

double touchdown_value(const Model& model, const io::ChannelSpec& channel, const LineView& line) {
  const int suspended = suspended_end_of(model, line, channel);
  const Touchdown now = touchdown(model, *line.q, suspended);
  const Eigen::Vector3d end = line.q->segment<3>(3 * suspended);
  switch (channel.kind) {
    case io::ChannelKind::kTouchdownArcLength: return now.arc_length;
    case io::ChannelKind::kTouchdownPosition: return now.position[axis(channel.component)];
    case io::ChannelKind::kTouchdownLayback: return std::hypot(end.x() - now.position.x(), end.y() - now.position.y());
    case io::ChannelKind::kTouchdownExcursion: {
      const Touchdown initial = touchdown(model, *line.static_q, suspended);
      const Eigen::Vector3d initial_end = line.static_q->segment<3>(3 * suspended);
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
  for (const HermiteLineResult& line : model.hermite_lines())
    catalog.lines.push_back({line.id, line.line->node_count(), true});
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

std::vector<double> node_tensions(const LineResult& line) { return view_of(line).node_tensions(); }

std::vector<double> node_tensions(const HermiteLineResult& line) { return view_of(line).node_tensions(); }

double channel_value(const Model& model, const io::ChannelSpec& channel) {
  using io::ChannelKind;
  switch (channel.kind) {
    case ChannelKind::kFairTension: return line_of(model, channel).end_force.head<3>().norm();
    case ChannelKind::kAnchorTension: return line_of(model, channel).end_force.tail<3>().norm();
    case ChannelKind::kFairInclination:
    case ChannelKind::kFairDeclination:
    case ChannelKind::kAnchorInclination:
    case ChannelKind::kAnchorDeclination: {
      const LineView line = line_of(model, channel);
      const bool at_a = channel.kind == ChannelKind::kFairInclination ||
                        channel.kind == ChannelKind::kFairDeclination;
      const io::TangentAngles angles = line.angles(at_a ? 0 : line.nodes - 1);
      const bool inclination = channel.kind == ChannelKind::kFairInclination ||
                               channel.kind == ChannelKind::kAnchorInclination;
      return inclination ? angles.inclination : angles.declination;
    }
    case ChannelKind::kNodeTension: return line_of(model, channel).node_tension(*channel.node - 1);
    case ChannelKind::kNodeCurvature: return line_of(model, channel).curvature_at(*channel.node - 1);
    case ChannelKind::kNodeBendMoment: return line_of(model, channel).bend_moment_at(*channel.node - 1);
    case ChannelKind::kNodePosition:
      return (*line_of(model, channel).q)[3 * (*channel.node - 1) + axis(channel.component)];
    case ChannelKind::kNodeVelocity:
      return (*line_of(model, channel).v)[3 * (*channel.node - 1) + axis(channel.component)];
    case ChannelKind::kNodeAcceleration:
      return (*line_of(model, channel).a)[3 * (*channel.node - 1) + axis(channel.component)];
    case ChannelKind::kNodeDeclination: return line_of(model, channel).angles(*channel.node - 1).declination;
    case ChannelKind::kNodeAzimuth: return line_of(model, channel).angles(*channel.node - 1).azimuth;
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
  for (const LineView& line : all_lines(model)) {
    io::StaticProfileLine row;
    row.line_id = line.id;
    const std::span<const double> positions = line.positions();
    row.positions.assign(positions.begin(), positions.end());
    row.arc_length = io::deformed_arc_lengths(positions);
    row.tension = line.node_tensions();
    row.curvature = line.curvature();
    row.bend_moment = line.bend_moment();
    for (int i = 0; i < line.nodes; ++i) {
      const io::TangentAngles angles = line.angles(i);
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
  for (const LineView& line : all_lines(model)) {
    io::StaticsLine out;
    out.id = line.id;
    const int n = line.nodes;
    const Eigen::VectorXd& q = *line.q;
    for (int k = 0; k < 3; ++k) {
      out.end_a.position[k] = q[k];
      out.end_b.position[k] = q[3 * (n - 1) + k];
      out.end_a.force[k] = line.end_force[k];
      out.end_b.force[k] = line.end_force[3 + k];
    }
    out.end_a.tension = line.end_force.head<3>().norm();
    out.end_b.tension = line.end_force.tail<3>().norm();
    out.nodes.assign(q.data(), q.data() + q.size());
    out.node_tension = line.node_tensions();
    if (environment.has_seabed()) {
      std::vector<double> floor(n);
      for (int i = 0; i < n; ++i) floor[i] = environment.floor_at(q[3 * i], q[3 * i + 1]).z;
      out.seabed_length = io::seabed_length(line.positions(), floor);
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

std::vector<io::ElementExtremaLine> element_extrema(const Model& model) {
  std::vector<io::ElementExtremaLine> tables;
  for (const HermiteLineResult& cable : model.hermite_lines()) {
    io::ElementExtremaLine table;
    table.line_id = cable.id;
    for (const line::HermiteElementExtrema& e : line::hermite_element_extrema(*cable.line, cable.state->q))
      table.elements.push_back({e.arc_start, e.arc_end, e.peak_curvature.xi, e.peak_curvature.value,
                                e.bend_moment_at_peak, e.minimum_axial.value, e.minimum_axial.xi,
                                e.maximum_axial.value, e.maximum_axial.xi});
    tables.push_back(std::move(table));
  }
  return tables;
}

}  // namespace cabledyn::model
