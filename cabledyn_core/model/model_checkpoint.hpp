// A Model's committed state as one versioned, endian-fixed byte record, and back: what the C
// ABI's CableDyn_Checkpoint / CableDyn_Restore exchange (docs/capi.md "Checkpoint and restore").
// Restoring a record and continuing is bit-identical to not stopping, because the record holds
// every value a step reads that is not fixed at construction (shared/DESIGN.md "State, commit,
// checkpoint"): the model time, the committed motion of every point, each line's
// TensionLineState (dynamics/line_state_io, friction anchors included) and the junction
// scheme's state of the Free/Connect points (Model::JunctionMemory), which FAILURE rows
// fired (their reserve points are free points), each bending cable's state (its friction
// anchors included), the host's
// point fluid fields and the held samples of a host-sampled node fluid.
//
// Record layout (format version 6), every field little-endian whatever the host:
//   bytes 0-3     magic "CDCK"
//   bytes 4-7     format version, uint32 (6)
//   bytes 8-15    total record size in bytes, uint64 (checksum included)
//   bytes 16-23   model fingerprint, uint64 (model_fingerprint)
//   bytes 24-31   model time, binary64 (s)
//   bytes 32-35   number of points P, uint32
//   bytes 36-39   number of lines L, uint32
//   then          (format 5) the host's detachments (Model::HostDetachment, MoorDyn's
//                 BreakLine): their count B, uint32, then per detachment the point id, the line
//                 id, the new point's id and the attachment slot, uint32 each, the time and the
//                 end tension, binary64. Restoring replays them first: P counts their points
//   then          P x 9 binary64: committed position, velocity, acceleration of each point
//   then          L line state records ("CDLS", dynamics/line_state_io.hpp), in line order
//   then          (format 5) L binary64: the EA a host set on each line (MoorDyn's
//                 SetLineConstantEA; NaN: each element its section's)
//   then          (format 6, only in a model with free Rigid6 bodies) their count, uint32, then per body 24
//                 binary64: committed position, velocity, acceleration, rotation (row-major),
//                 angular velocity and acceleration (global axes)
//   then          only in a model with FAILURE rows (docs/line_failure.md): the row count R,
//                 uint32; per row its state, uint32 (0 not fired, 1 fired by FailTime, 2 by
//                 FailTen), the time it fired, binary64, and per listed line the end tension it
//                 detached at, binary64 (NaN: not detached by this row). Restoring replays the
//                 fired rows, which sets the junction part's layout below
//   then          number of free points F, uint32; number of system lines S, uint32
//   then          F x 9 binary64: each free point's committed position, velocity, acceleration
//   then          steps since the last end-stiffness refresh, int32; the last junction
//                 iteration count, int32; junction steps taken, int64
//   then          S x 37 binary64: each system line's cached end stiffness (6 x 6, column-
//                 major) and the dt it was formed at
//   then          (format 3) number of bending cables H, uint32; per cable its DOF count D,
//                 uint32, then 4 D binary64 (q, v, a and the converged force r of its
//                 HermiteLineState), then, only for a cable with seabed friction, D / 3
//                 binary64 (its friction anchors, x and y per node), and 12 binary64 (end
//                 force on A, B; connection moment on A, B: Model::HermiteMemory)
//   then          (format 3) the host's point fluid (Model::HostPointFluid): its density,
//                 binary64, and P x 7 binary64 (velocity, acceleration, waterline z per point)
//   then          (format 4) the host-sampled node fluid (Model::host_fluid), H sampling
//                 points: per point 11 binary64 (its published position, held velocity,
//                 acceleration, surface z, dynamic pressure), then (H > 0) the time the
//                 samples were held for, binary64, and last H, uint32 (0: no host field). A
//                 record with host samples restores only into a model with a host field of H
//                 points, and the other way round
//   last 8 bytes  FNV-1a 64 checksum of every byte before it, uint64
//
// The friction anchors of a bending cable are in format 6 without a version of their own: no
// library before them ran a finite-EI line with friction (its deck was refused), so every
// record an older library wrote has none and reads unchanged.
// Format 5 is format 6 without the free-body part (restored only into a model without free
// bodies). Format 4 is format 5 without the host-detachment and host-EA parts (none; the deck's EA), format 3 also without
// the host-fluid part, format 2 also without the two last parts; all are still restored (format
// 2 into a model without bending cables, the host point fluid then off; neither 2 nor 3 into a
// model that reads host node samples). A line's whole-line length (a host's, flag 2.0 in its
// line record) restores the host's length law (model/line_control.hpp "LengthLaw").
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "cabledyn_core/model/model.hpp"

namespace cabledyn::model {

inline constexpr std::uint32_t kCheckpointFormatVersion = 6;
/// Records of formats 2 (no bending cables, no host point fluid), 3 (no host node fluid),
/// 4 (no host EA) and 5 (no free bodies) are still restored (not into a model with free bodies).
inline constexpr std::uint32_t kOldestCheckpointFormatVersion = 2;

/// FNV-1a 64 of bytes, continuing from hash (the offset basis by default).
std::uint64_t fnv1a64(std::span<const std::uint8_t> bytes,
                      std::uint64_t hash = 0xcbf29ce484222325ull) noexcept;

/// A hash of everything a state must match to be restored into this model: the points (ids,
/// kinds, positions, free-point properties), the lines (ids, ends, sections and their types), the environment
/// scalars, rhoInf and the Newton settings. Two models of one deck have the same fingerprint.
std::uint64_t model_fingerprint(const Model& model);

/// Size in bytes of the model's record.
std::size_t checkpoint_size(const Model& model);

/// The model's committed state as a record (the layout above).
std::vector<std::uint8_t> save_state(const Model& model);

/// Replaces the model's committed state by the record's. Everything is validated before
/// anything changes: size, magic, version, stated size, checksum, fingerprint, counts and each
/// line record's shape. @throws InputError ("checkpoint: ...", naming the field and the value
/// found) and leaves the model untouched if any check fails.
void restore_state(Model& model, std::span<const std::uint8_t> record);

}  // namespace cabledyn::model
