// The OPTIONS section (docs/options.md): record forms, value types and the range of each
// keyword, checked row by row (so a bad row is rejected even when a later row overrides it).
#include <algorithm>
#include <cmath>

#include "cabledyn_core/deck/numbers.hpp"
#include "cabledyn_core/deck/option_keywords.hpp"
#include "cabledyn_core/deck/parse_state.hpp"
#include "cabledyn_core/deck/paths.hpp"

namespace cabledyn::deck::detail {
namespace {

constexpr std::size_t kMaxWaveTrains = 16;

template <class T, class U>
void set(Setting<T>& setting, U&& value, int line) {
  setting.value = std::forward<U>(value);
  setting.line = line;
}

// One OPTIONS row being read: its keyword and checked value readers.
class OptionRow {
 public:
  OptionRow(ParseState& state, RowReader& row, const OptionKeyword& keyword, std::string spelled)
      : state_(state), row_(row), keyword_(keyword), spelled_(std::move(spelled)) {}

  Options& options() { return state_.deck.options; }
  int line() const { return row_.line(); }
  bool ok() const { return row_.ok(); }
  const char* name() const { return keyword_.canonical; }

  void fail(const std::string& message) { row_.fail(message); }

  void fail_value(const Token& token, const std::string& rule) {
    fail("OPTION " + std::string(name()) + " value \"" + token.text + "\" must be " + rule);
  }

  bool number(const Token& token, double& value) {
    if (!ok()) return false;
    const RealResult result = token.quoted ? RealResult{} : parse_real(token.text);
    switch (result.status) {
      case NumberStatus::kOk:
        value = result.value;
        return true;
      case NumberStatus::kNotFinite:
        fail("OPTION " + std::string(name()) + " value \"" + token.text + "\" is not a finite number");
        return false;
      case NumberStatus::kSubnormal:
        fail("OPTION " + std::string(name()) + " value \"" + token.text + "\" is subnormal");
        return false;
      default:
        // MoorDyn's test templates (time_schemes.txt) hold @NAME@ placeholders for a script.
        if (token.text.size() >= 3 && token.text.front() == '@' && token.text.back() == '@')
          fail("OPTION " + std::string(name()) + " value \"" + token.text +
               "\" is a template placeholder; substitute a value before reading the deck");
        else
          fail("malformed numeric OPTION value \"" + token.text + "\" for " + name() +
               " (write one plain number with a \".\" decimal point)");
        return false;
    }
  }

  bool integer(const Token& token, int& value) {
    double real = 0.0;
    if (!number(token, real)) return false;
    if (real != std::floor(real) || std::fabs(real) > 2147483647.0) {
      fail("OPTION " + std::string(name()) + " value \"" + token.text + "\" must be an integer");
      return false;
    }
    value = static_cast<int>(real);
    return true;
  }

  bool logical(const Token& token, bool& value) {
    for (const char* word : {"true", "t", "yes", "y", "on", "1"})
      if (iequals(token.text, word)) return value = true, true;
    for (const char* word : {"false", "f", "no", "n", "off", "0"})
      if (iequals(token.text, word)) return value = false, true;
    fail("malformed logical OPTION value \"" + token.text + "\" for " + name() +
         " (True/T/yes/y/on/1 or False/F/no/n/off/0)");
    return false;
  }

  // A file path: one token without spaces (quotes removed); "0"/"none" disable when allowed.
  bool path(const Token& token, std::optional<FilePath>& value, bool off_allowed) {
    if (off_allowed && !token.quoted && (token.text == "0" || iequals(token.text, "none"))) {
      value.reset();
      return true;
    }
    if (token.text.find_first_of(" \t") != std::string::npos) {
      fail("OPTION " + std::string(name()) + " path \"" + token.text + "\" must not contain spaces");
      return false;
    }
    value = resolve_path(token.text, state_.deck.directory);
    return true;
  }

  const std::string& spelled() const { return spelled_; }

 private:
  ParseState& state_;
  RowReader& row_;
  const OptionKeyword& keyword_;
  std::string spelled_;
};

// Chooses one of a few words, case-insensitively.
template <class E>
bool choose(OptionRow& option, const Token& token, std::initializer_list<std::pair<const char*, E>> words,
            const char* rule, Setting<E>& setting) {
  for (const auto& [word, value] : words) {
    if (iequals(token.text, word)) {
      set(setting, value, option.line());
      return true;
    }
  }
  option.fail_value(token, rule);
  return false;
}

void real_in(OptionRow& option, const Token& token, Setting<double>& setting, bool (*valid)(double),
             const char* rule) {
  double value = 0.0;
  if (!option.number(token, value)) return;
  if (!valid(value)) return option.fail_value(token, rule);
  set(setting, value, option.line());
}

void optional_real_in(OptionRow& option, const Token& token, Setting<std::optional<double>>& setting,
                      bool (*valid)(double), const char* rule) {
  double value = 0.0;
  if (!option.number(token, value)) return;
  if (!valid(value)) return option.fail_value(token, rule);
  set(setting, std::optional<double>(value), option.line());
}

void integer_in(OptionRow& option, const Token& token, Setting<int>& setting, int low, int high,
                const char* rule) {
  int value = 0;
  if (!option.integer(token, value)) return;
  if (value < low || value > high) return option.fail_value(token, rule);
  set(setting, value, option.line());
}

void logical_in(OptionRow& option, const Token& token, Setting<bool>& setting) {
  bool value = false;
  if (option.logical(token, value)) set(setting, value, option.line());
}

void ignored_number(OptionRow& option, const Token& token, Setting<std::optional<double>>& setting) {
  double value = 0.0;
  if (option.number(token, value)) set(setting, std::optional<double>(value), option.line());
}

void path_in(OptionRow& option, const Token& token, Setting<std::optional<FilePath>>& setting, bool off) {
  std::optional<FilePath> value;
  if (option.path(token, value, off)) set(setting, std::move(value), option.line());
}

void read_water_kin(OptionRow& option, const Token& token, const std::string& directory) {
  WaterKinSpec spec;
  const std::string& text = token.text;
  const bool has_letter = std::any_of(text.begin(), text.end(), [](char c) {
    return ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) && c != 'e' && c != 'E';
  });
  if (iequals(text, "none")) {
    spec.kind = WaterKinSpec::Kind::kNone;
  } else if (iequals(text, "SEASTATE")) {
    spec.kind = WaterKinSpec::Kind::kSeaState;
  } else if (has_letter || token.quoted) {
    std::optional<FilePath> file;
    if (!option.path(token, file, false)) return;
    spec.kind = WaterKinSpec::Kind::kFile;
    spec.file = *file;
  } else {
    double value = 0.0;
    if (!option.number(token, value)) return;
    if (value == 0.0) {
      spec.kind = WaterKinSpec::Kind::kNone;
    } else if (value == 3.0) {
      spec.kind = WaterKinSpec::Kind::kMoorDynC3;
      spec.file = resolve_path("wave_elevation.txt", directory);
    } else if (value == 7.0) {
      spec.kind = WaterKinSpec::Kind::kMoorDynC7;
      spec.file = resolve_path("wave_frequencies.txt", directory);
    } else if (value == 1.0) {
      spec.kind = WaterKinSpec::Kind::kMoorDynC1;
    } else if (value == 2.0) {
      return option.fail("OPTION WaterKin 2 is not supported: the MoorDyn-C FFT grid; WaterKin 7 evaluates "
                         "the components of the same wave_frequencies.txt exactly");
    } else if (value == 4.0 || value == 5.0 || value == 6.0) {
      return option.fail("OPTION WaterKin " + text + " is not supported: MoorDyn-C v2.7.1 has no kinematics "
                         "source for it");
    } else {
      return option.fail_value(token, "0, none, 3, 7, a WaterKin file name or SEASTATE");
    }
  }
  set(option.options().water_kin, spec, option.line());
}

void read_currents(OptionRow& option, const Token& token) {
  int value = 0;
  if (!option.integer(token, value)) return;
  if (value == 2)
    return option.fail("OPTION Currents 2 is not supported: the time-varying MoorDyn-C profile "
                       "current_profile_dynamic.txt");
  if (value == 3 || value == 4)
    return option.fail("OPTION Currents " + token.text + " is not supported: MoorDyn-C v2.7.1 has no "
                       "current source for it");
  if (value == 5) return option.fail("OPTION Currents 5 is not supported: the MoorDyn-C 4-D current grid");
  if (value != 0 && value != 1) return option.fail_value(token, "0 or 1");
  set(option.options().currents, value, option.line());
}

void read_vessel_ref(OptionRow& option, const Token& token) {
  Vec3 ref{0.0, 0.0, 0.0};
  std::size_t start = 0;
  int count = 0;
  while (true) {
    const std::size_t bar = token.text.find('|', start);
    const std::string part = token.text.substr(start, bar == std::string::npos ? std::string::npos : bar - start);
    if (count == 3) return option.fail_value(token, "x|y|z (three finite numbers)");
    const RealResult value = token.quoted ? RealResult{} : parse_real(part);
    if (value.status != NumberStatus::kOk) return option.fail_value(token, "x|y|z (three finite numbers)");
    ref[static_cast<std::size_t>(count++)] = value.value;
    if (bar == std::string::npos) break;
    start = bar + 1;
  }
  if (count != 3) return option.fail_value(token, "x|y|z (three finite numbers)");
  set(option.options().vessel_ref, ref, option.line());
}

void read_scalar(OptionRow& option, const detail::OptionKeyword& keyword, const Token& v,
                 const std::string& directory) {
  Options& o = option.options();
  static const auto positive = [](double x) { return x > 0.0; };
  static const auto non_negative = [](double x) { return x >= 0.0; };
  switch (keyword.id) {
    case OptionId::kGravity:
      // Superset: 0 is MoorDyn's weightless deck (the original needs g > 0).
      return real_in(option, v, o.gravity, [](double x) { return x >= 0.0 && x <= 1e3; },
                     ">= 0 and at most 1e3 m/s^2");
    case OptionId::kWaterDensity:
      // Superset: 0 is MoorDyn's deck in vacuum, no buoyancy, drag or added mass.
      return real_in(option, v, o.water_density, [](double x) { return x >= 0.0 && x <= 1e5; },
                     ">= 0 and at most 1e5 kg/m^3");
    case OptionId::kWaterDepth:
      return optional_real_in(option, v, o.water_depth, [](double x) { return x > 0.0 && x <= 1e6; },
                              "> 0 and at most 1e6 m");
    case OptionId::kBathymetryFile: return path_in(option, v, o.bathymetry_file, false);
    case OptionId::kSeabedStiffness:
      return real_in(option, v, o.seabed_stiffness, [](double x) { return std::fabs(x) <= 1e15; },
                     "at most 1e15 in magnitude");
    case OptionId::kSeabedDamping:
      return real_in(option, v, o.seabed_damping, [](double x) { return std::fabs(x) <= 1e15; },
                     "at most 1e15 in magnitude");
    case OptionId::kFrictionMu:
      if (iequals(v.text, "none")) return set(o.friction_mu, 0.0, option.line());
      return real_in(option, v, o.friction_mu, non_negative, ">= 0 or none");
    case OptionId::kFrictionMuAxial: return optional_real_in(option, v, o.friction_mu_axial, non_negative, ">= 0");
    case OptionId::kFrictionMuLateral: return optional_real_in(option, v, o.friction_mu_lateral, non_negative, ">= 0");
    case OptionId::kBodyIc:
      choose(option, v, {std::pair{"static", BodyInitialCondition::kStatic}, {"deck", BodyInitialCondition::kDeck}},
             "static or deck", o.body_ic);
      return;
    case OptionId::kBodyWetting:
      choose(option, v, {std::pair{"sphere", BodyWetting::kSphere}, {"moordyn", BodyWetting::kMoorDyn}},
             "sphere or moordyn", o.body_wetting);
      return;
    case OptionId::kRodHydro:
      choose(option, v, {std::pair{"exact", RodHydrostatics::kExact}, {"moordyn", RodHydrostatics::kMoorDyn}},
             "exact or moordyn", o.rod_hydro);
      return;
    case OptionId::kBodyHydro:
      choose(option, v, {std::pair{"morison", BodyHydrodynamics::kMorison}, {"moordyn", BodyHydrodynamics::kMoorDyn}},
             "morison or moordyn", o.body_hydro);
      return;
    case OptionId::kBodyScheme:
      choose(option, v, {std::pair{"monolithic", BodyScheme::kMonolithic}, {"staggered", BodyScheme::kStaggered}},
             "monolithic or staggered", o.body_scheme);
      return;
    case OptionId::kBodySubstep:
      choose(option, v, {std::pair{"accuracy", BodySubstep::kAccuracy}, {"none", BodySubstep::kNone}},
             "accuracy or none", o.body_substep);
      return;
    case OptionId::kDtM: return optional_real_in(option, v, o.dt_m, positive, "> 0");
    case OptionId::kTMax: return optional_real_in(option, v, o.t_max, non_negative, ">= 0");
    case OptionId::kRangeStart: return real_in(option, v, o.range_start, non_negative, ">= 0");
    case OptionId::kRhoInf:
      return real_in(option, v, o.rho_inf, [](double x) { return x >= 0.0 && x <= 1.0; }, "in [0, 1]");
    case OptionId::kMaxStrain: return real_in(option, v, o.max_strain, non_negative, ">= 0 (0 disables it)");
    case OptionId::kModifiedNewton: return logical_in(option, v, o.modified_newton);
    case OptionId::kRecoveryMaxSubsteps:
      return integer_in(option, v, o.recovery_max_substeps, 4, 65536, "an integer from 4 to 65536");
    case OptionId::kAdaptiveMesh: return logical_in(option, v, o.adaptive_mesh);
    case OptionId::kAlphaForceBlend: return logical_in(option, v, o.alpha_force_blend);
    case OptionId::kCableStatics:
      choose(option, v, {std::pair{"continuation", CableStatics::kContinuation}, {"sequenced", CableStatics::kSequenced}},
             "continuation or sequenced", o.cable_statics);
      return;
    case OptionId::kAxialQuadratureOrder:
      return integer_in(option, v, o.axial_quadrature_order, 1, 6, "an integer from 1 to 6");
    case OptionId::kBendingQuadratureOrder:
      return integer_in(option, v, o.bending_quadrature_order, 1, 6, "an integer from 1 to 6");
    case OptionId::kTensileSafety: {
      for (const char* word : {"true", "t", "yes", "y", "on", "1", "error"})
        if (iequals(v.text, word)) return set(o.tensile_safety, TensileSafety::kError, option.line());
      for (const char* word : {"warn", "warning", "monitor"})
        if (iequals(v.text, word)) return set(o.tensile_safety, TensileSafety::kWarn, option.line());
      for (const char* word : {"false", "f", "no", "n", "off", "0"})
        if (iequals(v.text, word)) return set(o.tensile_safety, TensileSafety::kOff, option.line());
      return option.fail("malformed tensile_safety value \"" + v.text +
                         "\" (False/F/no/n/off/0, warn/warning/monitor, or True/T/yes/y/on/1/error)");
    }
    case OptionId::kTensileStrainTolerance:
      return real_in(option, v, o.tensile_strain_tolerance, non_negative, ">= 0");
    case OptionId::kCableLoadFeedback: return logical_in(option, v, o.cable_load_feedback);
    case OptionId::kStreamOrder: {
      int value = 0;
      if (!option.integer(v, value)) return;
      if (value != 0 && (value < 2 || value > 60)) return option.fail_value(v, "0 or an integer from 2 to 60");
      return set(o.stream_order, value, option.line());
    }
    case OptionId::kNModes: return integer_in(option, v, o.n_modes, 0, 1000, "an integer from 0 to 1000");
    case OptionId::kWaveSeed:
      return integer_in(option, v, o.wave_seed, 1, 2147483646, "an integer from 1 to 2147483646");
    case OptionId::kWaveSpreading:
      return real_in(option, v, o.wave_spreading, [](double x) { return x >= 0.0 && x <= 1000.0; }, "in [0, 1000]");
    case OptionId::kWaveDirections:
      return integer_in(option, v, o.wave_directions, 1, 2147483647, "an integer >= 1");
    case OptionId::kWaveComponents:
      return integer_in(option, v, o.wave_components, 2, 100000, "an integer from 2 to 100000");
    case OptionId::kRampTime: return real_in(option, v, o.ramp_time, non_negative, ">= 0 (0 disables the ramp)");
    case OptionId::kMotionFile: return path_in(option, v, o.motion_file, true);
    case OptionId::kControlFile: return path_in(option, v, o.control_file, true);
    case OptionId::kVesselMotion: return path_in(option, v, o.vessel_motion, true);
    case OptionId::kVesselRao: return path_in(option, v, o.vessel_rao, true);
    case OptionId::kVesselRef: return read_vessel_ref(option, v);
    case OptionId::kWaterKin: return read_water_kin(option, v, directory);
    case OptionId::kDtWave: return real_in(option, v, o.dt_wave, positive, "> 0");
    case OptionId::kCurrents: return read_currents(option, v);
    case OptionId::kTScheme: return set(o.t_scheme, std::optional<std::string>(v.text), option.line());
    case OptionId::kDtIc: return ignored_number(option, v, o.dt_ic);
    case OptionId::kTMaxIc: return ignored_number(option, v, o.t_max_ic);
    case OptionId::kCdScaleIc: return ignored_number(option, v, o.cd_scale_ic);
    case OptionId::kThreshIc: return ignored_number(option, v, o.thresh_ic);
    case OptionId::kWriteLog: return ignored_number(option, v, o.write_log);
    case OptionId::kDtOut: return ignored_number(option, v, o.dt_out);
    case OptionId::kCfl: return ignored_number(option, v, o.cfl);
    case OptionId::kFileIc: return path_in(option, v, o.file_ic, false);
    case OptionId::kDisableOutTime: return ignored_number(option, v, o.disable_out_time);
    case OptionId::kIcGenDynamic: return ignored_number(option, v, o.ic_gen_dynamic);
    case OptionId::kOutSwitch: return ignored_number(option, v, o.out_switch);
    default:
      return option.fail("OPTION " + option.spelled() + " cannot be read as a scalar record");
  }
}

// Reads the parameters of a positional record as numbers.
bool parameters(OptionRow& option, const std::vector<Token>& params, std::size_t count,
                const std::string& form, std::vector<double>& values) {
  if (params.size() != count) {
    option.fail("OPTION " + std::string(option.name()) + " " + form + " needs " + std::to_string(count) +
                " value(s), found " + std::to_string(params.size()));
    return false;
  }
  values.assign(count, 0.0);
  for (std::size_t i = 0; i < count; ++i)
    if (!option.number(params[i], values[i])) return false;
  return true;
}

void read_current(OptionRow& option, const Token& model, const std::vector<Token>& params) {
  CurrentSpec spec;
  std::vector<double> v;
  const auto speed_ok = [&](std::size_t i) {
    if (std::fabs(v[i]) <= 1e3) return true;
    option.fail_value(params[i], "a current component of at most 1e3 m/s in magnitude");
    return false;
  };
  if (iequals(model.text, "none")) {
    if (!parameters(option, params, 0, "none (none current)", v)) return;
  } else if (iequals(model.text, "uniform")) {
    if (!parameters(option, params, 3, "uniform (uniform vx vy vz current)", v)) return;
    for (std::size_t i = 0; i < 3; ++i)
      if (!speed_ok(i)) return;
    spec.kind = CurrentSpec::Kind::kUniform;
    spec.velocity = {v[0], v[1], v[2]};
  } else if (iequals(model.text, "profile")) {
    if (!parameters(option, params, 8, "profile (profile z1 vx1 vy1 vz1 z2 vx2 vy2 vz2 current)", v)) return;
    for (std::size_t i : {0u, 4u})
      if (std::fabs(v[i]) > 1e6) return option.fail_value(params[i], "a depth of at most 1e6 m in magnitude");
    for (std::size_t i : {1u, 2u, 3u, 5u, 6u, 7u})
      if (!speed_ok(i)) return;
    if (v[0] == v[4]) return option.fail("OPTION current profile levels must differ (z1 = z2 = " + params[0].text + ")");
    spec.kind = CurrentSpec::Kind::kProfile;
    const bool swap = v[0] > v[4];
    const std::size_t lo = swap ? 4 : 0;
    const std::size_t hi = swap ? 0 : 4;
    spec.z = {v[lo], v[hi]};
    spec.level_velocity = {Vec3{v[lo + 1], v[lo + 2], v[lo + 3]}, Vec3{v[hi + 1], v[hi + 2], v[hi + 3]}};
  } else {
    return option.fail("OPTION current model \"" + model.text + "\" is not supported (none, uniform, profile)");
  }
  set(option.options().current, spec, option.line());
}

// Checks the shared wave parameters: heights, periods, gamma, direction.
bool wave_values_ok(OptionRow& option, const std::vector<Token>& params, const WaveSpec& spec,
                    std::initializer_list<std::size_t> heights, std::initializer_list<std::size_t> periods) {
  for (std::size_t i : heights) {
    const double h = i == 0 ? spec.height : spec.height2;
    if (!(h > 0.0 && h <= 1e3)) {
      option.fail_value(params[i], "a wave height > 0 and at most 1e3 m");
      return false;
    }
  }
  for (std::size_t i : periods) {
    const double t = i == 1 ? spec.period : spec.period2;
    if (!(t >= 0.1 && t <= 1e5)) {
      option.fail_value(params[i], "a wave period from 0.1 s to 1e5 s");
      return false;
    }
  }
  return true;
}

void read_wave(OptionRow& option, const Token& model, const std::vector<Token>& params, bool train) {
  WaveSpec spec;
  spec.model_as_written = model.text;
  std::vector<double> v;
  const std::string m = to_lower(model.text);
  // A spectral train's trailing cos-2s exponent s (an airy train has none).
  const bool spread = train && m != "airy";
  const std::size_t extra = spread ? 1 : 0;
  const char* s_form = spread ? " s" : "";
  const auto finish = [&](std::size_t direction_index) {
    spec.direction_deg = v[direction_index];
    if (spread) {
      spec.spreading = v.back();
      if (!(spec.spreading >= 0.0 && spec.spreading <= 1000.0))
        return option.fail_value(params.back(), "a cos-2s exponent s in [0, 1000]");
    }
    if (!train) return set(option.options().waves, spec, option.line());
    if (option.options().wave_trains.size() >= kMaxWaveTrains)
      return option.fail("at most " + std::to_string(kMaxWaveTrains) + " wavetrain rows are allowed");
    Setting<WaveSpec> setting;
    set(setting, spec, option.line());
    option.options().wave_trains.push_back(setting);
  };
  if (m == "none" && !train) {
    if (parameters(option, params, 0, "none (none waves)", v)) set(option.options().waves, spec, option.line());
    return;
  }
  if (m == "airy" || (!train && (m == "stream" || m == "dean"))) {
    spec.model = m == "airy" ? WaveSpec::Model::kAiry : WaveSpec::Model::kStream;
    if (!parameters(option, params, 3 + extra, m + " (H T direction" + s_form + ")", v)) return;
    spec.height = v[0];
    spec.period = v[1];
    if (!wave_values_ok(option, params, spec, {0}, {1})) return;
    return finish(2);
  }
  if (m == "jonswap") {
    spec.model = WaveSpec::Model::kJonswap;
    if (!parameters(option, params, 4 + extra, m + " (Hs Tp gamma direction" + s_form + ")", v)) return;
    spec.height = v[0];
    spec.period = v[1];
    spec.gamma = v[2];
    if (!wave_values_ok(option, params, spec, {0}, {1})) return;
    if (!(spec.gamma >= 1.0 && spec.gamma <= 1e3)) return option.fail_value(params[2], "a JONSWAP gamma from 1 to 1e3");
    return finish(3);
  }
  if (m == "pm" || m == "issc" || m == "bretschneider" || m == "torsethaugen") {
    spec.model = m == "torsethaugen" ? WaveSpec::Model::kTorsethaugen : WaveSpec::Model::kPiersonMoskowitz;
    if (!parameters(option, params, 3 + extra, m + " (Hs Tp direction" + s_form + ")", v)) return;
    spec.height = v[0];
    spec.period = v[1];
    if (!wave_values_ok(option, params, spec, {0}, {1})) return;
    return finish(2);
  }
  if (m == "ochihubble") {
    spec.model = WaveSpec::Model::kOchiHubble;
    if (!parameters(option, params, 7 + extra, m + " (Hs1 Tp1 lambda1 Hs2 Tp2 lambda2 direction" + s_form + ")", v))
      return;
    spec.height = v[0];
    spec.period = v[1];
    spec.lambda1 = v[2];
    spec.height2 = v[3];
    spec.period2 = v[4];
    spec.lambda2 = v[5];
    if (!wave_values_ok(option, params, spec, {0, 3}, {1, 4})) return;
    if (!(spec.lambda1 > 0.0 && spec.lambda1 <= 1e3)) return option.fail_value(params[2], "a shape lambda > 0 and at most 1e3");
    if (!(spec.lambda2 > 0.0 && spec.lambda2 <= 1e3)) return option.fail_value(params[5], "a shape lambda > 0 and at most 1e3");
    return finish(6);
  }
  option.fail("OPTION " + std::string(option.name()) + " model \"" + model.text + "\" is not supported (" +
              (train ? "airy, jonswap, pm, issc, bretschneider, torsethaugen, ochihubble"
                     : "none, airy, stream, dean, jonswap, pm, issc, bretschneider, torsethaugen, ochihubble") +
              ")");
}

void read_dynamic_solver(OptionRow& option, const std::vector<Token>& values) {
  if (values.size() != 4 && values.size() != 5)
    return option.fail("dynamic_solver needs 4 or 5 values: dynamic_solver rel abs max_iter backtracks [rhoInf] "
                       "(found " + std::to_string(values.size()) + ")");
  DynamicSolver solver;
  if (!option.number(values[0], solver.relative_tolerance)) return;
  if (!(solver.relative_tolerance > 0.0)) return option.fail_value(values[0], "> 0 (rel)");
  if (!option.number(values[1], solver.absolute_tolerance)) return;
  if (!(solver.absolute_tolerance > 0.0)) return option.fail_value(values[1], "> 0 (abs)");
  if (!option.integer(values[2], solver.max_iterations)) return;
  if (solver.max_iterations < 1) return option.fail_value(values[2], "an integer >= 1 (max_iter)");
  if (!option.integer(values[3], solver.backtracks)) return;
  if (solver.backtracks < 0) return option.fail_value(values[3], "an integer >= 0 (backtracks)");
  if (values.size() == 5) {
    double rho = 0.0;
    if (!option.number(values[4], rho)) return;
    if (!(rho >= 0.0 && rho <= 1.0)) return option.fail_value(values[4], "in [0, 1] (rhoInf)");
    solver.rho_inf = rho;
  }
  set(option.options().dynamic_solver, solver, option.line());
}

void rejected(RowReader& row, const OptionKeyword& keyword, const std::string& spelled) {
  switch (keyword.id) {
    case OptionId::kIcMode:
      return row.fail("ICmode is not an option: CableDyn always solves the static equilibrium directly; "
                      "delete the row");
    case OptionId::kMuKt:
      return row.fail("OPTION mu_kT is not supported: the MoorDyn-F transverse friction maps to frictionMu "
                      "with frictionMuLateral");
    case OptionId::kMuKa:
      return row.fail("OPTION mu_kA is not supported: the MoorDyn-F axial friction maps to frictionMu with "
                      "frictionMuAxial");
    default:
      return row.fail("OPTION " + spelled + " is not supported: CableDyn applies one seabed friction "
                      "law (a stick-slip spring) set by frictionMu, frictionMuLateral and frictionMuAxial; remove the row");
  }
}

}  // namespace

void read_option(ParseState& state, RowReader& row) {
  const int n = row.size();
  const OptionKeyword* first = find_option_keyword(row.token(1).text);
  const OptionKeyword* second = n >= 2 ? find_option_keyword(row.token(2).text) : nullptr;
  const OptionKeyword* last = n >= 3 ? find_option_keyword(row.token(n).text) : nullptr;
  std::vector<Token> tokens;
  for (int c = 1; c <= n; ++c) tokens.push_back(row.token(c));

  OptionRecord record;
  record.line = row.line();
  if (first && first->form == OptionForm::kKeywordFirst) {
    OptionRow option(state, row, *first, row.token(1).text);
    read_dynamic_solver(option, std::vector<Token>(tokens.begin() + 1, tokens.end()));
    record.keyword = first->canonical;
    record.keyword_as_written = row.token(1).text;
    record.kind = OptionRecordKind::kKeywordFirst;
    for (int c = 2; c <= n; ++c) record.values.push_back(row.token(c).text);
  } else if (second) {
    const std::string spelled = row.token(2).text;
    record.keyword = second->canonical;
    record.keyword_as_written = spelled;
    record.values.push_back(row.token(1).text);
    OptionRow option(state, row, *second, spelled);
    switch (second->form) {
      case OptionForm::kRejected:
        rejected(row, *second, spelled);
        break;
      case OptionForm::kKeywordFirst:
        row.fail("dynamic_solver is written keyword first: dynamic_solver rel abs max_iter backtracks [rhoInf]");
        break;
      case OptionForm::kPositional:
        record.kind = OptionRecordKind::kPositional;
        if (second->id == OptionId::kCurrent) read_current(option, tokens[0], {});
        else read_wave(option, tokens[0], {}, second->id == OptionId::kWaveTrain);
        break;
      case OptionForm::kScalar:
        read_scalar(option, *second, tokens[0], state.deck.directory);
        break;
    }
  } else if (last && last->form == OptionForm::kPositional) {
    record.keyword = last->canonical;
    record.keyword_as_written = row.token(n).text;
    record.kind = OptionRecordKind::kPositional;
    for (int c = 1; c < n; ++c) record.values.push_back(row.token(c).text);
    OptionRow option(state, row, *last, row.token(n).text);
    const std::vector<Token> params(tokens.begin() + 1, tokens.end() - 1);
    if (last->id == OptionId::kCurrent) read_current(option, tokens[0], params);
    else read_wave(option, tokens[0], params, last->id == OptionId::kWaveTrain);
  } else if (n == 1) {
    row.fail(first ? "OPTION " + row.token(1).text + " has no value (write value keyword)"
                   : "OPTION row needs a value and a keyword (value keyword)");
  } else {
    row.fail("unknown OPTION keyword \"" + row.token(2).text + "\"");
  }
  if (row.ok()) state.deck.options.records.push_back(std::move(record));
}

void finish_options(ParseState& state) {
  Options& options = state.deck.options;
  if (options.dynamic_solver.value.rho_inf)
    set(options.rho_inf, *options.dynamic_solver.value.rho_inf, options.dynamic_solver.line);
  if (options.currents.value == 1)
    options.current_profile_file = resolve_path("current_profile.txt", state.deck.directory);
}

std::string strip_option_description(const std::string& text) {
  for (std::size_t i = 1; i < text.size(); ++i) {
    if (text[i] != '-' || !is_separator(text[i - 1])) continue;
    if (i + 1 == text.size() || is_separator(text[i + 1])) return text.substr(0, i);
  }
  return text;
}

}  // namespace cabledyn::deck::detail
