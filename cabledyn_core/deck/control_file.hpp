// The controlFile: the Delta L time series of the deck's CONTROL channels in a standalone run
// (a CableDyn-C++ extension; the original reads CONTROL only from OpenFAST's ServoDyn). Rows
// `time channel DeltaL DeltaLdot` (s, -, m, m/s), any order; every CONTROL channel needs rows
// from t = 0 to at least TMax, at strictly distinct times. Between its rows a channel's DeltaL
// and DeltaLdot are each linear in time (docs/options.md "controlFile"). Auxiliary-file record
// rules are the deck's (a row whose first token is not a number is a column-name row).
#pragma once

#include <string_view>
#include <vector>

#include "cabledyn_core/deck/deck.hpp"

namespace cabledyn::deck {

struct ControlRow {
  double time{0.0};         ///< s
  int channel{0};           ///< a CONTROL ChannelID
  double delta_length{0.0};  ///< Delta L, m (+: paid out, the element longer)
  double delta_rate{0.0};    ///< d(Delta L)/dt, m/s
  int line{0};              ///< line in the controlFile
};

/// Reads and checks the deck's controlFile (empty without one): rows sorted by channel, then
/// time. @throws DeckError "controlFile line N: <message> [row: ...]" (or without a line for a
/// rule over the whole file), or "cannot open controlFile: <resolved path>".
std::vector<ControlRow> read_control_file(const Deck& deck);

/// The same from text (for tests).
std::vector<ControlRow> parse_control_text(std::string_view text, const Deck& deck);

}  // namespace cabledyn::deck
