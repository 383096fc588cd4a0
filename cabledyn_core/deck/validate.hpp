// Validation of a parsed Deck: ranges, unresolved ids, duplicates and the combinations the
// deck reference calls errors (docs/deck_format.md, "Validation"). parse_deck runs it; it is
// public so a deck built or edited in code can be checked the same way.
#pragma once

#include <set>
#include <string>

#include "cabledyn_core/deck/deck.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/parser.hpp"

namespace cabledyn::deck {

/// Ids and names of rows a check dropped for an error: references to them are not reported
/// again (one bad row, one message).
struct DroppedIds {
  std::set<int> points, lines, bodies, rods, turbines;
  std::set<std::string> line_types, rod_types;  ///< upper-case
  /// A section with an unknown name was skipped: its rows might have defined anything, so no
  /// reference is reported undefined.
  bool unknown_section{false};

  bool point(int id) const { return unknown_section || points.count(id) > 0; }
  bool line(int id) const { return unknown_section || lines.count(id) > 0; }
  bool body(int id) const { return unknown_section || bodies.count(id) > 0; }
  bool rod(int id) const { return unknown_section || rods.count(id) > 0; }
  bool turbine(int id) const { return unknown_section || turbines.count(id) > 0; }
  bool line_type(const std::string& upper) const { return unknown_section || line_types.count(upper) > 0; }
  bool rod_type(const std::string& upper) const { return unknown_section || rod_types.count(upper) > 0; }
};

/// Reports every problem of the deck through reporter (which throws on the first one in
/// throwing mode). Messages name the row's deck line and the value.
/// host_sets_controls: the caller sets the CONTROL channels (the C ABI), so a standalone-use
/// CONTROL deck needs no controlFile (and may not name one).
void validate_deck(const Deck& deck, DeckUse use, Reporter& reporter,
                   const DroppedIds& dropped = {}, bool host_sets_controls = false);

/// MoorDyn resolves SeafloorFile against the working directory, we against the deck's: a
/// relative bathymetry path that does not open from the deck's directory but opens from the
/// working directory is taken from there (FilePath::resolved becomes the path as written).
void resolve_moordyn_seafloor_path(Deck& deck);

/// Reports each auxiliary file the deck names that cannot be opened for reading, on the row
/// that names it: `cannot open motionFile: <resolved path>`.
void check_auxiliary_files(const Deck& deck, Reporter& reporter);

}  // namespace cabledyn::deck
