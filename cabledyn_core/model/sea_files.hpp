// Readers of the water-kinematics files a deck names (docs/sea_state.md, "Deck keys"): the
// MoorDyn-C fixed-name files of `3 WaveKin` (wave_elevation.txt), `7 WaveKin`
// (wave_frequencies.txt) and `1 Currents` (current_profile.txt), which follow the deck's record
// rules, and the MoorDyn-F WaterKin file with its WaveKinFile, which are read by line position
// as MoorDyn-F reads them (reference/deck.md, "WaterKin file"). They turn text into the env
// kernels' row types; the kernels (env/wave_records, env/current) check the values. They sit in
// model/ because they know both the deck's record rules and the env row types.
//
// Every error is a deck::DeckError whose source is the file's label and whose line is the
// file's line ("current_profile.txt line 5: ... [row: ...]").
#pragma once

#include <string>
#include <vector>

#include "cabledyn_core/env/current.hpp"
#include "cabledyn_core/env/wave_records.hpp"

namespace cabledyn::model {

/// wave_elevation.txt (MoorDyn-C `3 WaveKin`): `time elevation` rows, no header rows; tokens
/// after the second are ignored.
std::vector<env::ElevationSample> read_wave_elevation_file(const std::string& path);

/// wave_frequencies.txt (MoorDyn-C `7 WaveKin`): `omega Re Im [beta]` rows.
std::vector<env::FrequencyRow> read_wave_frequencies_file(const std::string& path);

/// current_profile.txt (MoorDyn-C `1 Currents`): header rows (records whose first token is not
/// a number) before the first `z ux uy uz` row; once data has started every record is a row of
/// at least four numbers. The levels are returned in file order.
std::vector<env::CurrentLevel> read_current_profile_file(const std::string& path);

/// What a MoorDyn-F WaterKin file selects.
struct WaterKinFile {
  int wave_kin_mod{0};           ///< 0, 1, or 2 (SEASTATE reads as 2)
  std::string wave_kin_file;     ///< line 5, resolved (deck directory first, then the file's); empty: none
  double dt_wave{0.0};           ///< line 6, s
  double wave_dir_deg{0.0};      ///< line 7, deg
  int current_mod{0};            ///< line 15: 0, 1 or 2
  std::vector<env::CurrentTableRow> current_rows;  ///< CurrentMod 1 rows (line 18 on)
  std::string path;              ///< the file itself, as resolved by the deck
};

/// Reads a WaterKin file by line position (lines 1-3 free, 4 WaveKinMod, 5 WaveKinFile,
/// 6 dtWave, 7 WaveDir, 8-13 wave grid lines that must exist, 14 free, 15 CurrentMod, 16-17
/// headers, 18 on `z ux uy`); only the first token of a value line is read. deck_directory is
/// the prefix of the deck's relative paths. Throws deck::DeckError ("WaterKin file line N").
WaterKinFile read_water_kin_file(const std::string& path, const std::string& deck_directory);

/// The WaveKinFile elevation history of WaveKinMod 1: blank lines and lines before the first
/// data row whose first token is not a number are skipped; after that every line must start
/// with two numbers (tokens after the second are ignored). Throws deck::DeckError
/// ("WaterKin WaveKinFile line N").
std::vector<env::ElevationSample> read_wave_kin_history(const std::string& path);

}  // namespace cabledyn::model
