// Validation of the optional line sections: SYROPE IC, END CONNECTIONS, EQUIVALENT BUOYANCY,
// ATTACHMENTS, FAILURE and CONTROL, and of Syrope lines.
#include <algorithm>
#include <map>

#include "cabledyn_core/deck/records.hpp"
#include "cabledyn_core/deck/validate_internal.hpp"

namespace cabledyn::deck::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The line, or nullptr after reporting it undefined (unless its row was dropped).
const Line* known_line(Validation& v, int row_line, int id, const std::string& section) {
  const Line* line = find_line(v.deck, id);
  if (!line && !v.dropped.line(id))
    v.error(row_line, section + " references undefined LINE id " + std::to_string(id));
  return line;
}

bool is_syrope_type(const Deck& deck, const std::string& name) {
  const LineType* type = find_line_type(deck, name);
  return type && std::holds_alternative<SyropeStiffness>(type->ea);
}

bool is_syrope_line(const Deck& deck, const Line& line) {
  for (const LineSection& section : line.sections)
    if (is_syrope_type(deck, section.type_name)) return true;
  return false;
}

bool fixed_end_b(const Deck& deck, const Line& line) {
  const Point* b = end_point(deck, line.end_b);
  return b && b->kind == PointKind::kFixed;
}

void validate_syrope(Validation& v) {
  const Deck& deck = v.deck;
  const Options& o = deck.options;
  for (const Line& line : deck.lines) {
    if (!is_syrope_line(deck, line)) continue;
    const std::string label = "LINE " + std::to_string(line.id);
    if (line.sections.size() != 1) v.error(line.line, "a Syrope line must be a single section (" + label + ")");
    if (o.bathymetry_file.value)
      v.error(line.line, "a Syrope line does not support bathymetryFile (" + label + "); a flat WtrDpth is accepted");
    if (o.current.value.kind != CurrentSpec::Kind::kNone)
      v.error(line.line, "a Syrope line does not support a deck current (" + label + ")");
    if (o.waves.value.model != WaveSpec::Model::kNone || !o.wave_trains.empty())
      v.error(line.line, "a Syrope line does not support deck waves (" + label + ")");
    if (v.use == DeckUse::kStandalone && !(o.dt_m.value && o.t_max.value))
      v.error(line.line, "a Syrope line needs a dynamic deck with dtM and TMax; it has no static output (" + label + ")");
  }
  std::map<int, int> named;
  for (const SyropeIc& ic : deck.syrope_ic) {
    if (!(ic.t_max0 > 0.0 && ic.t_max0 >= ic.t_mean0 && ic.t_mean0 >= 0.0))
      v.error(ic.line, "SYROPE IC needs Tmax0 >= Tmean0 >= 0 and Tmax0 > 0 (Tmax0 " + num(ic.t_max0) + ", Tmean0 " +
                           num(ic.t_mean0) + ")");
    for (const int id : ic.line_ids) {
      const Line* line = known_line(v, ic.line, id, "SYROPE IC");
      if (const auto [it, fresh] = named.emplace(id, ic.line); !fresh)
        v.error(ic.line, "LINE " + std::to_string(id) + " is named in more than one SYROPE IC row (first on deck line " +
                             std::to_string(it->second) + ")");
      if (line && (line->sections.size() != 1 || !is_syrope_line(deck, *line)))
        v.error(ic.line, "SYROPE IC line " + std::to_string(id) + " must be a single-section Syrope line");
    }
  }
}

void validate_end_connections(Validation& v) {
  const Deck& deck = v.deck;
  std::map<std::pair<int, int>, int> seen;
  std::map<int, int> torsion_ends;  // line -> restrained ends
  for (const EndConnection& c : deck.end_connections) {
    const Line* line = known_line(v, c.line, c.line_id, "END CONNECTIONS");
    const char end_name = c.end == LineEndSide::kA ? 'A' : 'B';
    const std::string label = "LINE " + std::to_string(c.line_id) + " End " + end_name;
    if (const auto [it, fresh] = seen.emplace(std::pair{c.line_id, c.end == LineEndSide::kA ? 0 : 1}, c.line); !fresh)
      v.error(c.line, "duplicate END CONNECTIONS row for " + label + " (first on deck line " +
                          std::to_string(it->second) + ")");
    if (norm(c.direction_as_written) == 0.0)
      v.error(c.line, "END CONNECTIONS direction (EzX EzY EzZ) must be non-zero (" + label + ")");
    if (c.bending.kind == BendingRestraint::Kind::kSpring && !(c.bending.stiffness >= 0.0))
      v.error(c.line, "END CONNECTIONS stiffness " + num(c.bending.stiffness) + " must be >= 0 (" + label + ")");
    const bool restrained_torsion = c.torsion && c.torsion->kind != TorsionRestraint::Kind::kFree;
    if (c.torsion) {
      if (norm(c.torsion->normal_as_written) == 0.0)
        v.error(c.line, "END CONNECTIONS torsion reference normal (NxX NxY NxZ) must be non-zero (" + label + ")");
      else if (norm(c.direction) > 0.0 && norm(cross(c.torsion->normal, c.direction)) < 1e-6)
        v.error(c.line, "END CONNECTIONS torsion reference normal (NxX NxY NxZ) must not be parallel to the "
                        "direction Ez (" + label + ")");
      if (restrained_torsion) ++torsion_ends[c.line_id];
    }
    if (!line) continue;
    if (!line->sections.empty() && !is_finite_ei_line(deck, *line)) {
      v.error(c.line, "END CONNECTIONS requires a finite-EI line (LINE " + std::to_string(c.line_id) +
                          " has an EI = 0 section)");
      continue;
    }
    const bool non_pinned = c.bending.kind != BendingRestraint::Kind::kPinned || restrained_torsion;
    if (non_pinned && !fixed_end_b(deck, *line))
      v.error(c.line, std::string(restrained_torsion ? "torsional END CONNECTIONS require" : "non-pinned END CONNECTIONS require") +
                          " a finite-EI line with Fixed End B (LINE " + std::to_string(c.line_id) + ")");
    // On a rod end the direction must lie along the rod axis.
    const LineEnd& end = c.end == LineEndSide::kA ? line->end_a : line->end_b;
    int rod_id = end.kind == LineEnd::Kind::kRodEnd ? end.id : 0;
    if (const Point* p = end_point(deck, end); p && p->kind == PointKind::kRodEnd) rod_id = p->object_id;
    if (const Rod* rod = rod_id ? find_rod(deck, rod_id) : nullptr;
        rod && c.bending.kind != BendingRestraint::Kind::kPinned && norm(c.direction) > 0.0) {
      const Vec3 axis{rod->end_b[0] - rod->end_a[0], rod->end_b[1] - rod->end_a[1], rod->end_b[2] - rod->end_a[2]};
      const double length = norm(axis);
      if (length > 0.0 && norm(cross(axis, c.direction)) > 1e-6 * length)
        v.error(c.line, "the END CONNECTION direction on a rod end must be parallel to the rod axis (" + label +
                            " on ROD " + std::to_string(rod_id) + ")");
    }
    const Point* p = end_point(deck, end);
    const Body* body = p && p->kind == PointKind::kBody ? find_body(deck, p->object_id) : nullptr;
    if (c.bending.kind != BendingRestraint::Kind::kPinned && p &&
        (p->kind == PointKind::kConnect || p->kind == PointKind::kFree || (body && body->kind == BodyKind::kPoint3)))
      v.error(c.line, "a clamped or elastic END CONNECTION needs its end on a Fixed, Coupled/Vessel or Rigid6 "
                      "Body<N> point or a rod end (" + label + " is on POINT " + std::to_string(p->id) + ", " +
                      p->type_as_written + ")");
    if (restrained_torsion && rod_id)
      v.error(c.line, "a torsional END CONNECTION on a rod end is not supported (" + label + ")");
    if (restrained_torsion && body && body->kind == BodyKind::kPoint3)
      v.error(c.line, "a torsional END CONNECTION on a body needs a Rigid6 body (" + label + ")");
    if (v.use == DeckUse::kStandalone && c.bending.kind != BendingRestraint::Kind::kPinned && (body || rod_id) &&
        deck.options.body_scheme.value == BodyScheme::kStaggered)
      v.error(c.line, "a clamped or elastic END CONNECTION on a body or rod needs bodyScheme monolithic (" + label +
                          ")");
  }
  for (const auto& [id, ends] : torsion_ends) {
    if (ends < 2) continue;
    const Line* line = find_line(deck, id);
    if (!line) continue;
    const int row = line->line;
    for (const Attachment& a : deck.attachments)
      if (a.line_id == id) {
        v.error(a.line, "torsion is not combined with ATTACHMENTS in this build (LINE " + std::to_string(id) + ")");
        break;
      }
    const Options& o = deck.options;
    if (o.dt_m.value && o.t_max.value && !o.alpha_force_blend.value)
      v.error(o.alpha_force_blend.line, "torsion in a dynamic run needs the force-blended generalised-alpha (OPTION "
                                        "alpha_force_blend True) (LINE " + std::to_string(id) + ")");
    if (o.n_modes.value > 0)
      v.error(o.n_modes.line, "modal analysis (OPTION nModes) of a line with torsion is not yet supported (LINE " +
                                  std::to_string(id) + ", deck line " + std::to_string(row) + ")");
    for (const LineSection& section : line->sections) {
      const LineType* type = find_line_type(deck, section.type_name);
      if (type && !(type->section_columns && type->section_columns->torsional_stiffness > 0.0))
        v.error(section.line, "line " + std::to_string(id) + " is torsionally restrained at both ends: its LINE TYPES "
                                  "row " + quoted(type->name) + " must give an explicit GJ > 0 (the 14-column row)");
    }
  }
}

void validate_equivalent_buoyancy(Validation& v) {
  const Deck& deck = v.deck;
  std::map<std::string, int> seen;
  for (const EquivalentBuoyancy& row : deck.equivalent_buoyancy) {
    const std::string label = "EQUIVALENT BUOYANCY for line type " + quoted(row.type_name);
    if (!find_line_type(deck, row.type_name) && !v.dropped.line_type(to_upper(row.type_name)))
      v.error(row.line, "EQUIVALENT BUOYANCY references undefined LINE TYPES name " + quoted(row.type_name));
    if (const auto [it, fresh] = seen.emplace(to_upper(row.type_name), row.line); !fresh)
      v.error(row.line, "duplicate " + label + " (first on deck line " + std::to_string(it->second) + ")");
    if (!(row.diameter >= 1e-6 && row.diameter <= 1e3))
      v.error(row.line, label + ": Diam " + num(row.diameter) + " must be at least 1e-6 m and at most 1e3 m");
    const double rho = deck.options.water_density.value;
    if (!(deck.options.gravity.value > 0.0)) {
      v.error(row.line, label + " needs g > 0 (its submerged weight per metre gives the dry mass through g)");
      continue;
    }
    const double mass = row.submerged_weight / deck.options.gravity.value + rho * kPi * row.diameter * row.diameter / 4.0;
    if (mass < 0.0)
      v.error(row.line, label + " would need a negative dry mass (" + num6(mass) +
                            " kg/m): the uplift exceeds the weight of the displaced water");
  }
}

void validate_attachments(Validation& v) {
  const Deck& deck = v.deck;
  for (const Attachment& a : deck.attachments) {
    const Line* line = known_line(v, a.line, a.line_id, "ATTACHMENTS");
    const std::pair<const char*, double> values[] = {
        {"Mass", a.mass}, {"Volume", a.volume}, {"CdA", a.cda}, {"Ca", a.ca}, {"CdAx", a.cdax}};
    for (const auto& [name, value] : values)
      if (value < 0.0) v.error(a.line, std::string("ATTACHMENTS ") + name + " " + num(value) + " must be >= 0");
    if (a.mass == 0.0 && a.volume == 0.0 && a.cda == 0.0 && a.cdax == 0.0)
      v.error(a.line, "ATTACHMENTS row has zero Mass, Volume, CdA and CdAx: it would add nothing");
    const bool series = a.arc_as_written.find(':') != std::string::npos;
    if (series && !(a.pitch > 0.0)) {
      v.error(a.line, "ATTACHMENTS series " + quoted(a.arc_as_written) + " needs a positive pitch");
      continue;
    }
    if (series && a.first > a.last) {
      v.error(a.line, "ATTACHMENTS series " + quoted(a.arc_as_written) + " needs first <= last");
      continue;
    }
    if (a.count < 0) {
      v.error(a.line, "ATTACHMENTS series " + quoted(a.arc_as_written) + " has more than 1000000 attachments");
      continue;
    }
    if (!line) continue;
    if (!is_finite_ei_line(deck, *line)) {
      v.error(a.line, "ATTACHMENTS require a finite-EI line (LINE " + std::to_string(a.line_id) + ")");
      continue;
    }
    if (!fixed_end_b(deck, *line))
      v.error(a.line, "ATTACHMENTS need a finite-EI line with Fixed End B (LINE " + std::to_string(a.line_id) +
                          "; the two-moving-end route rejects them)");
    double length = 0.0;
    for (const LineSection& section : line->sections) length += section.length;
    const double tolerance = 1e-9 * std::max(1.0, length);
    if (a.first < -tolerance || a.first + (a.count - 1) * a.pitch > length + tolerance)
      v.error(a.line, "ATTACHMENTS arc length " + quoted(a.arc_as_written) + " lies beyond LINE " +
                          std::to_string(a.line_id) + " (unstretched length " + num(length) + " m)");
  }
}

void validate_failures(Validation& v) {
  const Deck& deck = v.deck;
  int expected = 1;
  for (const Failure& f : deck.failures) {
    if (f.id != expected)
      v.error(f.line, "FAILURE FailIDs must be sequential from 1 (this row has FailID " + std::to_string(f.id) +
                          ", expected " + std::to_string(expected) + ")");
    ++expected;
    if (!find_point(deck, f.point_id) && !v.dropped.point(f.point_id))
      v.error(f.line, "FAILURE references undefined POINT id " + std::to_string(f.point_id));
    for (const int id : f.line_ids) {
      const Line* line = known_line(v, f.line, id, "FAILURE");
      const auto at_point = [&](const LineEnd& end) { return end.kind == LineEnd::Kind::kPoint && end.id == f.point_id; };
      if (line && !at_point(line->end_a) && !at_point(line->end_b))
        v.error(f.line, "FAILURE " + std::to_string(f.id) + " lists line " + std::to_string(id) +
                            ", which is not attached to point " + std::to_string(f.point_id));
    }
    if (f.fail_time < 0.0) v.error(f.line, "FAILURE FailTime " + num(f.fail_time) + " must be >= 0 (0 disables it)");
    if (f.fail_tension < 0.0) v.error(f.line, "FAILURE FailTen " + num(f.fail_tension) + " must be >= 0 (0 disables it)");
    if (!(f.fail_time > 0.0 || f.fail_tension > 0.0)) v.error(f.line, "FAILURE needs FailTime > 0 or FailTen > 0");
  }
  if (deck.failures.empty()) return;
  const int line = deck.failures.front().line;
  const Options& o = deck.options;
  for (const Line& l : deck.lines)
    if (has_finite_ei_section(deck, l)) {
      v.error(line, "FAILURE is not supported on finite-EI decks (LINE " + std::to_string(l.id) + ")");
      break;
    }
  if (!deck.rods.empty()) v.error(line, "FAILURE is not supported on ROD decks");
  if (o.motion_file.value) v.error(line, "FAILURE deck does not support motionFile coupling");
  if (o.friction_mu.value > 0.0 || o.friction_mu_axial.value.value_or(0.0) > 0.0 ||
      o.friction_mu_lateral.value.value_or(0.0) > 0.0)
    v.error(line, "FAILURE deck does not support seabed friction (frictionMu)");
  bool rigid6 = false;
  for (const Body& body : deck.bodies) rigid6 = rigid6 || body.kind == BodyKind::kRigid6;
  bool free_points = false;
  for (const Point& p : deck.points) {
    const Body* body = p.kind == PointKind::kBody ? find_body(deck, p.object_id) : nullptr;
    free_points = free_points || p.kind == PointKind::kConnect || p.kind == PointKind::kFree ||
                  (body && body->kind == BodyKind::kPoint3);
  }
  if (rigid6 && free_points)
    v.error(line, "FAILURE on a Rigid6 BODY deck does not support Connect/Free or Point3 body points");
}

void validate_controls(Validation& v) {
  const Deck& deck = v.deck;
  std::map<int, int> assigned;
  for (const Control& c : deck.controls) {
    if (c.channel < 1) v.error(c.line, "CONTROL ChannelID " + std::to_string(c.channel) + " must be a positive integer");
    for (const int id : c.line_ids) {
      const Line* line = known_line(v, c.line, id, "CONTROL");
      if (const auto [it, fresh] = assigned.emplace(id, c.channel); !fresh)
        v.error(c.line, "line " + std::to_string(id) + " is assigned to more than one CONTROL channel");
      if (line && has_finite_ei_section(deck, *line))
        v.error(c.line, "CONTROL is not supported with finite-EI cables (LINE " + std::to_string(id) + ")");
    }
  }
}

}  // namespace

void validate_line_extras(Validation& v) {
  validate_syrope(v);
  validate_end_connections(v);
  validate_equivalent_buoyancy(v);
  validate_attachments(v);
  validate_failures(v);
  validate_controls(v);
}

}  // namespace cabledyn::deck::detail
