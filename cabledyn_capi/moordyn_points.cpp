// The MoorDyn face's point getters (Point.h); a point's attached lines are both kinds, in
// MoorDyn's (deck LINES) order.
#include <string>

#include "cabledyn_core/model/node_loads.hpp"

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
    // MoorDyn: 1 fixed (an anchor, or a point fixed to its body), 0 free, -1 coupled.
    *t = kind == PK::kFixed || kind == PK::kBody ? 1 : kind == PK::kFree ? 0 : -1;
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
  const char* const function = "MoorDyn_GetPointM";
  return point_call(point, function, [&](System& s, int k) {
    face::require_pointer(m, function, "m");
    face::require_initialized(s, function);
    const cabledyn::model::PointSpec& spec = s.spec.points[k];
    // MoorDyn's Point::getM: the point's mass and added mass, plus the lumped mass of every
    // attached line's end node (GetLineNodeM, either kind).
    const double added = spec.params.volume * s.spec.environment.water_density * spec.params.added_mass_coefficient;
    Eigen::Matrix3d mass = (spec.params.mass + added) * Eigen::Matrix3d::Identity();
    for (int l = 0; l < static_cast<int>(s.lines.size()); ++l)
      for (int deck_end = 0; deck_end < 2; ++deck_end) {
        if (attached_point(s, l, deck_end) != spec.id) continue;
        const LineView line = line_view(s, l);
        const bool core_end_b = (deck_end == 1) != line.swapped;
        const auto node = static_cast<std::size_t>(core_end_b ? line.segments : 0);
        mass += line.ref.bending ? cabledyn::model::committed_hermite_node_loads(s.model(), line.ref.index).mass[node]
                                 : cabledyn::model::committed_node_loads(s.model(), line.ref.index).mass[node];
      }
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] = mass(r, c);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetPointNAttached(MoorDynPoint point, unsigned int* n) {
  return point_call(point, "MoorDyn_GetPointNAttached", [&](System& s, int k) {
    face::require_pointer(n, "MoorDyn_GetPointNAttached", "n");
    const int id = s.spec.points[k].id;
    unsigned count = 0;
    for (int l = 0; l < static_cast<int>(s.lines.size()); ++l)
      count += (attached_point(s, l, 0) == id) + (attached_point(s, l, 1) == id);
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
    // Lines in MoorDyn's (deck) order, each line's AttachA (e = 0) before its AttachB (e = 1).
    for (int line = 0; line < static_cast<int>(s.lines.size()); ++line)
      for (int deck_end = 0; deck_end < 2; ++deck_end) {
        if (attached_point(s, line, deck_end) != id) continue;
        if (count++ == i) {
          *l = reinterpret_cast<MoorDynLine>(&s.lines[static_cast<std::size_t>(line)]);
          *e = deck_end;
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
