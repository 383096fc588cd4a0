// The MoorDyn face's object calls (MoorDyn2.h counts and handles, Line.h, Point.h, Rod.h,
// Body.h, GetFASTtens, BreakLine). Lines are read in MoorDyn's node order: node 0 at the deck's
// AttachA, whichever end the core calls End A (System::line_swapped).
#include <cmath>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/io/node_geometry.hpp"
#include "moordyn_system.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::ObjectHandle;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;
using Kind = ObjectHandle::Kind;

const cabledyn::model::LineResult& line_of(const System& s, int l) { return s.model().lines()[l]; }

unsigned segments(const System& s, int l) { return static_cast<unsigned>(line_of(s, l).line->element_count()); }

// The core's node of MoorDyn's node i (range checked).
int core_node(const System& s, int l, unsigned i, const char* function) {
  const unsigned n = segments(s, l);
  if (i > n)
    throw InputError(function, "node index", "is out of range: line " + std::to_string(line_of(s, l).id) + " has nodes 0 .. " +
                                                 std::to_string(n),
                     std::to_string(i));
  return static_cast<int>(s.line_swapped[l] ? n - i : i);
}

void write3(const Eigen::Vector3d& v, double* out) {
  for (int c = 0; c < 3; ++c) out[c] = v[c];
}

Eigen::Vector3d node_position(const System& s, int l, int node) {
  return line_of(s, l).state->q.segment<3>(3 * node);
}

// Tension vector of MoorDyn's segment k (from node k toward node k + 1, N).
Eigen::Vector3d segment_tension(const System& s, int l, unsigned k) {
  const unsigned n = segments(s, l);
  const bool swapped = s.line_swapped[l];
  const int from = static_cast<int>(swapped ? n - k : k), to = static_cast<int>(swapped ? n - k - 1 : k + 1);
  const int element = static_cast<int>(swapped ? n - 1 - k : k);
  const Eigen::Vector3d axis = node_position(s, l, to) - node_position(s, l, from);
  const double length = axis.norm();
  if (!(length > 0.0)) return Eigen::Vector3d::Zero();
  return ((line_of(s, l).element_tension[element] / length) * axis).eval();
}

// MoorDyn's node tension: the adjacent segment's at an end, the mean of both inside.
Eigen::Vector3d node_tension(const System& s, int l, unsigned i) {
  const unsigned n = segments(s, l);
  if (i == 0) return segment_tension(s, l, 0);
  if (i == n) return segment_tension(s, l, n - 1);
  return 0.5 * (segment_tension(s, l, i - 1) + segment_tension(s, l, i));
}

// The line's force on the point at the deck's AttachA (end 0) or AttachB (end 1), N.
Eigen::Vector3d end_force(const System& s, int l, int deck_end) {
  const bool core_end_b = (deck_end == 1) != s.line_swapped[l];
  return line_of(s, l).end_force.segment<3>(core_end_b ? 3 : 0);
}

int line_call(MoorDynLine l, const char* function, auto&& body) {
  return face::object_entry(l, Kind::kLine, function, [&](System& s, int index) { return body(s, index); });
}

int point_call(MoorDynPoint p, const char* function, auto&& body) {
  return face::object_entry(p, Kind::kPoint, function, [&](System& s, int index) { return body(s, index); });
}

int not_built(const void* object, Kind kind, const char* function, const std::string& what) {
  return face::object_entry(object, kind, function, [&](System& s, int) {
    return face::refuse(&s, function, what + " is not built in CableDyn", MOORDYN_NON_IMPLEMENTED);
  });
}

// Bodies and rods: no handle exists, so every call meets a handle that is not one.
int no_such_object(const char* function, const char* what) {
  return face::refuse(nullptr, function, std::string("not a ") + what + " handle: this build has no " + what +
                                             "s (a deck with them is refused)",
                      MOORDYN_INVALID_VALUE);
}

template <class Handle>
Handle object_handle(MoorDyn system, unsigned index, const char* function, bool lines) {
  Handle found = nullptr;
  face::system_entry(system, function, [&](System& s) {
    auto& list = lines ? s.lines : s.points;
    if (index < 1 || index > list.size())
      return face::refuse(&s, function, "there is no " + std::string(lines ? "line " : "point ") + std::to_string(index) +
                                            " (1-based; the system has " + std::to_string(list.size()) + ")",
                          MOORDYN_INVALID_VALUE);
    found = reinterpret_cast<Handle>(&list[index - 1]);
    return MOORDYN_SUCCESS;
  });
  return found;
}

int count_call(MoorDyn system, unsigned* n, const char* function, auto&& count) {
  return face::system_entry(system, function, [&](System& s) {
    face::require_pointer(n, function, "n");
    *n = count(s);
    return MOORDYN_SUCCESS;
  });
}

}  // namespace

extern "C" {

// ---- counts and handles ----
int MoorDyn_GetNumberBodies(MoorDyn system, unsigned int* n) {
  return count_call(system, n, "MoorDyn_GetNumberBodies", [](System&) { return 0u; });
}
MoorDynBody MoorDyn_GetBody(MoorDyn system, unsigned int b) {
  face::system_entry(system, "MoorDyn_GetBody", [&](System& s) {
    return face::refuse(&s, "MoorDyn_GetBody", "there is no body " + std::to_string(b) + " (the system has 0)",
                        MOORDYN_INVALID_VALUE);
  });
  return nullptr;
}
int MoorDyn_GetNumberRods(MoorDyn system, unsigned int* n) {
  return count_call(system, n, "MoorDyn_GetNumberRods", [](System&) { return 0u; });
}
MoorDynRod MoorDyn_GetRod(MoorDyn system, unsigned int r) {
  face::system_entry(system, "MoorDyn_GetRod", [&](System& s) {
    return face::refuse(&s, "MoorDyn_GetRod", "there is no rod " + std::to_string(r) + " (the system has 0)",
                        MOORDYN_INVALID_VALUE);
  });
  return nullptr;
}
int MoorDyn_GetNumberPoints(MoorDyn system, unsigned int* n) {
  return count_call(system, n, "MoorDyn_GetNumberPoints", [](System& s) { return static_cast<unsigned>(s.points.size()); });
}
MoorDynPoint MoorDyn_GetPoint(MoorDyn system, unsigned int c) {
  return object_handle<MoorDynPoint>(system, c, "MoorDyn_GetPoint", false);
}
int MoorDyn_GetNumberLines(MoorDyn system, unsigned int* n) {
  return count_call(system, n, "MoorDyn_GetNumberLines", [](System& s) { return static_cast<unsigned>(s.lines.size()); });
}
MoorDynLine MoorDyn_GetLine(MoorDyn system, unsigned int l) {
  return object_handle<MoorDynLine>(system, l, "MoorDyn_GetLine", true);
}

int MoorDyn_GetFASTtens(MoorDyn system, const int* numLines, float FairHTen[], float FairVTen[], float AnchHTen[],
                        float AnchVTen[]) {
  const char* const function = "MoorDyn_GetFASTtens";
  return face::system_entry(system, function, [&](System& s) {
    face::require_pointer(numLines, function, "numLines");
    if (*numLines < 0 || static_cast<std::size_t>(*numLines) > s.lines.size())
      throw InputError(function, "numLines", "must be in [0, " + std::to_string(s.lines.size()) + "]",
                       std::to_string(*numLines));
    if (*numLines > 0) {
      face::require_pointer(FairHTen, function, "FairHTen");
      face::require_pointer(FairVTen, function, "FairVTen");
      face::require_pointer(AnchHTen, function, "AnchHTen");
      face::require_pointer(AnchVTen, function, "AnchVTen");
    }
    for (int l = 0; l < *numLines; ++l) {
      const Eigen::Vector3d fair = end_force(s, l, 1), anchor = end_force(s, l, 0);
      FairHTen[l] = static_cast<float>(fair.head<2>().norm());
      FairVTen[l] = static_cast<float>(-fair.z());
      AnchHTen[l] = static_cast<float>(anchor.head<2>().norm());
      AnchVTen[l] = static_cast<float>(anchor.z());
    }
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_BreakLine(MoorDyn system, MoorDynPoint point, MoorDynLine line) {
  (void)point;
  (void)line;
  return face::system_entry(system, "MoorDyn_BreakLine", [&](System& s) {
    return face::refuse(&s, "MoorDyn_BreakLine", "line failure is not built in CableDyn; no line was detached",
                        MOORDYN_NON_IMPLEMENTED);
  });
}

// ---- lines ----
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
int MoorDyn_SetLineUnstretchedLength(MoorDynLine l, double ul) {
  (void)ul;
  return not_built(l, Kind::kLine, "MoorDyn_SetLineUnstretchedLength", "changing a line's length (line control)");
}
int MoorDyn_SetLineUnstretchedLengthVel(MoorDynLine l, double v) {
  (void)v;
  return not_built(l, Kind::kLine, "MoorDyn_SetLineUnstretchedLengthVel", "changing a line's length (line control)");
}
int MoorDyn_IsLineConstantEA(MoorDynLine l, int* b) {
  return line_call(l, "MoorDyn_IsLineConstantEA", [&](System& s, int k) {
    face::require_pointer(b, "MoorDyn_IsLineConstantEA", "b");
    const auto& elements = line_of(s, k).line->elements();
    *b = 1;
    for (const auto& element : elements)
      if (element.params.axial_stiffness != elements.front().params.axial_stiffness) *b = 0;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineConstantEA(MoorDynLine l, double* EA) {
  const char* const function = "MoorDyn_GetLineConstantEA";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(EA, function, "EA");
    const auto& elements = line_of(s, k).line->elements();
    for (const auto& element : elements)
      if (element.params.axial_stiffness != elements.front().params.axial_stiffness)
        return face::refuse(&s, function, "the line's sections have different EA", MOORDYN_INVALID_VALUE);
    *EA = elements.front().params.axial_stiffness;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_SetLineConstantEA(MoorDynLine l, double EA) {
  (void)EA;
  return not_built(l, Kind::kLine, "MoorDyn_SetLineConstantEA", "changing a built line's EA");
}
int MoorDyn_IsLinePressBend(MoorDynLine l, int* b) {
  return line_call(l, "MoorDyn_IsLinePressBend", [&](System&, int) {
    face::require_pointer(b, "MoorDyn_IsLinePressBend", "b");
    *b = 0;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_SetLinePressBend(MoorDynLine l, int b) {
  if (b == 0) return line_call(l, "MoorDyn_SetLinePressBend", [](System&, int) { return MOORDYN_SUCCESS; });
  return not_built(l, Kind::kLine, "MoorDyn_SetLinePressBend", "pressure bending");
}
int MoorDyn_SetLinePressInt(MoorDynLine l, const double* p) {
  (void)p;
  return not_built(l, Kind::kLine, "MoorDyn_SetLinePressInt", "internal pressure");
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

// ---- points ----
int MoorDyn_GetPointID(MoorDynPoint point, int* id) {
  return point_call(point, "MoorDyn_GetPointID", [&](System& s, int k) {
    face::require_pointer(id, "MoorDyn_GetPointID", "id");
    *id = s.spec.points[k].id;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetPointType(MoorDynPoint point, int* t) {
  return point_call(point, "MoorDyn_GetPointType", [&](System& s, int k) {
    face::require_pointer(t, "MoorDyn_GetPointType", "t");
    using PK = cabledyn::model::PointKind;
    const PK kind = s.spec.points[k].kind;
    *t = kind == PK::kFixed ? 1 : kind == PK::kFree ? 0 : -1;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetPointPos(MoorDynPoint point, double pos[3]) {
  return point_call(point, "MoorDyn_GetPointPos", [&](System& s, int k) {
    face::require_pointer(pos, "MoorDyn_GetPointPos", "pos");
    write3(s.model().points()[k].motion.position, pos);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetPointVel(MoorDynPoint point, double v[3]) {
  return point_call(point, "MoorDyn_GetPointVel", [&](System& s, int k) {
    face::require_pointer(v, "MoorDyn_GetPointVel", "v");
    write3(s.model().points()[k].motion.velocity, v);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetPointForce(MoorDynPoint point, double f[3]) {
  return point_call(point, "MoorDyn_GetPointForce", [&](System& s, int k) {
    face::require_pointer(f, "MoorDyn_GetPointForce", "f");
    write3(s.model().points()[k].force, f);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetPointM(MoorDynPoint point, double m[3][3]) {
  (void)m;
  return not_built(point, Kind::kPoint, "MoorDyn_GetPointM", "a point's mass matrix with its lines' end masses");
}
int MoorDyn_GetPointNAttached(MoorDynPoint point, unsigned int* n) {
  return point_call(point, "MoorDyn_GetPointNAttached", [&](System& s, int k) {
    face::require_pointer(n, "MoorDyn_GetPointNAttached", "n");
    const int id = s.spec.points[k].id;
    unsigned count = 0;
    for (const auto& line : s.spec.lines) count += (line.end_a_point == id) + (line.end_b_point == id);
    *n = count;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetPointAttached(MoorDynPoint point, unsigned int i, MoorDynLine* l, int* e) {
  const char* const function = "MoorDyn_GetPointAttached";
  return point_call(point, function, [&](System& s, int k) {
    face::require_pointer(l, function, "l");
    face::require_pointer(e, function, "e");
    const int id = s.spec.points[k].id;
    unsigned count = 0;
    for (std::size_t line = 0; line < s.spec.lines.size(); ++line)
      for (int core_end = 0; core_end < 2; ++core_end) {
        const int at = core_end == 0 ? s.spec.lines[line].end_a_point : s.spec.lines[line].end_b_point;
        if (at != id) continue;
        if (count++ == i) {
          *l = reinterpret_cast<MoorDynLine>(&s.lines[line]);
          *e = s.line_swapped[line] ? 1 - core_end : core_end;  // the deck's AttachA = 0, AttachB = 1
          return MOORDYN_SUCCESS;
        }
      }
    throw InputError(function, "attachment index", "is out of range: the point has " + std::to_string(count) +
                                                       " attached line ends (0-based)",
                     std::to_string(i));
  });
}
int MoorDyn_SavePointVTK(MoorDynPoint point, const char* filename) {
  (void)filename;
  return not_built(point, Kind::kPoint, "MoorDyn_SavePointVTK", "VTK output");
}

// ---- rods and bodies: never obtained in this build ----
int MoorDyn_GetRodID(MoorDynRod, int*) { return no_such_object("MoorDyn_GetRodID", "rod"); }
int MoorDyn_GetRodType(MoorDynRod, int*) { return no_such_object("MoorDyn_GetRodType", "rod"); }
int MoorDyn_GetRodForce(MoorDynRod, double[6]) { return no_such_object("MoorDyn_GetRodForce", "rod"); }
int MoorDyn_GetRodM(MoorDynRod, double[6][6]) { return no_such_object("MoorDyn_GetRodM", "rod"); }
int MoorDyn_GetRodN(MoorDynRod, unsigned int*) { return no_such_object("MoorDyn_GetRodN", "rod"); }
int MoorDyn_GetRodNumberNodes(MoorDynRod, unsigned int*) { return no_such_object("MoorDyn_GetRodNumberNodes", "rod"); }
int MoorDyn_GetRodNodePos(MoorDynRod, unsigned int, double[3]) { return no_such_object("MoorDyn_GetRodNodePos", "rod"); }
int MoorDyn_GetRodNodeVel(MoorDynRod, unsigned int, double[3]) { return no_such_object("MoorDyn_GetRodNodeVel", "rod"); }
int MoorDyn_SaveRodVTK(MoorDynRod, const char*) { return no_such_object("MoorDyn_SaveRodVTK", "rod"); }

int MoorDyn_GetBodyID(MoorDynBody, int*) { return no_such_object("MoorDyn_GetBodyID", "body"); }
int MoorDyn_GetBodyType(MoorDynBody, int*) { return no_such_object("MoorDyn_GetBodyType", "body"); }
int MoorDyn_GetBodyState(MoorDynBody, double[6], double[6]) { return no_such_object("MoorDyn_GetBodyState", "body"); }
int MoorDyn_GetBodyPos(MoorDynBody, double[3]) { return no_such_object("MoorDyn_GetBodyPos", "body"); }
int MoorDyn_GetBodyAngle(MoorDynBody, double[3]) { return no_such_object("MoorDyn_GetBodyAngle", "body"); }
int MoorDyn_GetBodyVel(MoorDynBody, double[3]) { return no_such_object("MoorDyn_GetBodyVel", "body"); }
int MoorDyn_GetBodyAngVel(MoorDynBody, double[3]) { return no_such_object("MoorDyn_GetBodyAngVel", "body"); }
int MoorDyn_GetBodyForce(MoorDynBody, double[6]) { return no_such_object("MoorDyn_GetBodyForce", "body"); }
int MoorDyn_GetBodyM(MoorDynBody, double[6][6]) { return no_such_object("MoorDyn_GetBodyM", "body"); }
int MoorDyn_SaveBodyVTK(MoorDynBody, const char*) { return no_such_object("MoorDyn_SaveBodyVTK", "body"); }

}  // extern "C"
