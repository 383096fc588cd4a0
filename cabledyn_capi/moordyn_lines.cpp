// The MoorDyn face's line getters (Line.h): geometry, tensions and loads of a line's nodes, in
// MoorDyn's node order (node 0 at the deck's AttachA), for an EI = 0 line or a bending cable
// alike (a handle reaches either: line_view). The node load breakdown (force, drag,
// Froude-Krylov, seabed, mass) is the core's read-only query at the committed state
// (model/node_loads); docs/capi.md, "The MoorDyn face", defines each value.
#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "cabledyn_core/io/node_geometry.hpp"
#include "cabledyn_core/line/hermite_node_loads.hpp"
#include "cabledyn_core/model/node_loads.hpp"
#include "moordyn_objects.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;
using namespace cabledyn::moordyn_face::objects;

// Which node-load quantity a getter returns.
enum class NodeLoad { kNet, kWeight, kDrag, kFroudeKrylov, kSeabed };

const std::vector<Eigen::Vector3d>& pick(const cabledyn::line::NodeLoads& loads, NodeLoad which) {
  switch (which) {
    case NodeLoad::kNet: return loads.net;
    case NodeLoad::kWeight: return loads.weight;
    case NodeLoad::kDrag: return loads.drag;
    case NodeLoad::kFroudeKrylov: return loads.froude_krylov;
    case NodeLoad::kSeabed: break;
  }
  return loads.seabed;
}

// The refusal of the drag, Froude-Krylov and seabed parts of a bending cable's node loads, by
// name (its nodes give their net force, weight, bending force and mass).
int refuse_bending_cable(System& s, const LineView& line, const char* function, const char* what) {
  return face::refuse(&s, function,
                      "line " + std::to_string(line.id) + " is a bending cable (EI > 0): " + what +
                          " is split out for EI = 0 lines only",
                      MOORDYN_NON_IMPLEMENTED);
}

// The node loads need a committed state: before MoorDyn_Init the lines have no positions.
int node_load_call(MoorDynLine l, unsigned i, double f[3], const char* function, NodeLoad which, const char* what) {
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(f, function, "f");
    face::require_initialized(s, function);
    const LineView line = line_view(s, k);
    const int node = core_node(line, i, function);
    if (line.ref.bending) {
      if (which != NodeLoad::kNet) return refuse_bending_cable(s, line, function, what);
      write3(cabledyn::model::committed_hermite_node_loads(s.model(), line.ref.index).net[node], f);
      return MOORDYN_SUCCESS;
    }
    write3(pick(cabledyn::model::committed_node_loads(s.model(), line.ref.index), which)[node], f);
    return MOORDYN_SUCCESS;
  });
}

}  // namespace

extern "C" {

int MoorDyn_GetLineID(MoorDynLine l, int* id) {
  return line_call(l, "MoorDyn_GetLineID", [&](System& s, int k) {
    face::require_pointer(id, "MoorDyn_GetLineID", "id");
    *id = line_view(s, k).id;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineN(MoorDynLine l, unsigned int* n) {
  return line_call(l, "MoorDyn_GetLineN", [&](System& s, int k) {
    face::require_pointer(n, "MoorDyn_GetLineN", "n");
    *n = line_view(s, k).segments;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNumberNodes(MoorDynLine l, unsigned int* n) {
  return line_call(l, "MoorDyn_GetLineNumberNodes", [&](System& s, int k) {
    face::require_pointer(n, "MoorDyn_GetLineNumberNodes", "n");
    *n = line_view(s, k).segments + 1;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineUnstretchedLength(MoorDynLine l, double* ul) {
  return line_call(l, "MoorDyn_GetLineUnstretchedLength", [&](System& s, int k) {
    face::require_pointer(ul, "MoorDyn_GetLineUnstretchedLength", "ul");
    *ul = line_view(s, k).unstretched_length;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodePos(MoorDynLine l, unsigned int i, double pos[3]) {
  const char* const function = "MoorDyn_GetLineNodePos";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(pos, function, "pos");
    const LineView line = line_view(s, k);
    write3(node_position(line, core_node(line, i, function)), pos);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeVel(MoorDynLine l, unsigned int i, double vel[3]) {
  const char* const function = "MoorDyn_GetLineNodeVel";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(vel, function, "vel");
    const LineView line = line_view(s, k);
    write3(node_velocity(line, core_node(line, i, function)), vel);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeTen(MoorDynLine l, unsigned int i, double t[3]) {
  const char* const function = "MoorDyn_GetLineNodeTen";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(t, function, "t");
    const LineView line = line_view(s, k);
    core_node(line, i, function);
    write3(node_tension(line, i), t);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeBendStiff(MoorDynLine l, unsigned int i, double t[3]) {
  const char* const function = "MoorDyn_GetLineNodeBendStiff";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(t, function, "t");
    const LineView line = line_view(s, k);
    const int node = core_node(line, i, function);
    if (!line.ref.bending) {
      write3(Eigen::Vector3d::Zero(), t);  // EI = 0
      return MOORDYN_SUCCESS;
    }
    face::require_initialized(s, function);
    const cabledyn::model::HermiteLineResult& cable = hermite_of(s, line.ref.index);
    write3(cabledyn::line::hermite_node_bending_force(*cable.line, cable.state->q, cable.state->v)[node], t);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeWeight(MoorDynLine l, unsigned int i, double f[3]) {
  const char* const function = "MoorDyn_GetLineNodeWeight";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(f, function, "f");
    const LineView line = line_view(s, k);
    const int node = core_node(line, i, function);
    if (!line.ref.bending && s.initialized()) {
      write3(cabledyn::model::committed_node_loads(s.model(), line.ref.index).weight[node], f);
      return MOORDYN_SUCCESS;
    }
    // Before Init (no state), or a bending cable: half of each adjacent element's submerged
    // weight, fully immersed.
    const auto node_weight = [&](const auto& elements) {
      double weight = 0.0;
      for (int e : {node - 1, node})
        if (e >= 0 && e < static_cast<int>(line.segments))
          weight += 0.5 * elements[e].submerged_weight * elements[e].params.unstretched_length;
      return weight;
    };
    const double weight = line.ref.bending ? node_weight(hermite_of(s, line.ref.index).line->elements())
                                           : node_weight(line_of(s, line.ref.index).line->elements());
    write3(Eigen::Vector3d(0.0, 0.0, -weight), f);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeForce(MoorDynLine l, unsigned int i, double f[3]) {
  return node_load_call(l, i, f, "MoorDyn_GetLineNodeForce", NodeLoad::kNet, "a node's net force");
}
int MoorDyn_GetLineNodeDrag(MoorDynLine l, unsigned int i, double f[3]) {
  return node_load_call(l, i, f, "MoorDyn_GetLineNodeDrag", NodeLoad::kDrag, "a node's drag");
}
int MoorDyn_GetLineNodeFroudeKrilov(MoorDynLine l, unsigned int i, double f[3]) {
  return node_load_call(l, i, f, "MoorDyn_GetLineNodeFroudeKrilov", NodeLoad::kFroudeKrylov,
                        "a node's Froude-Krylov force");
}
int MoorDyn_GetLineNodeSeabedForce(MoorDynLine l, unsigned int i, double f[3]) {
  return node_load_call(l, i, f, "MoorDyn_GetLineNodeSeabedForce", NodeLoad::kSeabed, "a node's seabed force");
}
int MoorDyn_GetLineNodeCurv(MoorDynLine l, unsigned int i, double* c) {
  const char* const function = "MoorDyn_GetLineNodeCurv";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(c, function, "c");
    const LineView line = line_view(s, k);
    const int node = core_node(line, i, function);
    if (line.ref.bending) {
      *c = hermite_of(s, line.ref.index).node_curvature[static_cast<std::size_t>(node)];
      return MOORDYN_SUCCESS;
    }
    const auto& q = *line.positions;
    *c = cabledyn::io::node_curvatures(std::span<const double>(q.data(), static_cast<std::size_t>(q.size())))[node];
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineNodeM(MoorDynLine l, unsigned int i, double m[3][3]) {
  const char* const function = "MoorDyn_GetLineNodeM";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(m, function, "m");
    face::require_initialized(s, function);
    const LineView line = line_view(s, k);
    const int node = core_node(line, i, function);
    const Eigen::Matrix3d mass =
        line.ref.bending ? cabledyn::model::committed_hermite_node_loads(s.model(), line.ref.index).mass[node]
                         : cabledyn::model::committed_node_loads(s.model(), line.ref.index).mass[node];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] = mass(r, c);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineFairTen(MoorDynLine l, double* t) {
  return line_call(l, "MoorDyn_GetLineFairTen", [&](System& s, int k) {
    face::require_pointer(t, "MoorDyn_GetLineFairTen", "t");
    const LineView line = line_view(s, k);
    *t = node_tension(line, line.segments).norm();
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineMaxTen(MoorDynLine l, double* t) {
  return line_call(l, "MoorDyn_GetLineMaxTen", [&](System& s, int k) {
    face::require_pointer(t, "MoorDyn_GetLineMaxTen", "t");
    const LineView line = line_view(s, k);
    double largest = 0.0;
    for (unsigned i = 0; i < line.segments; ++i) largest = std::max(largest, node_tension(line, i).norm());
    *t = largest;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_SaveLineVTK(MoorDynLine l, const char* filename) {
  (void)filename;
  return not_built(l, Kind::kLine, "MoorDyn_SaveLineVTK", "VTK output");
}

}  // extern "C"
