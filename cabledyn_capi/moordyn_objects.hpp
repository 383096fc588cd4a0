// Shared by the MoorDyn face's object calls (moordyn_objects.cpp counts and handles,
// moordyn_lines.cpp line getters, moordyn_line_setters.cpp line setters and BreakLine,
// moordyn_points.cpp, moordyn_bodies_rods.cpp): how a handle's index reaches the model's line
// or point, and MoorDyn's node order (node 0 at the deck's AttachA, whichever end the core
// calls End A: System::line_swapped).
#pragma once

#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "moordyn_system.hpp"

namespace cabledyn::moordyn_face::objects {

using Kind = ObjectHandle::Kind;

/// Which of the model's lines a MoorDyn line handle (its index in System::lines) reaches.
struct LineRef {
  bool bending{false};  ///< a finite-EI cable (Model::hermite_lines) rather than an EI = 0 line
  int index{0};         ///< into Model::lines() or Model::hermite_lines()
};
inline LineRef line_ref(const System&, int handle_index) { return {false, handle_index}; }

inline const model::LineResult& line_of(const System& s, int l) { return s.model().lines()[l]; }

inline unsigned segments(const System& s, int l) { return static_cast<unsigned>(line_of(s, l).line->element_count()); }

/// The core's node of MoorDyn's node i (range checked).
inline int core_node(const System& s, int l, unsigned i, const char* function) {
  const unsigned n = segments(s, l);
  if (i > n)
    throw InputError(function, "node index",
                     "is out of range: line " + std::to_string(line_of(s, l).id) + " has nodes 0 .. " + std::to_string(n),
                     std::to_string(i));
  return static_cast<int>(s.line_swapped[l] ? n - i : i);
}

inline void write3(const Eigen::Vector3d& v, double* out) {
  for (int c = 0; c < 3; ++c) out[c] = v[c];
}

inline Eigen::Vector3d node_position(const System& s, int l, int node) { return line_of(s, l).state->q.segment<3>(3 * node); }

/// Tension vector of MoorDyn's segment k (from node k toward node k + 1, N).
inline Eigen::Vector3d segment_tension(const System& s, int l, unsigned k) {
  const unsigned n = segments(s, l);
  const bool swapped = s.line_swapped[l];
  const int from = static_cast<int>(swapped ? n - k : k), to = static_cast<int>(swapped ? n - k - 1 : k + 1);
  const int element = static_cast<int>(swapped ? n - 1 - k : k);
  const Eigen::Vector3d axis = node_position(s, l, to) - node_position(s, l, from);
  const double length = axis.norm();
  if (!(length > 0.0)) return Eigen::Vector3d::Zero();
  return ((line_of(s, l).element_tension[element] / length) * axis).eval();
}

/// MoorDyn's node tension: the adjacent segment's at an end, the mean of both inside.
inline Eigen::Vector3d node_tension(const System& s, int l, unsigned i) {
  const unsigned n = segments(s, l);
  if (i == 0) return segment_tension(s, l, 0);
  if (i == n) return segment_tension(s, l, n - 1);
  return 0.5 * (segment_tension(s, l, i - 1) + segment_tension(s, l, i));
}

/// The line's force on the point at the deck's AttachA (end 0) or AttachB (end 1), N.
inline Eigen::Vector3d end_force(const System& s, int l, int deck_end) {
  const bool core_end_b = (deck_end == 1) != s.line_swapped[l];
  return line_of(s, l).end_force.segment<3>(core_end_b ? 3 : 0);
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
