// A TensionLineState as a byte record, for checkpoints: the committed positions, velocities,
// accelerations and friction anchors of one line, bit for bit, so that a restored run continues
// exactly as the uninterrupted one. A model-wide checkpoint concatenates these records.
//
// Record layout (version 3), every field little-endian whatever the host:
//   bytes 0-3    magic "CDLS"
//   bytes 4-7    format version, uint32 (2)
//   bytes 8-11   number of DOFs n (3 per node), uint32
//   bytes 12-15  number of friction-anchor values m (0, or 2 per node), uint32
//   then         q (n), v (n), a (n), anchors (m): IEEE-754 binary64, 8 bytes each
//   then         the line's commanded length: a flag (0.0 none, 1.0 the End-A element's, 2.0
//                the whole line's), length (m), rate (m/s), binary64 (version 2: CONTROL;
//                version 3 adds the flag 2.0, a host's whole-line length). Version 2 is read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "cabledyn_core/dynamics/tension_line_stepper.hpp"

namespace cabledyn::dynamics {

inline constexpr std::uint32_t kLineStateFormatVersion = 3;
/// Version 2 records (no whole-line length) are still read.
inline constexpr std::uint32_t kOldestLineStateFormatVersion = 2;

/// The sizes a record must have for a given line.
struct LineStateShape {
  int dofs{0};     ///< 3 per node
  int anchors{0};  ///< 2 per node with seabed friction, else 0
};

/// The shape of a line's state: its DOFs, and anchors when it has friction.
LineStateShape line_state_shape(const line::TensionLine& line);

/// Size of one record of that shape, bytes.
std::size_t line_state_record_size(const LineStateShape& shape);

/// Appends the record of state to blob. Throws InputError unless q, v and a have one size and
/// the anchors are empty or two thirds of it.
void write_line_state(const TensionLineState& state, std::vector<std::uint8_t>& blob);

/// Reads the record at the start of bytes into state and returns the bytes it used.
/// @throws InputError naming what is wrong ("line state record: ...") if the bytes are too
///         short, the magic or version differ, or the sizes are not those of shape.
std::size_t read_line_state(std::span<const std::uint8_t> bytes, const LineStateShape& shape,
                            TensionLineState& state);

/// One record as a blob, and back (the blob must hold exactly one record).
std::vector<std::uint8_t> serialize_line_state(const TensionLineState& state);
TensionLineState deserialize_line_state(std::span<const std::uint8_t> blob, const LineStateShape& shape);

}  // namespace cabledyn::dynamics
