// The MoorDyn face's line setters (Line.h: unstretched length and its rate, EA, pressure
// bending) and MoorDyn_BreakLine.
#include <string>

#include "moordyn_objects.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;
using namespace cabledyn::moordyn_face::objects;

}  // namespace

extern "C" {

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


int MoorDyn_BreakLine(MoorDyn system, MoorDynPoint point, MoorDynLine line) {
  (void)point;
  (void)line;
  return face::system_entry(system, "MoorDyn_BreakLine", [&](System& s) {
    return face::refuse(&s, "MoorDyn_BreakLine", "line failure is not built in CableDyn; no line was detached",
                        MOORDYN_NON_IMPLEMENTED);
  });
}

}  // extern "C"
