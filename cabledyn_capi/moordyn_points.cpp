// The MoorDyn face's point getters (Point.h).
#include <string>

#include "moordyn_objects.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;
using namespace cabledyn::moordyn_face::objects;

}  // namespace

extern "C" {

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

}  // extern "C"
