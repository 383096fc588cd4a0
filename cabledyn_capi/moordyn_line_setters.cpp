// The MoorDyn face's line setters (Line.h: unstretched length and its rate, EA, pressure
// bending) and MoorDyn_BreakLine.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "moordyn_objects.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;
using namespace cabledyn::moordyn_face::objects;
namespace model = cabledyn::model;

// Runs a setter on the model's EI = 0 line of a handle: after Init only; a bending cable is
// refused by name (MOORDYN_NON_IMPLEMENTED).
template <class Body>
int setter_call(MoorDynLine l, const char* function, Body&& body) {
  return line_call(l, function, [&](System& s, int k) {
    face::require_initialized(s, function);
    const LineRef ref = line_ref(s, k);
    if (ref.bending)
      return face::refuse(&s, function,
                          "line " + std::to_string(s.model().hermite_lines()[static_cast<std::size_t>(ref.index)].id) +
                              " is a bending cable (EI > 0): this setter is built for EI = 0 lines only",
                          MOORDYN_NON_IMPLEMENTED);
    body(s.model(), ref.index);
    return MOORDYN_SUCCESS;
  });
}

// The distinct EA values of a line of either kind, in element order.
template <class Elements>
std::vector<double> distinct_eas(const Elements& elements) {
  std::vector<double> out;
  for (const auto& element : elements)
    if (std::find(out.begin(), out.end(), element.params.axial_stiffness) == out.end())
      out.push_back(element.params.axial_stiffness);
  return out;
}
std::vector<double> section_eas(const System& s, int handle_index) {
  const LineRef ref = line_ref(s, handle_index);
  return ref.bending ? distinct_eas(hermite_of(s, ref.index).line->elements())
                     : distinct_eas(line_of(s, ref.index).line->elements());
}

}  // namespace

extern "C" {

int MoorDyn_SetLineUnstretchedLength(MoorDynLine l, double ul) {
  return setter_call(l, "MoorDyn_SetLineUnstretchedLength", [&](model::Model& m, int line) {
    // MoorDyn sets every segment to ul / N at once and keeps the rate it was given.
    m.set_line_length_law(line, ul, m.line_control().length_law(line).rate);
  });
}
int MoorDyn_SetLineUnstretchedLengthVel(MoorDynLine l, double v) {
  return setter_call(l, "MoorDyn_SetLineUnstretchedLengthVel", [&](model::Model& m, int line) {
    // From the current length on, L(t) = L + v (t - now): MoorDyn integrates the length from
    // each step's start at this rate.
    m.set_line_length_law(line, m.lines()[static_cast<std::size_t>(line)].line->unstretched_length(), v);
  });
}
int MoorDyn_IsLineConstantEA(MoorDynLine l, int* b) {
  return line_call(l, "MoorDyn_IsLineConstantEA", [&](System& s, int k) {
    face::require_pointer(b, "MoorDyn_IsLineConstantEA", "b");
    *b = section_eas(s, k).size() == 1 ? 1 : 0;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetLineConstantEA(MoorDynLine l, double* EA) {
  const char* const function = "MoorDyn_GetLineConstantEA";
  return line_call(l, function, [&](System& s, int k) {
    face::require_pointer(EA, function, "EA");
    const std::vector<double> eas = section_eas(s, k);
    if (eas.size() != 1) return face::refuse(&s, function, "the line's sections have different EA", MOORDYN_INVALID_VALUE);
    *EA = eas.front();
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_SetLineConstantEA(MoorDynLine l, double EA) {
  const char* const function = "MoorDyn_SetLineConstantEA";
  return setter_call(l, function, [&](model::Model& m, int line) {
    if (std::isnan(EA)) throw InputError(function, "EA", "must be positive and finite", "NaN");
    m.set_line_axial_stiffness(line, EA);  // throws naming the line for EA <= 0 or infinite
  });
}
int MoorDyn_IsLinePressBend(MoorDynLine l, int* b) {
  return line_call(l, "MoorDyn_IsLinePressBend", [&](System&, int) {
    face::require_pointer(b, "MoorDyn_IsLinePressBend", "b");
    *b = 0;
    return MOORDYN_SUCCESS;
  });
}
// MoorDyn's pressure bending is a nodal force 0.5 A (l_i-1 + l_i) p kappa n of the internal
// pressure, applied whenever it is enabled, EI = 0 lines included: it is not built here, so
// enabling it and setting the pressure are refused by name.
int MoorDyn_SetLinePressBend(MoorDynLine l, int b) {
  if (b == 0) return line_call(l, "MoorDyn_SetLinePressBend", [](System&, int) { return MOORDYN_SUCCESS; });
  return not_built(l, Kind::kLine, "MoorDyn_SetLinePressBend",
                   "pressure bending (MoorDyn's internal-pressure force, which acts on EI = 0 lines too)");
}
int MoorDyn_SetLinePressInt(MoorDynLine l, const double* p) {
  (void)p;
  return not_built(l, Kind::kLine, "MoorDyn_SetLinePressInt",
                   "internal pressure (it drives MoorDyn's pressure bending, not built)");
}


int MoorDyn_BreakLine(MoorDyn system, MoorDynPoint point, MoorDynLine line) {
  const char* const function = "MoorDyn_BreakLine";
  return face::system_entry(system, function, [&](System& s) {
    face::require_initialized(s, function);
    const face::ObjectHandle* p = face::find_object(point, Kind::kPoint);
    const face::ObjectHandle* l = face::find_object(line, Kind::kLine);
    if (p == nullptr || p->system != &s)
      return face::refuse(&s, function, "the point handle is NULL, closed or of another system", MOORDYN_INVALID_VALUE);
    if (l == nullptr || l->system != &s)
      return face::refuse(&s, function, "the line handle is NULL, closed or of another system", MOORDYN_INVALID_VALUE);
    const LineRef ref = line_ref(s, l->index);
    model::Model& m = s.model();
    if (ref.bending)
      return face::refuse(&s, function,
                          "line " + std::to_string(m.hermite_lines()[static_cast<std::size_t>(ref.index)].id) +
                              " is a bending cable (EI > 0): only EI = 0 lines detach",
                          MOORDYN_NON_IMPLEMENTED);
    // The line's end on that point moves onto a new massless free point there (throws naming
    // the line and the point when the line is not attached to it).
    const int id = m.detach_line_end(m.points()[static_cast<std::size_t>(p->index)].id,
                                     m.lines()[static_cast<std::size_t>(ref.index)].id);
    s.logger.write(MOORDYN_MSG_LEVEL, std::string(function) + ": line " +
                                          std::to_string(m.lines()[static_cast<std::size_t>(ref.index)].id) +
                                          " detached onto new free point " + std::to_string(id));
    return MOORDYN_SUCCESS;
  });
}

}  // extern "C"
