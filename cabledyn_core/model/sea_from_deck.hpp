// The sea a deck asks for: its `waves` row or `wavetrain` rows (with WaveSeed, WaveSpreading,
// WaveDirections, WaveComponents, StreamOrder and rampTime), or the waves of its WaterKin source
// (MoorDyn-C `3` / `7`, a MoorDyn-F WaterKin file with WaveKinMod 1), over its current (the
// `current` row, `1 Currents` or a WaterKin CurrentMod 1 table), as one fluid field for the
// dynamics (docs/sea_state.md, "Deck keys"). Statics see the current only: waves act from the
// start of the march (spec: "Static equilibrium").
#pragma once

#include <memory>
#include <optional>

#include "cabledyn_core/deck/deck.hpp"
#include "cabledyn_core/env/current.hpp"
#include "cabledyn_core/env/fluid_field.hpp"

namespace cabledyn::model {

/// The deck's steady current (statics and dynamics), or nullopt. Throws deck::DeckError naming
/// the deck row or the file line, or a WaterKin file that doubles a deck current.
std::optional<env::SteadyCurrent> current_from_deck(const deck::Deck& deck);

/// The dynamic sea of the deck, or null when it has no waves. Throws deck::DeckError naming
/// the row for waves without WtrDpth or parameters the kernels refuse, and the file and line
/// for a kinematics file the readers or kernels refuse.
std::shared_ptr<const env::FluidField> sea_from_deck(const deck::Deck& deck);

}  // namespace cabledyn::model
