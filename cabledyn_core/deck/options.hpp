// The OPTIONS section as plain data (docs/options.md).
//
// Every keyword of the OPTIONS reference is a field of Options, under its canonical name, with
// its aliases already resolved. Each field is a Setting: the effective value (the default when
// no row gave one) and the deck line of the row that set it (0 for the default). Options whose
// absence means something (no WtrDpth: no seabed; no dtM/TMax: a static run; no motionFile) are
// Setting<std::optional<T>>. Rows are applied in order, so the last row for a keyword wins;
// every row is range-checked on its own while it is read. `records` keeps every row in deck
// order, for messages and for layers that want the history.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace cabledyn::deck {

using Vec3 = std::array<double, 3>;

/// An option value and the deck line of the row that set it.
template <class T>
struct Setting {
  T value{};
  int line{0};  ///< 1-based deck line of the last row for this keyword; 0 = default
  bool given() const noexcept { return line > 0; }
};

/// A file named in the deck.
struct FilePath {
  std::string as_written;  ///< the token, quotes removed
  /// as_written if absolute (starts with '/' or '\\', or has ':' as its second character),
  /// else prefixed with the directory of the deck path as given to the parser.
  std::string resolved;
};

/// How a record is written (docs/options.md, "Record syntax").
enum class OptionRecordKind {
  kScalar,        ///< `value keyword [description]`
  kPositional,    ///< `<model> <params...> keyword` (current, waves, wavetrain)
  kKeywordFirst,  ///< `dynamic_solver rel abs max_iter backtracks [rhoInf]`
};

/// One OPTIONS row as read, in deck order.
struct OptionRecord {
  std::string keyword;           ///< canonical keyword ("rhoW" for a `WtrDnsty` row)
  std::string keyword_as_written;
  OptionRecordKind kind{OptionRecordKind::kScalar};
  std::vector<std::string> values;  ///< value tokens: the scalar, or model + parameters
  int line{0};
};

enum class BodyInitialCondition { kStatic, kDeck };
enum class BodyWetting { kSphere, kMoorDyn };
enum class RodHydrostatics { kExact, kMoorDyn };
enum class BodyHydrodynamics { kMorison, kMoorDyn };
enum class BodyScheme { kMonolithic, kStaggered };
enum class BodySubstep { kAccuracy, kNone };
enum class CableStatics { kContinuation, kSequenced };
enum class TensileSafety { kOff, kWarn, kError };

/// `dynamic_solver rel abs max_iter backtracks [rhoInf]`.
struct DynamicSolver {
  double relative_tolerance{1e-8};
  double absolute_tolerance{1e-14};
  int max_iterations{30};
  int backtracks{12};
  /// The optional sixth token; when present it overrides the `rhoInf` row (Options::rho_inf
  /// already holds the effective value).
  std::optional<double> rho_inf;
};

/// The `current` record.
struct CurrentSpec {
  enum class Kind { kNone, kUniform, kProfile };
  Kind kind{Kind::kNone};
  Vec3 velocity{0.0, 0.0, 0.0};  ///< uniform: m/s, global frame
  /// profile: two levels sorted by z (z ascending), each z (m, +up) and velocity (m/s).
  std::array<double, 2> z{0.0, 0.0};
  std::array<Vec3, 2> level_velocity{};
};

/// The `waves` record, or one `wavetrain` row.
struct WaveSpec {
  enum class Model { kNone, kAiry, kStream, kJonswap, kPiersonMoskowitz, kTorsethaugen,
                     kOchiHubble };
  Model model{Model::kNone};
  std::string model_as_written;  ///< e.g. "dean" for kStream, "issc" for kPiersonMoskowitz
  double height{0.0};            ///< H (regular) or Hs (spectral), m
  double period{0.0};            ///< T (regular) or Tp (spectral), s
  double gamma{0.0};             ///< JONSWAP peak enhancement (kJonswap only)
  /// Ochi-Hubble: Hs1 Tp1 lambda1 Hs2 Tp2 lambda2 (height/period above are Hs1/Tp1).
  double lambda1{0.0}, height2{0.0}, period2{0.0}, lambda2{0.0};
  double direction_deg{0.0};     ///< direction of travel, deg from +x toward +y
  double spreading{0.0};         ///< wavetrain rows: cos-2s exponent s (0 = long-crested)
};

/// The `WaterKin` (`WaveKin`) value.
struct WaterKinSpec {
  /// kMoorDynC1: MoorDyn-C `WaveKin 1`, the host sets the kinematics node by node through
  /// its API (no file; a standalone run has no source for them).
  enum class Kind { kNone, kMoorDynC3, kMoorDynC7, kFile, kSeaState, kMoorDynC1 };
  Kind kind{Kind::kNone};
  FilePath file;  ///< kFile: the MoorDyn-F WaterKin file; kMoorDynC3/7: the fixed-name file
};

/// Every OPTIONS keyword with its default (docs/options.md has the table of each).
struct Options {
  // Environment and seabed.
  Setting<double> gravity{9.80665};         ///< g (gravity), m/s^2; 0 = no gravity (MoorDyn)
  Setting<double> water_density{1025.0};    ///< rhoW (WtrDnsty, water_density, rho), kg/m^3; 0 = vacuum
  Setting<std::optional<double>> water_depth;          ///< WtrDpth (water_depth), m; absent: no seabed
  Setting<std::optional<FilePath>> bathymetry_file;    ///< bathymetryFile (seafloorFile, ...)
  Setting<double> seabed_stiffness{1.0e5};  ///< kBot (kb), Pa/m
  Setting<double> seabed_damping{1.0e4};    ///< cBot (cb), Pa s/m
  Setting<double> friction_mu{0.0};         ///< frictionMu (mu, frictionCoefficient); `none` = 0
  Setting<std::optional<double>> friction_mu_axial;    ///< absent: frictionMu
  Setting<std::optional<double>> friction_mu_lateral;  ///< absent: frictionMu

  // Clock and initial condition.
  Setting<BodyInitialCondition> body_ic{BodyInitialCondition::kStatic};
  Setting<BodyWetting> body_wetting{BodyWetting::kSphere};
  Setting<RodHydrostatics> rod_hydro{RodHydrostatics::kExact};
  Setting<BodyHydrodynamics> body_hydro{BodyHydrodynamics::kMorison};
  Setting<BodyScheme> body_scheme{BodyScheme::kMonolithic};
  Setting<BodySubstep> body_substep{BodySubstep::kAccuracy};
  Setting<std::optional<double>> dt_m;      ///< dtM (dt), s; absent: static run standalone
  Setting<std::optional<double>> t_max;     ///< TMax, s; absent: static run standalone
  Setting<double> range_start{0.0};         ///< RangeStart (range_start), s

  // Nonlinear solver.
  Setting<double> rho_inf{0.4};             ///< rhoInf (rho_inf); effective value (see DynamicSolver)
  Setting<double> max_strain{0.5};          ///< maxStrain (max_strain); 0 disables
  Setting<DynamicSolver> dynamic_solver;
  Setting<bool> modified_newton{false};
  Setting<int> recovery_max_substeps{1024};

  // Finite-EI cable controls.
  Setting<bool> adaptive_mesh{false};
  Setting<bool> alpha_force_blend{true};
  Setting<CableStatics> cable_statics{CableStatics::kContinuation};
  Setting<int> axial_quadrature_order{4};
  Setting<int> bending_quadrature_order{4};
  Setting<TensileSafety> tensile_safety{TensileSafety::kOff};
  Setting<double> tensile_strain_tolerance{2e-6};
  Setting<bool> cable_load_feedback{true};

  // Ambient fluid and prescribed motion.
  Setting<CurrentSpec> current;
  Setting<WaveSpec> waves;
  std::vector<Setting<WaveSpec>> wave_trains;  ///< `wavetrain` rows; they add up (at most 16)
  Setting<int> stream_order{0};             ///< 0 = 20 terms
  Setting<int> n_modes{0};
  Setting<int> wave_seed{1};
  Setting<double> wave_spreading{0.0};
  Setting<int> wave_directions{9};
  Setting<int> wave_components{200};
  Setting<double> ramp_time{0.0};           ///< rampTime (ramp_time, tRamp), s
  Setting<std::optional<FilePath>> motion_file;    ///< absent or disabled by `0`/`none`
  Setting<std::optional<FilePath>> vessel_motion;
  /// controlFile (control_file): Delta L time series of the CONTROL channels, standalone (a
  /// CableDyn-C++ extension); absent or disabled by `0`/`none`.
  Setting<std::optional<FilePath>> control_file;
  Setting<std::optional<FilePath>> vessel_rao;
  Setting<Vec3> vessel_ref{{0.0, 0.0, 0.0}};  ///< vesselRef x|y|z, m
  Setting<WaterKinSpec> water_kin;          ///< WaterKin (WaveKin)
  Setting<double> dt_wave{0.25};            ///< dtWave, s
  Setting<int> currents{0};                 ///< Currents: 0, or 1 = current_profile.txt
  FilePath current_profile_file;            ///< resolved `current_profile.txt` (Currents 1)

  // MoorDyn compatibility keys: accepted and ignored (CableDyn uses a Newton static initial
  // condition, an implicit integrator and its own output cadence). Kept so a later layer can
  // note that they were ignored.
  Setting<std::optional<std::string>> t_scheme;  ///< tScheme: any token
  Setting<std::optional<double>> dt_ic, t_max_ic, cd_scale_ic, thresh_ic;  ///< dtIC TmaxIC CdScaleIC threshIC
  Setting<std::optional<double>> write_log;      ///< WriteLog
  Setting<std::optional<double>> dt_out;         ///< dtOut
  // MoorDyn v2 keys our superset also accepts and ignores (the original rejects them).
  Setting<std::optional<double>> cfl;            ///< CFL (MoorDyn derives dtM from it; CableDyn needs dtM)
  Setting<std::optional<FilePath>> file_ic;      ///< fileIC (a MoorDyn state file; never opened)
  Setting<std::optional<double>> disable_out_time;  ///< disableOutTime
  Setting<std::optional<double>> ic_gen_dynamic;    ///< ICgenDynamic
  Setting<std::optional<double>> out_switch;        ///< OutSwitch (MoorDyn-F's own output file)

  /// Every OPTIONS row in deck order.
  std::vector<OptionRecord> records;
};

}  // namespace cabledyn::deck
