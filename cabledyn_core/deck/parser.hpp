// Reading a deck: text in, Deck out (docs/deck_format.md).
//
// parse_deck reads the text, then validates the result (deck/validate.hpp) and throws the
// first error as a DeckError. check_deck_text does the same but collects every error, for
// `cabledyn check <deck>`: a row with an error is reported and dropped, and reading goes on.
// read_deck and check_deck read the deck from a file and also check that the auxiliary files
// the deck names can be opened (they are not read; the layers that use them read them).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cabledyn_core/deck/deck.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"

namespace cabledyn::deck {

/// Which consumer the deck is checked for. Rules that depend on the consumer (the standalone
/// driver needs dtM and TMax together; a coupled host owns the waves) are checked only for it.
enum class DeckUse {
  kAny,         ///< only the rules every consumer shares
  kStandalone,  ///< the standalone driver (`cabledyn <deck> <root>`, `cabledyn check`)
  kCoupled,     ///< a host through the C ABI (OpenFAST, FAST.Farm)
};

struct ParseSettings {
  DeckUse use{DeckUse::kAny};
  /// read_deck/check_deck only: report auxiliary files that cannot be opened.
  bool check_files{true};
  /// The caller sets the CONTROL channels itself (the C ABI's CableDyn_SetLineControl): a
  /// CONTROL deck then needs no controlFile.
  bool host_sets_controls{false};
};

/// Parses and validates a deck's text. file_name is used in messages and, through its
/// directory part, to resolve relative auxiliary paths; it is not opened.
/// @throws DeckError on the first error, with "deck line N: <message> [row: <text>]".
Deck parse_deck(std::string_view text, std::string file_name, const ParseSettings& settings = {});

/// Reads, parses and validates a deck file.
/// @throws DeckError if the file cannot be read (line 0) or on the first error.
Deck read_deck(const std::filesystem::path& path, const ParseSettings& settings = {});

/// Everything a check found.
struct CheckReport {
  /// The deck as far as it could be read (rows with errors dropped); empty only if the deck
  /// file could not be read.
  std::optional<Deck> deck;
  std::vector<Diagnostic> diagnostics;  ///< read-time errors in line order, then validation's
  bool ok() const noexcept { return deck.has_value() && diagnostics.empty(); }
};

/// Like parse_deck, but collects every error instead of throwing.
CheckReport check_deck_text(std::string_view text, std::string file_name,
                            const ParseSettings& settings = {});

/// Like read_deck, but collects every error instead of throwing.
CheckReport check_deck(const std::filesystem::path& path, const ParseSettings& settings = {});

}  // namespace cabledyn::deck
