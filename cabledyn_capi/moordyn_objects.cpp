// The MoorDyn face's object counts and handles (MoorDyn2.h) and MoorDyn_GetFASTtens; the
// objects' own calls are in moordyn_lines.cpp, moordyn_line_setters.cpp, moordyn_points.cpp
// and moordyn_bodies_rods.cpp.
#include <string>

#include "moordyn_objects.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;
using namespace cabledyn::moordyn_face::objects;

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
// MoorDyn_GetNumberBodies and MoorDyn_GetBody: moordyn_bodies_rods.cpp.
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
      const LineView line = line_view(s, l);  // EI = 0 or bending, deck order
      const Eigen::Vector3d fair = end_force(line, 1), anchor = end_force(line, 0);
      FairHTen[l] = static_cast<float>(fair.head<2>().norm());
      FairVTen[l] = static_cast<float>(-fair.z());
      AnchHTen[l] = static_cast<float>(anchor.head<2>().norm());
      AnchVTen[l] = static_cast<float>(anchor.z());
    }
    return MOORDYN_SUCCESS;
  });
}

}  // extern "C"
