// Shared helpers of the validation files. Internal to deck/.
#pragma once

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/deck.hpp"
#include "cabledyn_core/deck/validate.hpp"

namespace cabledyn::deck::detail {

struct Validation {
  const Deck& deck;
  DeckUse use;
  Reporter& reporter;
  const DroppedIds& dropped;
  std::set<std::string> used_line_types;  ///< upper-case names referenced by a line section
  /// The caller sets the CONTROL channels itself (the C ABI): no controlFile needed.
  bool host_sets_controls{false};

  void error(int line, const std::string& message) { reporter.error(line, message); }
};

/// Shortest round-trip text of a number read from the deck, as messages print values.
inline std::string num(double value) { return format_value(value); }

/// Six significant digits, for values the validation computes (a dry mass, an element length).
inline std::string num6(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

inline std::string quoted(const std::string& text) { return "\"" + text + "\""; }

inline double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// True if every section of the line has a line type with EI > 0 (and at least one section).
bool is_finite_ei_line(const Deck& deck, const Line& line);
/// True if some section of the line has a line type with EI > 0.
bool has_finite_ei_section(const Deck& deck, const Line& line);
/// Kind of the point at a line end, or nullptr for a rod end or an undefined point.
const Point* end_point(const Deck& deck, const LineEnd& end);
/// A deck with points that move (Connect, Free, Body<N>, Rod<N>A/B) or lines on rod ends.
bool has_dynamic_points(const Deck& deck);
/// "Fixed", "Coupled", ... for messages.
const char* point_kind_name(PointKind kind);

/// Checks |x|, |y|, |z| <= 1e6 m, naming the object ("POINT 3").
void check_coordinates(Validation& v, int line, const std::string& object, const Vec3& position);

void validate_line_types(Validation& v);
void validate_points(Validation& v);
void validate_lines(Validation& v);
void validate_line_extras(Validation& v);
void validate_objects(Validation& v);
void validate_options(Validation& v);
void validate_for_use(Validation& v);

}  // namespace cabledyn::deck::detail
