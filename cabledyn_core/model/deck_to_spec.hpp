// From a parsed Deck to the ModelSpec the solver builds from, refusing by name (with its deck
// line) every feature whose solver has not landed yet. docs/deck_format.md lists them.
#pragma once

#include <string>
#include <vector>

#include "cabledyn_core/deck/deck.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/model/model_spec.hpp"

namespace cabledyn::model {

/// The ModelSpec of a deck whose lines are EI = 0 lines held between Fixed, Coupled and
/// Vessel points. motion holds the parsed motionFile rows (empty without a motionFile).
/// Throws deck::DeckError ("deck line N: <feature> is not supported yet ...") for a feature
/// that is parsed but not solved yet, and InputError for an inconsistent deck.
ModelSpec deck_to_spec(const deck::Deck& deck, std::vector<MotionSample> motion = {});

/// The features of the deck this build cannot run, one message each (empty if it can run);
/// the same texts deck_to_spec throws, for `cabledyn check` to list as notes.
std::vector<deck::Diagnostic> unsupported_features(const deck::Deck& deck);

}  // namespace cabledyn::model
