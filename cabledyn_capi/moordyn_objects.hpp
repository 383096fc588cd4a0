// Shared by the MoorDyn face's object calls (moordyn_objects.cpp counts and handles,
// moordyn_lines.cpp line getters, moordyn_line_setters.cpp line setters and BreakLine,
// moordyn_points.cpp, moordyn_bodies_rods.cpp): how a handle's index reaches the model's line
// or point (a line handle reaches an EI = 0 line or a bending cable: line_ref, line_view), and
// MoorDyn's node order (node 0 at the deck's AttachA, whichever end the core calls End A:
// System::line_swapped, System::hermite_swapped).
#pragma once

#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "moordyn_system.hpp"

namespace cabledyn::moordyn_face::objects {

using Kind = ObjectHandle::Kind;

using LineRef = moordyn_face::LineRef;

/// The model line a MoorDyn line handle's index (its deck LINES position) reaches: a bending
/// cable or an EI = 0 line, with its index into Model::hermite_lines() or Model::lines().
inline LineRef line_ref(const System& s, int handle_index) {
  if (handle_index < 0 || handle_index >= static_cast<int>(s.line_refs.size()))
    throw InputError("MoorDyn line handle", "index", "is out of range (internal)", std::to_string(handle_index));
  return s.line_refs[static_cast<std::size_t>(handle_index)];
}

/// The model's EI = 0 line l (an index into Model::lines(): line_ref(...).index).
inline const model::LineResult& line_of(const System& s, int l) {
  const auto& lines = s.model().lines();
  if (l < 0 || l >= static_cast<int>(lines.size()))
    throw InputError("MoorDyn line", "EI = 0 line index", "is out of range (internal)", std::to_string(l));
  return lines[static_cast<std::size_t>(l)];
}
/// The model's bending cable h (an index into Model::hermite_lines()).
inline const model::HermiteLineResult& hermite_of(const System& s, int h) {
  const auto& lines = s.model().hermite_lines();
  if (h < 0 || h >= static_cast<int>(lines.size()))
    throw InputError("MoorDyn line", "bending cable index", "is out of range (internal)", std::to_string(h));
  return lines[static_cast<std::size_t>(h)];
}

/// A line of either kind as the getters read it. Node vectors hold 3 values per node in the
/// core's order (End A first); `swapped` says the deck's AttachA is the core's End B.
struct LineView {
  LineRef ref;
  int id{0};
  bool swapped{false};
  unsigned segments{0};
  double unstretched_length{0.0};
  const Eigen::VectorXd* positions{nullptr};
  const Eigen::VectorXd* velocities{nullptr};
  const std::vector<double>* element_tension{nullptr};
  const Eigen::Matrix<double, 6, 1>* end_force{nullptr};
};

inline LineView line_view(const System& s, int handle_index) {
  LineView view;
  view.ref = line_ref(s, handle_index);
  if (view.ref.bending) {
    const model::HermiteLineResult& line = hermite_of(s, view.ref.index);
    view.id = line.id;
    view.swapped = s.hermite_swapped[static_cast<std::size_t>(view.ref.index)];
    view.segments = static_cast<unsigned>(line.line->element_count());
    view.unstretched_length = line.line->unstretched_length();
    view.positions = &line.positions;
    view.velocities = &line.velocities;
    view.element_tension = &line.element_tension;
    view.end_force = &line.end_force;
  } else {
    const model::LineResult& line = line_of(s, view.ref.index);
    view.id = line.id;
    view.swapped = s.line_swapped[static_cast<std::size_t>(view.ref.index)];
    view.segments = static_cast<unsigned>(line.line->element_count());
    view.unstretched_length = line.line->unstretched_length();
    view.positions = &line.state->q;
    view.velocities = &line.state->v;
    view.element_tension = &line.element_tension;
    view.end_force = &line.end_force;
  }
  return view;
}

/// The core's node of MoorDyn's node i (range checked).
inline int core_node(const LineView& line, unsigned i, const char* function) {
  const unsigned n = line.segments;
  if (i > n)
    throw InputError(function, "node index",
                     "is out of range: line " + std::to_string(line.id) + " has nodes 0 .. " + std::to_string(n),
                     std::to_string(i));
  return static_cast<int>(line.swapped ? n - i : i);
}

inline void write3(const Eigen::Vector3d& v, double* out) {
  for (int c = 0; c < 3; ++c) out[c] = v[c];
}

inline Eigen::Vector3d node_position(const LineView& line, int node) { return line.positions->segment<3>(3 * node); }
inline Eigen::Vector3d node_velocity(const LineView& line, int node) { return line.velocities->segment<3>(3 * node); }

/// Tension vector of MoorDyn's segment k (from node k toward node k + 1, N): the element's
/// tension along its chord.
inline Eigen::Vector3d segment_tension(const LineView& line, unsigned k) {
  const unsigned n = line.segments;
  const int from = static_cast<int>(line.swapped ? n - k : k), to = static_cast<int>(line.swapped ? n - k - 1 : k + 1);
  const int element = static_cast<int>(line.swapped ? n - 1 - k : k);
  const Eigen::Vector3d axis = node_position(line, to) - node_position(line, from);
  const double length = axis.norm();
  if (!(length > 0.0)) return Eigen::Vector3d::Zero();
  return (((*line.element_tension)[static_cast<std::size_t>(element)] / length) * axis).eval();
}

/// MoorDyn's node tension: the adjacent segment's at an end, the mean of both inside.
inline Eigen::Vector3d node_tension(const LineView& line, unsigned i) {
  const unsigned n = line.segments;
  if (i == 0) return segment_tension(line, 0);
  if (i == n) return segment_tension(line, n - 1);
  return 0.5 * (segment_tension(line, i - 1) + segment_tension(line, i));
}

/// The line's force on the point at the deck's AttachA (end 0) or AttachB (end 1), N.
inline Eigen::Vector3d end_force(const LineView& line, int deck_end) {
  const bool core_end_b = (deck_end == 1) != line.swapped;
  return line.end_force->segment<3>(core_end_b ? 3 : 0);
}

/// The id of the point at the deck's AttachA (end 0) or AttachB (end 1) of line handle l now:
/// after a MoorDyn_BreakLine the end sits on the new free point, which has no MoorDyn handle.
inline int attached_point(const System& s, int handle_index, int deck_end) {
  const LineRef ref = line_ref(s, handle_index);
  const auto k = static_cast<std::size_t>(ref.index);
  const bool swapped = ref.bending ? s.hermite_swapped[k] : s.line_swapped[k];
  const int end_a = ref.bending ? s.spec.hermite_lines[k].end_a_point : s.spec.lines[k].end_a_point;
  const int end_b = ref.bending ? s.spec.hermite_lines[k].end_b_point : s.spec.lines[k].end_b_point;
  int point = ((deck_end == 1) != swapped) ? end_b : end_a;
  if (!ref.bending)  // bending cables are never detached (BreakLine refuses them)
    for (const model::Model::HostDetachment& d : s.model().host_detachments())
      if (d.line == s.spec.lines[k].id && d.point == point) point = d.reserve_point;
  return point;
}

template <class Body>
int line_call(MoorDynLine l, const char* function, Body&& body) {
  return object_entry(l, Kind::kLine, function, [&](System& s, int index) { return body(s, index); });
}

template <class Body>
int point_call(MoorDynPoint p, const char* function, Body&& body) {
  return object_entry(p, Kind::kPoint, function, [&](System& s, int index) { return body(s, index); });
}

inline int not_built(const void* object, Kind kind, const char* function, const std::string& what) {
  return object_entry(object, kind, function, [&](System& s, int) {
    return refuse(&s, function, what + " is not built in CableDyn", MOORDYN_NON_IMPLEMENTED);
  });
}

}  // namespace cabledyn::moordyn_face::objects
