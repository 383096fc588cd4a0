#include "cabledyn_core/deck/deck.hpp"

#include <algorithm>

#include "cabledyn_core/deck/records.hpp"

namespace cabledyn::deck {
namespace {

template <class T>
const T* find_by_id(const std::vector<T>& items, int id) noexcept {
  const auto it = std::find_if(items.begin(), items.end(), [id](const T& item) { return item.id == id; });
  return it == items.end() ? nullptr : &*it;
}

template <class T>
const T* find_by_name(const std::vector<T>& items, const std::string& name) noexcept {
  const auto it = std::find_if(items.begin(), items.end(),
                               [&name](const T& item) { return iequals(item.name, name); });
  return it == items.end() ? nullptr : &*it;
}

}  // namespace

bool Deck::has_section(SectionKind kind) const noexcept {
  return std::any_of(headers.begin(), headers.end(),
                     [kind](const SectionHeader& header) { return header.kind == kind; });
}

const Point* find_point(const Deck& deck, int id) noexcept { return find_by_id(deck.points, id); }
const Line* find_line(const Deck& deck, int id) noexcept { return find_by_id(deck.lines, id); }
const Body* find_body(const Deck& deck, int id) noexcept { return find_by_id(deck.bodies, id); }
const Rod* find_rod(const Deck& deck, int id) noexcept { return find_by_id(deck.rods, id); }
const Turbine* find_turbine(const Deck& deck, int id) noexcept {
  return find_by_id(deck.turbines, id);
}
const LineType* find_line_type(const Deck& deck, const std::string& name) noexcept {
  return find_by_name(deck.line_types, name);
}
const RodType* find_rod_type(const Deck& deck, const std::string& name) noexcept {
  return find_by_name(deck.rod_types, name);
}

bool is_net_buoyant(const Deck& deck, const LineType& type) noexcept {
  constexpr double kPi = 3.14159265358979323846;
  if (type.ei != 0.0) return false;
  const double rho = deck.options.water_density.value;
  double mass = type.mass_per_length;
  double diameter = type.diameter;
  for (const EquivalentBuoyancy& row : deck.equivalent_buoyancy) {
    if (!iequals(row.type_name, type.name)) continue;
    if (!(deck.options.gravity.value > 0.0)) return false;
    diameter = row.diameter;
    mass = row.submerged_weight / deck.options.gravity.value + rho * kPi * diameter * diameter / 4.0;
  }
  // A negative dry mass is the EQUIVALENT BUOYANCY row's own error.
  return mass >= 0.0 && mass <= rho * kPi * diameter * diameter / 4.0;
}

const char* section_name(SectionKind kind) noexcept {
  switch (kind) {
    case SectionKind::kLineTypes: return "LINE TYPES";
    case SectionKind::kBodies: return "BODIES";
    case SectionKind::kRodTypes: return "ROD TYPES";
    case SectionKind::kRods: return "RODS";
    case SectionKind::kPoints: return "POINTS";
    case SectionKind::kLines: return "LINES";
    case SectionKind::kSections: return "SECTIONS";
    case SectionKind::kSyropeIc: return "SYROPE IC";
    case SectionKind::kEndConnections: return "END CONNECTIONS";
    case SectionKind::kEquivalentBuoyancy: return "EQUIVALENT BUOYANCY";
    case SectionKind::kAttachments: return "ATTACHMENTS";
    case SectionKind::kFailure: return "FAILURE";
    case SectionKind::kControl: return "CONTROL";
    case SectionKind::kTurbines: return "TURBINES";
    case SectionKind::kExternalLoads: return "EXTERNAL LOADS";
    case SectionKind::kOptions: return "OPTIONS";
    case SectionKind::kOutputs: return "OUTPUTS";
  }
  return "?";
}

}  // namespace cabledyn::deck
