// The motionFile: prescribed motion of the Coupled/Vessel points (docs/deck_format.md,
// "motionFile"). Rows `time point_id x y z vx vy vz ax ay az` (11 numbers; further tokens
// ignored; a 12th is the roll of the torsion revision and is not used here), global frame,
// SI. Every Coupled/Vessel point must have exactly one row at every time k dtM of the run
// (tolerance 100 eps max(1, TMax)). Auxiliary-file record rules are the deck's.
//
// On a deck with a TURBINES section the rows are turbine rows instead (docs/deck_format.md,
// "TURBINES"): `time J x y z q0 q1 q2 q3 vx vy vz wx wy wz ax ay az alx aly alz` (21 numbers):
// the global position of turbine J's reference point, the unit quaternion (scalar q0 first)
// turning turbine axes into global axes, the velocity, the angular velocity (rad/s, global),
// the acceleration and the angular acceleration (rad/s^2, global). Every turbine has exactly
// one row at every dtM time.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "cabledyn_core/deck/deck.hpp"

namespace cabledyn::deck {

struct MotionRow {
  double time{0.0};
  int point{0};
  std::array<double, 9> values{};  ///< x y z vx vy vz ax ay az
  int line{0};
};

/// One turbine row: the rigid motion of turbine J at one grid time.
struct TurbineMotionRow {
  double time{0.0};
  int turbine{0};                   ///< J
  std::array<double, 3> position{};  ///< x y z, global, m
  std::array<double, 4> quaternion{};  ///< q0 q1 q2 q3 (unit to 1e-6, not yet normalised)
  std::array<double, 3> velocity{};  ///< m/s
  std::array<double, 3> omega{};     ///< rad/s, global axes
  std::array<double, 3> acceleration{};  ///< m/s^2
  std::array<double, 3> alpha{};     ///< rad/s^2, global axes
  int line{0};
};

/// Reads and checks the deck's motionFile against its dtM/TMax grid and its Coupled points.
/// On a deck with TURBINES it returns no rows: its rows are turbine rows
/// (read_turbine_motion_file).
/// @throws DeckError "motionFile line N: <message> [row: ...]" (or without a line for a rule
///         over the whole file), or "cannot open motionFile: <resolved path>".
std::vector<MotionRow> read_motion_file(const Deck& deck);

/// The same from text (for tests): file_label names it in messages.
std::vector<MotionRow> parse_motion_text(std::string_view text, const Deck& deck);

/// Reads and checks the turbine rows of a TURBINES deck's motionFile: 21 numbers, J a turbine
/// of the TURBINES section, a unit quaternion, the admissible ranges (position 1e6 m,
/// velocity 1e4 m/s, angular velocity 1e4 rad/s, accelerations 1e6), every turbine once at
/// every grid time. Empty without a motionFile.
/// @throws DeckError as read_motion_file; a missing turbine is named with its row count.
std::vector<TurbineMotionRow> read_turbine_motion_file(const Deck& deck);
std::vector<TurbineMotionRow> parse_turbine_motion_text(std::string_view text, const Deck& deck);

}  // namespace cabledyn::deck
