#include "cabledyn_core/model/sea_from_deck.hpp"

#include <numbers>
#include <variant>
#include <vector>

#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/env/airy_wave.hpp"
#include "cabledyn_core/env/current.hpp"
#include "cabledyn_core/env/ramp.hpp"
#include "cabledyn_core/env/sea_state.hpp"
#include "cabledyn_core/env/stream_function.hpp"
#include "cabledyn_core/env/wave_spectra.hpp"
#include "cabledyn_core/env/wave_synthesis.hpp"
#include "cabledyn_core/model/sea_files.hpp"

namespace cabledyn::model {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

deck::DeckError deck_error(const deck::Deck& deck, int line, const std::string& message) {
  return deck::DeckError(deck.file_name, {line, message, "", "deck"});
}

// An InputError of a kernel fed from an auxiliary file, re-labelled with the file.
template <class Build>
auto from_file(const std::string& path, const std::string& label, Build&& build) {
  try {
    return build();
  } catch (const deck::DeckError&) {
    throw;
  } catch (const Error& error) {
    // The kernels name the file's rows themselves ("wave_frequencies.txt row 3: ..."): keep
    // the label once.
    std::string message = error.what();
    if (message.rfind(label + " ", 0) == 0) message.erase(0, label.size() + 1);
    throw deck::DeckError(path, {0, message, "", label});
  }
}

std::optional<WaterKinFile> water_kin_file(const deck::Deck& deck) {
  const deck::Options& o = deck.options;
  if (o.water_kin.value.kind != deck::WaterKinSpec::Kind::kFile) return std::nullopt;
  WaterKinFile file = read_water_kin_file(o.water_kin.value.file.resolved, deck.directory);
  // Standalone rules of the modes (reference/deck.md, "WaterKin file").
  if (file.wave_kin_mod == 2 || file.current_mod == 2)
    throw deck_error(deck, o.water_kin.line,
                     file.wave_kin_mod == 2 ? "WaterKin WaveKinMod 2/SEASTATE is coupled-only"
                                            : "WaterKin CurrentMod 2 (the host SeaState current) is coupled-only");
  const bool deck_waves = o.waves.value.model != deck::WaveSpec::Model::kNone || !o.wave_trains.empty();
  if (file.wave_kin_mod == 1 && deck_waves)
    throw deck_error(deck, o.water_kin.line,
                     "the WaterKin file's waves (WaveKinMod 1) and a waves/wavetrain row both define the waves "
                     "(double-counting); keep one");
  if (file.current_mod == 1 && (o.current.value.kind != deck::CurrentSpec::Kind::kNone || o.currents.value == 1))
    throw deck_error(deck, o.water_kin.line,
                     "the WaterKin file's current (CurrentMod 1) and a current / Currents 1 option both define the "
                     "current (double-counting); keep one");
  return file;
}

std::optional<env::WaveSpectrum> spectrum_of(const deck::WaveSpec& wave, double gravity) {
  using Model = deck::WaveSpec::Model;
  switch (wave.model) {
    case Model::kJonswap: return env::WaveSpectrum::jonswap(wave.height, wave.period, wave.gamma);
    case Model::kPiersonMoskowitz: return env::WaveSpectrum::pierson_moskowitz(wave.height, wave.period);
    case Model::kTorsethaugen: return env::WaveSpectrum::torsethaugen(wave.height, wave.period, gravity);
    case Model::kOchiHubble:
      return env::WaveSpectrum::ochi_hubble(wave.height, wave.period, wave.lambda1, wave.height2,
                                            wave.period2, wave.lambda2);
    default: return std::nullopt;
  }
}

env::WaveTrain train_of(const deck::WaveSpec& wave, double spreading, const deck::Options& options) {
  if (auto spectrum = spectrum_of(wave, options.gravity.value)) {
    env::SpectralTrain train{*spectrum, wave.direction_deg * kDegree, spreading,
                             options.wave_directions.value, options.wave_components.value};
    return train;
  }
  return env::RegularTrain{wave.height, wave.period, wave.direction_deg * kDegree};
}

// The component table of a file-defined sea (WaterKin 3, 7, or a WaterKin file with
// WaveKinMod 1), or nullopt when the deck's waves are its own rows (or none).
std::optional<env::ComponentTable> file_waves(const deck::Deck& deck, const std::optional<WaterKinFile>& file) {
  const deck::Options& o = deck.options;
  const deck::WaterKinSpec& kin = o.water_kin.value;
  if (kin.kind == deck::WaterKinSpec::Kind::kMoorDynC3) {
    const std::vector<env::ElevationSample> rows = read_wave_elevation_file(kin.file.resolved);
    return from_file(kin.file.resolved, "wave_elevation.txt",
                     [&] { return env::reduce_wave_elevation_file(rows, o.dt_wave.value); });
  }
  if (kin.kind == deck::WaterKinSpec::Kind::kMoorDynC7) {
    const std::vector<env::FrequencyRow> rows = read_wave_frequencies_file(kin.file.resolved);
    return from_file(kin.file.resolved, "wave_frequencies.txt",
                     [&] { return env::components_from_frequency_rows(rows); });
  }
  if (file && file->wave_kin_mod == 1) {
    if (!o.t_max.value)
      throw deck_error(deck, o.water_kin.line, "WaterKin WaveKinMod 1 needs TMax (the record is resampled over [0, TMax])");
    const std::vector<env::ElevationSample> rows = read_wave_kin_history(file->wave_kin_file);
    return from_file(file->wave_kin_file, "WaterKin WaveKinFile", [&] {
      return env::reduce_elevation_history(rows, file->dt_wave, *o.t_max.value, file->wave_dir_deg * kDegree);
    });
  }
  return std::nullopt;
}

}  // namespace

std::optional<env::SteadyCurrent> current_from_deck(const deck::Deck& deck) {
  const deck::Options& o = deck.options;
  const deck::CurrentSpec& current = o.current.value;
  const auto vec = [](const deck::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); };
  try {
    if (current.kind == deck::CurrentSpec::Kind::kUniform) return env::SteadyCurrent::uniform(vec(current.velocity));
    if (current.kind == deck::CurrentSpec::Kind::kProfile)
      return env::SteadyCurrent::profile(
          {{current.z[0], vec(current.level_velocity[0])}, {current.z[1], vec(current.level_velocity[1])}});
  } catch (const deck::DeckError&) {
    throw;
  } catch (const Error& error) {
    throw deck_error(deck, o.current.line, error.what());
  }
  if (o.currents.value == 1) {
    const std::string& path = o.current_profile_file.resolved;
    std::vector<env::CurrentLevel> levels = read_current_profile_file(path);
    return from_file(path, "current_profile.txt", [&] { return env::SteadyCurrent::profile(std::move(levels)); });
  }
  const std::optional<WaterKinFile> file = water_kin_file(deck);
  if (file && file->current_mod == 1)
    return from_file(file->path, "WaterKin file", [&] { return env::current_from_waterkin_table(file->current_rows); });
  return std::nullopt;
}

std::shared_ptr<const env::FluidField> sea_from_deck(const deck::Deck& deck) {
  const deck::Options& options = deck.options;
  const deck::WaveSpec& wave = options.waves.value;
  const std::optional<WaterKinFile> file = water_kin_file(deck);
  const bool deck_waves = wave.model != deck::WaveSpec::Model::kNone || !options.wave_trains.empty();
  const bool kin_waves = options.water_kin.value.kind == deck::WaterKinSpec::Kind::kMoorDynC3 ||
                         options.water_kin.value.kind == deck::WaterKinSpec::Kind::kMoorDynC7 ||
                         (file && file->wave_kin_mod == 1);
  if (!deck_waves && !kin_waves) return nullptr;
  const int line = !deck_waves                               ? options.water_kin.line
                   : wave.model != deck::WaveSpec::Model::kNone ? options.waves.line
                                                                : options.wave_trains.front().line;
  if (!options.water_depth.value)
    throw deck_error(deck, line, "waves need WtrDpth (the water depth sets the dispersion)");
  const double depth = *options.water_depth.value, gravity = options.gravity.value;
  std::optional<env::SteadyCurrent> current = current_from_deck(deck);
  const auto current_field = [&]() -> std::unique_ptr<const env::FluidField> {
    if (!current) return nullptr;
    return std::make_unique<env::SteadyCurrent>(std::move(*current));
  };
  if (kin_waves) {
    env::ComponentTable table = *file_waves(deck, file);
    try {
      auto field = std::make_unique<env::LinearWaveField>(std::move(table.components), depth, gravity,
                                                          env::Stretching::kWheeler, table.mean_level);
      return std::make_shared<env::SeaState>(std::move(field), current_field(), env::Ramp(options.ramp_time.value));
    } catch (const deck::DeckError&) {
      throw;
    } catch (const Error& error) {
      throw deck_error(deck, line, error.what());
    }
  }
  try {
    std::unique_ptr<const env::WaveField> field;
    if (wave.model == deck::WaveSpec::Model::kStream) {
      field = std::make_unique<env::StreamFunctionWave>(
          env::solve_stream_function(wave.height, wave.period, depth, gravity,
                                     options.stream_order.value == 0 ? env::kDefaultStreamOrder
                                                                     : options.stream_order.value),
          wave.direction_deg * kDegree);
    } else {
      std::vector<env::WaveTrain> trains;
      if (wave.model != deck::WaveSpec::Model::kNone)
        trains.push_back(train_of(wave, options.wave_spreading.value, options));
      for (const auto& row : options.wave_trains) trains.push_back(train_of(row.value, row.value.spreading, options));
      field = std::make_unique<env::LinearWaveField>(env::synthesise_sea(trains, options.wave_seed.value), depth, gravity);
    }
    return std::make_shared<env::SeaState>(std::move(field), current_field(), env::Ramp(options.ramp_time.value));
  } catch (const deck::DeckError&) {
    throw;
  } catch (const Error& error) {
    throw deck_error(deck, line, error.what());
  }
}

}  // namespace cabledyn::model
