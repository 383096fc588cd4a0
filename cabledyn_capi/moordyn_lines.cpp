// The MoorDyn face's line getters (Line.h): geometry, tensions and loads of a line's nodes, in
// MoorDyn's node order (node 0 at the deck's AttachA).
#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "cabledyn_core/io/node_geometry.hpp"
#include "moordyn_objects.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;
using namespace cabledyn::moordyn_face::objects;

}  // namespace

extern "C" {

int MoorDyn_GetLineID(MoorDynLine l, int* id) {
  return line_call(l, "MoorDyn_GetLineID", [&](System& s, int k) {
    face::require_pointer(id, "MoorDyn_GetLineID", "id");
    *id = s.spec.lines[k].id;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineN(MoorDynLine l, unsigned int* n) {
  return line_call(l, "MoorDyn_GetLineN", [&](System& s, int k) {
    face::require_pointer(n, "MoorDyn_GetLineN", "n");
    *n = segments(s, k);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNumberNodes(MoorDynLine l, unsigned int* n) {
  return line_call(l, "MoorDyn_GetLineNumberNodes", [&](System& s, int k) {
    face::require_pointer(n, "MoorDyn_GetLineNumberNodes", "n");
    *n = segments(s, k) + 1;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineUnstretchedLength(MoorDynLine l, double* ul) {
  return line_call(l, "MoorDyn_GetLineUnstretchedLength", [&](System& s, int k) {
    face::require_pointer(ul, "MoorDyn_GetLineUnstretchedLength", "ul");
    *ul = line_of(s, k).line->unstretched_length();
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodePos(MoorDynLine l, unsigned int i, double pos[3]) {
  const char* const function = "MoorDyn_GetLineNodePos";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(pos, function, "pos");
    write3(node_position(s, k, core_node(s, k, i, function)), pos);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeVel(MoorDynLine l, unsigned int i, double vel[3]) {
  const char* const function = "MoorDyn_GetLineNodeVel";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(vel, function, "vel");
    write3(line_of(s, k).state->v.segment<3>(3 * core_node(s, k, i, function)), vel);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeTen(MoorDynLine l, unsigned int i, double t[3]) {
  const char* const function = "MoorDyn_GetLineNodeTen";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(t, function, "t");
    core_node(s, k, i, function);
    write3(node_tension(s, k, i), t);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeBendStiff(MoorDynLine l, unsigned int i, double t[3]) {
  const char* const function = "MoorDyn_GetLineNodeBendStiff";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(t, function, "t");
    core_node(s, k, i, function);
    write3(Eigen::Vector3d::Zero(), t);  // EI = 0
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeWeight(MoorDynLine l, unsigned int i, double f[3]) {
  const char* const function = "MoorDyn_GetLineNodeWeight";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(f, function, "f");
    const int node = core_node(s, k, i, function);
    const auto& elements = line_of(s, k).line->elements();
    double weight = 0.0;  // half of each adjacent element's submerged weight
    if (node > 0) weight += 0.5 * elements[node - 1].submerged_weight * elements[node - 1].params.unstretched_length;
    if (node < static_cast<int>(elements.size()))
      weight += 0.5 * elements[node].submerged_weight * elements[node].params.unstretched_length;
    write3(Eigen::Vector3d(0.0, 0.0, -weight), f);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeForce(MoorDynLine l, unsigned int i, double f[3]) {
  (void)i;
  (void)f;
  return not_built(l, Kind::kLine, "MoorDyn_GetLineNodeForce", "a node's net force (the implicit step keeps no per-node force)");
}
int MoorDyn_GetLineNodeDrag(MoorDynLine l, unsigned int i, double f[3]) {
  (void)i;
  (void)f;
  return not_built(l, Kind::kLine, "MoorDyn_GetLineNodeDrag", "a node's drag force apart from its other loads");
}
int MoorDyn_GetLineNodeFroudeKrilov(MoorDynLine l, unsigned int i, double f[3]) {
  (void)i;
  (void)f;
  return not_built(l, Kind::kLine, "MoorDyn_GetLineNodeFroudeKrilov", "a node's Froude-Krylov force apart from its other loads");
}
int MoorDyn_GetLineNodeSeabedForce(MoorDynLine l, unsigned int i, double f[3]) {
  (void)i;
  (void)f;
  return not_built(l, Kind::kLine, "MoorDyn_GetLineNodeSeabedForce", "a node's seabed force apart from its other loads");
}
int MoorDyn_GetLineNodeCurv(MoorDynLine l, unsigned int i, double* c) {
  const char* const function = "MoorDyn_GetLineNodeCurv";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(c, function, "c");
    const int node = core_node(s, k, i, function);
    const auto& q = line_of(s, k).state->q;
    *c = cabledyn::io::node_curvatures(std::span<const double>(q.data(), static_cast<std::size_t>(q.size())))[node];
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeM(MoorDynLine l, unsigned int i, double m[3][3]) {
  (void)i;
  (void)m;
  return not_built(l, Kind::kLine, "MoorDyn_GetLineNodeM", "a node's mass matrix apart from the line's");
}
int MoorDyn_GetLineFairTen(MoorDynLine l, double* t) {
  return line_call(l, "MoorDyn_GetLineFairTen", [&](System& s, int k) {
    face::require_pointer(t, "MoorDyn_GetLineFairTen", "t");
    *t = node_tension(s, k, segments(s, k)).norm();
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineMaxTen(MoorDynLine l, double* t) {
  return line_call(l, "MoorDyn_GetLineMaxTen", [&](System& s, int k) {
    face::require_pointer(t, "MoorDyn_GetLineMaxTen", "t");
    double largest = 0.0;
    for (unsigned i = 0; i < segments(s, k); ++i) largest = std::max(largest, node_tension(s, k, i).norm());
    *t = largest;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_SaveLineVTK(MoorDynLine l, const char* filename) {
  (void)filename;
  return not_built(l, Kind::kLine, "MoorDyn_SaveLineVTK", "VTK output");
}

}  // extern "C"
