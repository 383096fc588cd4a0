// Validation entry point, the rules between OPTIONS rows, the rules of one consumer (the
// standalone driver or a coupled host) and the auxiliary-file check.
#include "cabledyn_core/deck/validate.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "cabledyn_core/deck/paths.hpp"
#include "cabledyn_core/deck/records.hpp"
#include "cabledyn_core/deck/validate_internal.hpp"

namespace cabledyn::deck {
namespace detail {
namespace {

bool spectral(const WaveSpec& w) {
  return w.model == WaveSpec::Model::kJonswap || w.model == WaveSpec::Model::kPiersonMoskowitz ||
         w.model == WaveSpec::Model::kTorsethaugen || w.model == WaveSpec::Model::kOchiHubble;
}

bool has_waves(const Options& o) { return o.waves.value.model != WaveSpec::Model::kNone || !o.wave_trains.empty(); }

int waves_line(const Options& o) {
  return o.waves.value.model != WaveSpec::Model::kNone ? o.waves.line : o.wave_trains.front().line;
}

bool friction_on(const Options& o) {
  return o.friction_mu.value > 0.0 || o.friction_mu_axial.value.value_or(0.0) > 0.0 ||
         o.friction_mu_lateral.value.value_or(0.0) > 0.0;
}

int friction_line(const Options& o) {
  if (o.friction_mu.value > 0.0) return o.friction_mu.line;
  return o.friction_mu_axial.value.value_or(0.0) > 0.0 ? o.friction_mu_axial.line : o.friction_mu_lateral.line;
}

bool water_kin_source(const Options& o) { return o.water_kin.value.kind != WaterKinSpec::Kind::kNone; }

// A mixed deck: EI = 0 lines and finite-EI lines between Fixed/Coupled/Vessel points only.
bool mixed_deck(const Deck& deck) {
  bool zero = false;
  bool finite = false;
  for (const Line& line : deck.lines) {
    (has_finite_ei_section(deck, line) ? finite : zero) = true;
    for (const LineEnd* end : {&line.end_a, &line.end_b}) {
      const Point* p = end_point(deck, *end);
      if (!p || (p->kind != PointKind::kFixed && p->kind != PointKind::kCoupled)) return false;
    }
  }
  return zero && finite && deck.bodies.empty() && deck.rods.empty();
}

}  // namespace

void validate_options(Validation& v) {
  const Deck& deck = v.deck;
  const Options& o = deck.options;
  const bool seabed = o.water_depth.value || o.bathymetry_file.value;
  // Superset: WtrDpth beside a bathymetry file is MoorDyn's (its wave depth over a 3-D
  // seafloor); read here, refused by name by the model builder when the deck is run.
  if (seabed && !(o.seabed_stiffness.value > 0.0))
    v.error(o.seabed_stiffness.line, "OPTION kBot " + num(o.seabed_stiffness.value) +
                                         " must be > 0 when the deck has a seabed");
  if (seabed && !(o.seabed_damping.value >= 0.0))
    v.error(o.seabed_damping.line, "OPTION cBot " + num(o.seabed_damping.value) +
                                       " must be >= 0 when the deck has a seabed");
  if (friction_on(o) && !seabed)
    v.error(friction_line(o), "OPTION frictionMu needs a seabed (WtrDpth or bathymetryFile)");
  const double axial = o.friction_mu_axial.value.value_or(o.friction_mu.value);
  const double lateral = o.friction_mu_lateral.value.value_or(o.friction_mu.value);
  if ((axial > 0.0) != (lateral > 0.0))
    v.error(std::max(o.friction_mu_axial.line, o.friction_mu_lateral.line),
            "OPTIONS frictionMuAxial and frictionMuLateral must be both positive or both zero (axial " + num(axial) +
                ", lateral " + num(lateral) + ")");
  const int motions = (o.motion_file.value ? 1 : 0) + (o.vessel_motion.value ? 1 : 0) + (o.vessel_rao.value ? 1 : 0);
  if (motions > 1)
    v.error(std::max({o.motion_file.line, o.vessel_motion.line, o.vessel_rao.line}),
            "OPTIONS motionFile, vesselMotion and vesselRAO are alternatives: a deck may activate only one");
  if (has_waves(o) && !o.water_depth.value) v.error(waves_line(o), "OPTION waves requires WtrDpth");
  if (has_waves(o) && !(o.gravity.value > 0.0))
    v.error(std::max(waves_line(o), o.gravity.line), "OPTION waves requires g > 0 (the dispersion relation)");
  if (!o.wave_trains.empty() && o.waves.value.model != WaveSpec::Model::kNone)
    v.error(o.wave_trains.front().line, "OPTION wavetrain rows exclude a waves row (waves on deck line " +
                                            std::to_string(o.waves.line) + ")");
  if (o.wave_spreading.value > 0.0) {
    if (!o.wave_trains.empty())
      v.error(o.wave_spreading.line, "OPTION WaveSpreading is not combined with wavetrain rows (each train has its s)");
    else if (!spectral(o.waves.value))
      v.error(o.wave_spreading.line, "OPTION WaveSpreading spreads a spectral waves row, and the deck has none");
  }
  long long components = 0;
  const auto directions = [&](double s) { return s > 0.0 ? static_cast<long long>(o.wave_directions.value) : 1LL; };
  if (spectral(o.waves.value)) components = o.wave_components.value * directions(o.wave_spreading.value);
  for (const Setting<WaveSpec>& train : o.wave_trains)
    if (spectral(train.value)) components += o.wave_components.value * directions(train.value.spreading);
  if (components > 100000)
    v.error(std::max(o.wave_components.line, o.wave_directions.line),
            "OPTIONS WaveComponents x WaveDirections give " + std::to_string(components) +
                " wave components; at most 100000 are allowed");
  if (o.vessel_rao.value) {
    if (o.waves.value.model == WaveSpec::Model::kStream)
      v.error(o.vessel_rao.line, "OPTION vesselRAO needs linear deck waves; a stream wave has no linear components");
    else if (!has_waves(o) && o.water_kin.value.kind != WaterKinSpec::Kind::kFile)
      v.error(o.vessel_rao.line, "OPTION vesselRAO needs deck waves (airy, spectral waves, wavetrain rows or a "
                                 "WaterKin file)");
  }
  bool rigid_bodies = false;
  for (const Body& body : deck.bodies) rigid_bodies = rigid_bodies || body.kind != BodyKind::kPoint3;
  // The vessel carries the Coupled/Vessel points; TURBINES carry their own Turbine<J> points.
  if ((o.vessel_motion.value || o.vessel_rao.value) && (!deck.rods.empty() || rigid_bodies))
    v.error(o.vessel_motion.value ? o.vessel_motion.line : o.vessel_rao.line,
            "OPTIONS vesselMotion and vesselRAO are not supported on decks with RODS or Rigid6 BODIES");
  if (o.waves.value.model == WaveSpec::Model::kStream && o.water_depth.value &&
      o.waves.value.height > 0.8 * *o.water_depth.value)
    v.error(o.waves.line, "OPTION waves stream height " + num(o.waves.value.height) + " m exceeds 0.8 WtrDpth (" +
                              num(0.8 * *o.water_depth.value) + " m)");
  bool free_points = false;
  for (const Point& p : deck.points) {
    const Body* body = p.kind == PointKind::kBody ? find_body(deck, p.object_id) : nullptr;
    free_points = free_points || p.kind == PointKind::kConnect || p.kind == PointKind::kFree ||
                  (body && body->kind == BodyKind::kPoint3);
  }
  const bool objects = !deck.bodies.empty() || !deck.rods.empty();
  bool coupled_rods = false;
  for (const Rod& rod : deck.rods) coupled_rods = coupled_rods || rod.kind == RodKind::kCoupled;
  const bool off_march = (v.use == DeckUse::kStandalone &&
                          (o.body_scheme.value == BodyScheme::kStaggered || o.motion_file.value || coupled_rods)) ||
                         v.use == DeckUse::kCoupled;
  if (friction_on(o) && (free_points || (objects && off_march)))
    v.error(friction_line(o), "seabed friction is not supported on decks with Connect/Free points, bodies or rods on "
                              "this route (coupled Rigid6/ROD decks, point decks and the staggered body scheme)");
  if (o.t_max.value && o.range_start.value > *o.t_max.value)
    v.error(o.range_start.line, "OPTION RangeStart " + num(o.range_start.value) + " must be <= TMax " + num(*o.t_max.value));
  const bool moordyn_c_waves = o.water_kin.value.kind == WaterKinSpec::Kind::kMoorDynC3 ||
                               o.water_kin.value.kind == WaterKinSpec::Kind::kMoorDynC7;
  if (moordyn_c_waves && has_waves(o))
    v.error(o.water_kin.line, "OPTION WaterKin " + std::string(o.water_kin.value.kind == WaterKinSpec::Kind::kMoorDynC3 ? "3" : "7") +
                                  " and a waves/wavetrain row both define the waves (double counting)");
  if (o.currents.value == 1 && o.current.value.kind != CurrentSpec::Kind::kNone)
    v.error(o.currents.line, "the deck has BOTH a current OPTION and Currents 1 (double counting)");
}

void validate_for_use(Validation& v) {
  const Deck& deck = v.deck;
  const Options& o = deck.options;
  if (v.use == DeckUse::kCoupled) {
    if (has_waves(o))
      v.error(waves_line(o), "OPTION waves and wavetrain rows are rejected in a coupled deck: the host SeaState "
                             "supplies the waves");
    if (o.motion_file.value) v.error(o.motion_file.line, "OPTION motionFile is forbidden in a coupled deck: the host owns the coupled motion");
    if (o.vessel_motion.value) v.error(o.vessel_motion.line, "OPTION vesselMotion is not supported in a coupled deck");
    if (o.control_file.value)
      v.error(o.control_file.line, "OPTION controlFile is forbidden in a coupled deck: the host sets the CONTROL channels");
    if (o.vessel_rao.value) v.error(o.vessel_rao.line, "OPTION vesselRAO is not supported in a coupled deck");
    if (o.water_kin.value.kind == WaterKinSpec::Kind::kMoorDynC3 || o.water_kin.value.kind == WaterKinSpec::Kind::kMoorDynC7)
      v.error(o.water_kin.line, "OPTION WaterKin 3/7 (MoorDyn-C file kinematics) is standalone only");
    if (o.currents.value == 1) v.error(o.currents.line, "OPTION Currents 1 (MoorDyn-C current_profile.txt) is standalone only");
    for (const Line& line : deck.lines)
      if (line.outputs.range_graph)
        v.error(line.line, "LINES Outputs flag r is not available in a coupled deck (LINE " + std::to_string(line.id) + ")");
    return;
  }
  if (v.use != DeckUse::kStandalone) return;

  const bool dynamic = o.dt_m.value && o.t_max.value;
  // A MoorDyn deck gives dtM and leaves the duration to its host: standalone it runs its
  // statics (the superset, docs/deck_format.md); any other deck needs both or neither.
  const bool moordyn_statics = deck.moordyn_banner && o.dt_m.value && !o.t_max.value;
  if (o.dt_m.value.has_value() != o.t_max.value.has_value() && !moordyn_statics)
    v.error(o.dt_m.value ? o.dt_m.line : o.t_max.line, "dynamic run requires both dtM and TMax options");
  if (dynamic) {
    const double steps = *o.t_max.value / *o.dt_m.value;
    const double n = std::round(steps);
    if (!std::isfinite(steps) || std::fabs(steps - n) > 1e-9 * std::max(1.0, n))
      v.error(o.t_max.line, "OPTIONS TMax must be an integer multiple of dtM (TMax " + num(*o.t_max.value) + ", dtM " +
                                num(*o.dt_m.value) + ")");
  }
  // With one of dtM/TMax given the missing one is reported above; each feature would repeat it.
  if ((!o.dt_m.value && !o.t_max.value) || moordyn_statics) {
    const auto need = [&](bool present, int line, const std::string& what) {
      if (present) v.error(line, "standalone " + what + " dtM and TMax");
    };
    need(o.current.value.kind != CurrentSpec::Kind::kNone, o.current.line, "OPTION current requires");
    need(o.waves.value.model != WaveSpec::Model::kNone, o.waves.line, "OPTION waves requires");
    need(!o.wave_trains.empty(), o.wave_trains.empty() ? 0 : o.wave_trains.front().line, "OPTION wavetrain requires");
    need(o.motion_file.value.has_value(), o.motion_file.line, "OPTION motionFile requires");
    need(o.control_file.value.has_value(), o.control_file.line, "OPTION controlFile requires");
    need(o.vessel_motion.value.has_value(), o.vessel_motion.line, "OPTION vesselMotion requires");
    need(o.vessel_rao.value.has_value(), o.vessel_rao.line, "OPTION vesselRAO requires");
    // MoorDyn decks carry their seabed friction for the host's time-domain run; a still-water
    // statics has no friction force (spec "Seabed contact"), so it is accepted there with a note.
    need(friction_on(o) && !deck.moordyn_banner, friction_on(o) ? friction_line(o) : 0, "OPTION frictionMu requires");
    need(water_kin_source(o) && o.water_kin.value.kind != WaterKinSpec::Kind::kSeaState, o.water_kin.line,
         "OPTION WaterKin requires");
    need(o.currents.value == 1, o.currents.line, "OPTION Currents requires");
    need(!deck.rods.empty(), deck.rods.empty() ? 0 : deck.rods.front().line, "RODS require");
    for (const Body& body : deck.bodies) {
      if (body.kind == BodyKind::kFixed) continue;  // a held frame: a statics is well posed
      need(true, body.line, body.kind == BodyKind::kPoint3   ? "Point3 BODY requires"
                            : body.kind == BodyKind::kRigid6 ? "Rigid6 BODY requires"
                                                             : "BODY requires");
      break;
    }
    for (const Point& p : deck.points)
      if (p.kind == PointKind::kConnect || p.kind == PointKind::kFree) {
        need(true, p.line, "Connect/Free points require");
        break;
      }
    if (!deck.failures.empty()) v.error(deck.failures.front().line, "FAILURE requires a dynamic deck with dtM and TMax");
    if (!mixed_deck(deck)) {
      for (const Line& line : deck.lines) {
        bool reported = false;
        for (const LineSection& section : line.sections) {
          const LineType* type = find_line_type(deck, section.type_name);
          if (type && type->ei > 0.0) {
            v.error(section.line, "finite-EI section (EI>0) requires a dynamic deck with dtM and TMax");
            reported = true;
            break;
          }
        }
        if (reported) break;
      }
    }
  }
  // CableDyn-C++ extension: a CONTROL deck runs standalone with its channels read from a
  // controlFile (the original refuses CONTROL here); a host through the C ABI sets them.
  bool has_control = false;
  for (const SectionHeader& header : deck.headers)
    if (header.kind == SectionKind::kControl && !has_control) {
      has_control = true;
      if (!o.control_file.value && !v.host_sets_controls)
        v.error(header.line, "this entry point does not support the CONTROL section without OPTION controlFile "
                             "(the Delta L time series of its channels: <path> controlFile, docs/options.md)");
    }
  if (o.control_file.value && deck.controls.empty())
    v.error(o.control_file.line, "OPTION controlFile needs a CONTROL section assigning its channels to lines");
  if (o.control_file.value && v.host_sets_controls)
    v.error(o.control_file.line, "OPTION controlFile is not read through the C ABI: the host sets the CONTROL "
                                 "channels (CableDyn_SetLineControl)");
  if (o.water_kin.value.kind == WaterKinSpec::Kind::kSeaState)
    v.error(o.water_kin.line, "WaterKin WaveKinMod 2/SEASTATE is coupled-only");
  if (o.water_kin.value.kind == WaterKinSpec::Kind::kMoorDynC1)
    v.error(o.water_kin.line, "OPTION WaterKin 1 (MoorDyn-C WaveKin 1) needs a host that sets the wave kinematics "
                              "node by node through its API; a standalone run has no source for them");
  // A TURBINES deck's motionFile holds turbine rows only (deck/motion_file), so nothing
  // would drive a Coupled/Vessel point.
  if (o.motion_file.value && !deck.turbines.empty())
    for (const Point& p : deck.points)
      if (p.kind == PointKind::kCoupled)
        v.error(p.line, "POINT " + std::to_string(p.id) + " type " + p.type_as_written +
                            " cannot be driven on a TURBINES deck with a motionFile: its rows are turbine rows "
                            "(time J x y z q0 q1 q2 q3 ...); make it a Turbine<J> point");
  for (const Point& p : deck.points)
    if (p.kind == PointKind::kTurbine && !find_turbine(deck, p.object_id))
      v.error(p.line, "POINT " + std::to_string(p.id) + " type " + p.type_as_written + " needs turbine " +
                          std::to_string(p.object_id) + " in a TURBINES section (FAST.Farm Turbine<J> decks are "
                          "consumed by the CompMooring=5 aggregate path otherwise)");
  if (o.range_start.given()) {
    bool range_line = false;
    for (const Line& line : deck.lines) range_line = range_line || line.outputs.range_graph;
    if (!o.t_max.value) v.error(o.range_start.line, "OPTION RangeStart needs TMax");
    else if (!range_line) v.error(o.range_start.line, "OPTION RangeStart needs a line with the LINES Outputs flag r");
  }
  if (o.n_modes.value > 0 && mixed_deck(deck)) {
    v.error(o.n_modes.line, "OPTION nModes is not supported for mixed EI=0/finite-EI decks; remove it or set it to 0");
  } else if (o.n_modes.value > 0) {
    bool held_lines = !deck.lines.empty() && deck.bodies.empty() && deck.rods.empty();
    for (const Line& line : deck.lines)
      for (const LineEnd* end : {&line.end_a, &line.end_b}) {
        const Point* p = end_point(deck, *end);
        held_lines = held_lines && p && (p->kind == PointKind::kFixed || p->kind == PointKind::kCoupled);
      }
    if (!held_lines || !o.water_depth.value)
      v.error(o.n_modes.line, "OPTION nModes needs a deck of lines between Fixed and Coupled/Vessel points on a flat "
                              "WtrDpth seabed");
  }
  for (const Rod& rod : deck.rods)
    if (rod.kind == RodKind::kCoupled && !o.motion_file.value)
      v.error(rod.line, "Coupled/Vessel ROD requires a motionFile (or a coupled host) (ROD " + std::to_string(rod.id) + ")");
  if (o.motion_file.value) {
    bool free_points = false;
    for (const Point& p : deck.points) free_points = free_points || p.kind == PointKind::kConnect || p.kind == PointKind::kFree;
    if (free_points) v.error(o.motion_file.line, "Connect/Free dynamic-point deck does not support motionFile coupling");
    else if (mixed_deck(deck)) v.error(o.motion_file.line, "mixed-deck motionFile is not supported");
  }
}

}  // namespace detail

void validate_deck(const Deck& deck, DeckUse use, Reporter& reporter, const DroppedIds& dropped,
                   bool host_sets_controls) {
  detail::Validation v{deck, use, reporter, dropped, {}, host_sets_controls};
  for (const Line& line : deck.lines)
    for (const LineSection& section : line.sections) v.used_line_types.insert(to_upper(section.type_name));
  detail::validate_line_types(v);
  detail::validate_points(v);
  detail::validate_lines(v);
  detail::validate_line_extras(v);
  detail::validate_objects(v);
  detail::validate_options(v);
  detail::validate_for_use(v);
}

namespace {

void check_file(Reporter& reporter, int line, const std::string& what, const std::string& path) {
  std::error_code error;
  const std::filesystem::path file(path);
  bool readable = !std::filesystem::is_directory(file, error);
  if (readable) {
    std::ifstream stream(file, std::ios::binary);
    readable = static_cast<bool>(stream);
  }
  if (!readable) reporter.error(line, "cannot open " + what + ": " + path);
}

}  // namespace

void resolve_moordyn_seafloor_path(Deck& deck) {
  std::optional<FilePath>& file = deck.options.bathymetry_file.value;
  if (!file || is_absolute_path(file->as_written) || file->resolved == file->as_written) return;
  const auto opens = [](const std::string& path) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) return false;
    return static_cast<bool>(std::ifstream(path, std::ios::binary));
  };
  if (!opens(file->resolved) && opens(file->as_written)) file->resolved = file->as_written;
}

void check_auxiliary_files(const Deck& deck, Reporter& reporter) {
  const Options& o = deck.options;
  if (o.motion_file.value) check_file(reporter, o.motion_file.line, "motionFile", o.motion_file.value->resolved);
  if (o.control_file.value) check_file(reporter, o.control_file.line, "controlFile", o.control_file.value->resolved);
  if (o.vessel_motion.value)
    check_file(reporter, o.vessel_motion.line, "vesselMotion file", o.vessel_motion.value->resolved);
  if (o.vessel_rao.value) check_file(reporter, o.vessel_rao.line, "vesselRAO file", o.vessel_rao.value->resolved);
  if (o.bathymetry_file.value)
    check_file(reporter, o.bathymetry_file.line, "bathymetry file", o.bathymetry_file.value->resolved);
  switch (o.water_kin.value.kind) {
    case WaterKinSpec::Kind::kFile:
      check_file(reporter, o.water_kin.line, "the WaterKin file", o.water_kin.value.file.resolved);
      break;
    case WaterKinSpec::Kind::kMoorDynC3:
      check_file(reporter, o.water_kin.line, "wave_elevation.txt (WaterKin 3)", o.water_kin.value.file.resolved);
      break;
    case WaterKinSpec::Kind::kMoorDynC7:
      check_file(reporter, o.water_kin.line, "wave_frequencies.txt (WaterKin 7)", o.water_kin.value.file.resolved);
      break;
    default:
      break;
  }
  if (o.currents.value == 1)
    check_file(reporter, o.currents.line, "current_profile.txt (Currents 1)", o.current_profile_file.resolved);
  for (const LineType& type : deck.line_types)
    if (const auto* syrope = std::get_if<SyropeStiffness>(&type.ea))
      check_file(reporter, type.line, "Syrope settings file", syrope->settings.resolved);
}

}  // namespace cabledyn::deck
