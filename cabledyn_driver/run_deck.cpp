#include "run_deck.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "banner.hpp"
#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/motion_file.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/io/fortran_format.hpp"
#include "cabledyn_core/io/node_geometry.hpp"
#include "cabledyn_core/io/output_files.hpp"
#include "cabledyn_core/io/output_paths.hpp"
#include "cabledyn_core/io/range_graph.hpp"
#include "cabledyn_core/io/statics_json.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_outputs.hpp"
#include "output_root.hpp"

namespace cabledyn::driver {
namespace {

constexpr const char* kDriver = "CableDyn_driver";

// A deck that can be run: its data, the solver spec and the checked channels.
struct PreparedDeck {
  deck::Deck deck;
  model::ModelSpec spec;
  std::vector<io::ChannelSpec> channels;
  std::vector<std::string> inputs;  // files the deck reads
};

std::vector<model::MotionSample> motion_samples(const std::vector<deck::MotionRow>& rows) {
  std::vector<model::MotionSample> samples;
  samples.reserve(rows.size());
  for (const deck::MotionRow& row : rows) {
    model::MotionSample sample;
    sample.time = row.time;
    sample.point = row.point;
    sample.motion.position = {row.values[0], row.values[1], row.values[2]};
    sample.motion.velocity = {row.values[3], row.values[4], row.values[5]};
    sample.motion.acceleration = {row.values[6], row.values[7], row.values[8]};
    samples.push_back(sample);
  }
  return samples;
}

// Parses the deck, reads its motion, builds the spec and checks the OUTPUTS channels against
// what the model has. Throws DeckError / InputError (exit 1).
PreparedDeck prepare(const std::string& deck_path) {
  deck::ParseSettings settings;
  settings.use = deck::DeckUse::kStandalone;
  PreparedDeck prepared{deck::read_deck(deck_path, settings), {}, {}, {}};
  const deck::Deck& deck = prepared.deck;
  prepared.spec = model::deck_to_spec(deck, motion_samples(deck::read_motion_file(deck)));
  if (deck.options.motion_file.value) prepared.inputs.push_back(deck.options.motion_file.value->resolved);
  if (deck.options.vessel_motion.value) prepared.inputs.push_back(deck.options.vessel_motion.value->resolved);
  if (deck.options.vessel_rao.value) prepared.inputs.push_back(deck.options.vessel_rao.value->resolved);
  return prepared;
}

std::vector<io::ChannelSpec> checked_channels(const deck::Deck& deck, const model::Model& model) {
  std::vector<io::ChannelToken> tokens;
  for (const deck::OutputChannel& channel : deck.outputs) tokens.push_back({channel.name, channel.line});
  std::vector<io::ChannelSpec> channels = io::parse_channels(tokens, model::output_catalog(model));
  model::require_evaluable(channels);
  return channels;
}

std::string hms(double seconds) {
  const long total = std::lround(std::max(seconds, 0.0));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%03ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
  return buffer;
}

// Console numbers as the original prints them (ES13.5E3); -0 prints as 0.
std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// Simulated over wall time: whole numbers from 10 up, two decimals below (a run slower than
// real time reads 0.17x, not 0x).
std::string real_time_ratio(double ratio) { return fixed(ratio, ratio >= 10.0 ? 0 : 2); }

std::string e_format(double value) { return io::format_es(value == 0.0 ? 0.0 : value, 13, 5, 3); }

// The console's line of one line's fairlead state: the force on End A and the tangent there.
void report_fairlead(int id, const Eigen::Vector3d& force, const io::TangentAngles& tangent, std::ostream& err) {
  const double force_inclination =
      std::atan2(-force.z(), std::hypot(force.x(), force.y())) * 180.0 / 3.14159265358979323846;
  err << "  Line " << id << " fairlead effective tension: " << e_format(force.norm()) << " N\n";
  err << "     force [Fx, Fy, Fz]: [" << e_format(force.x()) << ", " << e_format(force.y()) << ", "
      << e_format(force.z()) << "] N, inclination=" << io::format_f(force_inclination, 9, 3) << " deg\n";
  err << "     line tangent: inclination=" << io::format_f(tangent.inclination, 9, 3)
      << " deg, declination=" << io::format_f(tangent.declination, 9, 3)
      << " deg, azimuth=" << io::format_f(tangent.azimuth, 9, 3) << " deg\n";
}

void report_initial_state(const model::Model& model, std::ostream& err) {
  int sections = 0;
  for (const model::LineSpec& line : model.spec().lines) sections += static_cast<int>(line.sections.size());
  for (const model::HermiteLineSpec& line : model.spec().hermite_lines)
    sections += static_cast<int>(line.sections.size());
  const std::size_t ei0 = model.lines().size(), finite = model.hermite_lines().size();
  err << "  Created CableDyn model: " << ei0 + finite << " line object(s), " << model.points().size()
      << " point(s), " << sections << " section(s) [EI=0: " << ei0 << ", finite-EI: " << finite << "].\n";
  err << "  Initial conditions: Newton static equilibrium with load continuation completed.\n";
  err << "  Fairlead convention: force is on End A toward End B; inclinations are signed below horizontal.\n";
  for (const model::LineResult& line : model.lines()) {
    const std::span<const double> positions{line.state->q.data(), static_cast<std::size_t>(line.state->q.size())};
    report_fairlead(line.id, line.end_force.head<3>(), io::node_tangent_angles(positions, 0), err);
  }
  for (const model::HermiteLineResult& line : model.hermite_lines()) {
    report_fairlead(line.id, line.end_force.head<3>(), io::tangent_angles(line.state->q.segment<3>(3)), err);
    const double peak = *std::max_element(line.node_curvature.begin(), line.node_curvature.end());
    const double least = *std::min_element(line.element_tension.begin(), line.element_tension.end());
    err << "     finite-EI statics: " << line.static_stages << " continuation stage(s), " << line.static_iterations
        << " iteration(s), residual " << e_format(line.static_residual) << ", " << line.line->element_count()
        << " element(s), " << line.grounded_nodes << " grounded node(s), peak curvature " << e_format(peak)
        << " 1/m, least element-mean axial force " << e_format(least) << " N\n";
  }
  err << " CableDyn initialization completed.\n";
}

// MoorDyn option keys that steer MoorDyn's own explicit integrator, relaxation or logging:
// accepted, ignored, and said so in one line each (docs/deck_format.md, "Superset").
void note_ignored_moordyn_options(const deck::Deck& deck, std::ostream& err) {
  static constexpr const char* kIgnored[] = {"tScheme", "dtIC", "TmaxIC", "CdScaleIC", "threshIC",
                                             "WriteLog", "dtOut", "CFL", "fileIC", "disableOutTime",
                                             "ICgenDynamic", "OutSwitch"};
  for (const deck::OptionRecord& record : deck.options.records)
    for (const char* key : kIgnored)
      if (record.keyword == key)
        err << " note: deck line " << record.line << ": MoorDyn option " << record.keyword_as_written
            << " is accepted and ignored (CableDyn starts from a Newton static equilibrium, "
               "integrates implicitly at dtM and writes one row per dtM)\n";
  const deck::Options& o = deck.options;
  const bool statics_only = !(o.dt_m.value && o.t_max.value);
  const bool friction = o.friction_mu.value > 0.0 || o.friction_mu_axial.value.value_or(0.0) > 0.0 ||
                        o.friction_mu_lateral.value.value_or(0.0) > 0.0;
  if (deck.moordyn_banner && statics_only && friction)
    err << " note: deck line " << std::max({o.friction_mu.line, o.friction_mu_axial.line, o.friction_mu_lateral.line})
        << ": the MoorDyn deck's seabed friction does not act in this still-water static equilibrium "
           "(it acts in a time-domain run)\n";
  if (deck.moordyn_banner && o.dt_m.value && !o.t_max.value)
    err << " note: deck line " << o.dt_m.line
        << ": a MoorDyn deck without TMax (MoorDyn takes the duration from its host): this standalone run "
           "computes the static equilibrium only; add TMax to the OPTIONS for a time-domain run\n";
}

// The range graphs of the lines with the LINES Outputs flag r, sampled at every output time
// t >= RangeStart and written when the run completes (docs/outputs.md).
class RangeGraphs {
 public:
  RangeGraphs(const deck::Deck& deck, const model::Model& model) : range_start_(deck.options.range_start.value) {
    const env::Environment& environment = model.spec().environment;
    seabed_ = environment.has_seabed();
    const std::vector<io::StaticProfileLine> profile = model::static_profile(model);
    for (const deck::Line& row : deck.lines) {
      if (!row.outputs.range_graph) continue;
      for (const io::StaticProfileLine& line : profile)
        if (line.line_id == row.id) graphs_.emplace_back(row.id, line.arc_length, seabed_);
    }
  }

  void sample(const model::Model& model, double t) {
    if (graphs_.empty() || t < range_start_ - 1e-9 * std::max(1.0, std::fabs(range_start_))) return;
    const env::Environment& environment = model.spec().environment;
    const std::vector<io::StaticProfileLine> profile = model::static_profile(model);
    for (io::RangeGraph& graph : graphs_) {
      for (const io::StaticProfileLine& line : profile) {
        if (line.line_id != graph.line_id()) continue;
        clearance_.assign(line.arc_length.size(), 0.0);
        if (seabed_)
          for (std::size_t i = 0; i < clearance_.size(); ++i)
            clearance_[i] = line.positions[3 * i + 2] -
                            environment.floor_at(line.positions[3 * i], line.positions[3 * i + 1]).z;
        graph.add(t, {line.tension, line.curvature, line.bend_moment, line.declination, clearance_});
      }
    }
  }

  void write(const std::string& root) const {
    for (const io::RangeGraph& graph : graphs_) io::write_range_graph(io::line_range_path(root, graph.line_id()), graph);
  }

 private:
  double range_start_{0.0};
  bool seabed_{false};
  std::vector<io::RangeGraph> graphs_;
  std::vector<double> clearance_;
};

// The record of the FAILURE rows of a run, <root>.failures.json (docs/line_failure.md):
// rewritten whenever a row fires, so a run that stops early keeps the events it had.
void write_failure_record(const std::string& root, const model::Model& model) {
  const std::string path = root + ".failures.json";
  std::ofstream file(path, std::ios::trunc);
  if (!file) throw InputError(path, "", "cannot be opened for writing");
  const auto number = [](double value) { return std::isfinite(value) ? io::format_es(value, 24, 16, 3) : "null"; };
  file << "{\n  \"schema\": \"cabledyn-failures-v1\",\n  \"rows\": " << model.spec().failures.size()
       << ",\n  \"events\": [";
  const std::vector<model::FailureEvent>& events = model.failure_events();
  for (std::size_t k = 0; k < events.size(); ++k) {
    const model::FailureEvent& event = events[k];
    file << (k ? ",\n" : "\n") << "    {\"id\": " << event.id << ", \"point\": " << event.point
         << ", \"reserve_point\": " << event.reserve_point << ", \"time\": " << number(event.time)
         << ", \"trigger\": \"" << (event.by_tension ? "FailTen" : "FailTime") << "\", \"ends\": [";
    for (std::size_t e = 0; e < event.ends.size(); ++e)
      file << (e ? ", " : "") << "{\"line\": " << event.ends[e].line << ", \"end\": \""
           << (event.ends[e].end_b ? "B" : "A") << "\", \"tension\": " << number(event.ends[e].tension) << "}";
    file << "]}";
  }
  file << (events.empty() ? "]\n}\n" : "\n  ]\n}\n");
  if (!file) throw InputError(path, "", "could not be written");
}

int fail(std::ostream& err, int code) {
  err << kDriver << ": ended with exit code " << code << "\n";
  return code;
}

// The static profile's title: the static route's, the Hermite route's, or the mixed deck's.
io::StaticProfileRoute profile_route(const model::Model& model) {
  if (model.hermite_lines().empty()) return io::StaticProfileRoute::kStatic;
  return model.lines().empty() ? io::StaticProfileRoute::kHermite : io::StaticProfileRoute::kCoupled;
}

// The .out title of a dynamic run: free Rigid6 bodies, EI = 0 lines, bending cables only, or both.
io::OutputRoute dynamic_route(const model::ModelSpec& spec) {
  for (const model::BodySpec& body : spec.bodies)
    if (body.free) return io::OutputRoute::kRigid6;
  if (spec.hermite_lines.empty()) return io::OutputRoute::kDynamicLine;
  return spec.lines.empty() ? io::OutputRoute::kHermite : io::OutputRoute::kMixed;
}

// The static profile, and the static p/t tables of lines that ask for them (static runs only).
void write_static_files(const std::string& root, const model::Model& model, bool line_tables) {
  io::write_static_profile(io::static_profile_path(root), profile_route(model), model::static_profile(model));
  // The cubic-Hermite route (every line finite-EI) adds the element extrema (docs/outputs.md).
  if (profile_route(model) == io::StaticProfileRoute::kHermite)
    io::write_elements_table(io::elements_path(root), model::element_extrema(model));
  if (!line_tables) return;
  for (const model::LineResult& line : model.lines()) {
    const model::LineSpec& spec = model.spec().lines[model.line_index(line.id)];
    const std::span<const double> positions{line.state->q.data(), static_cast<std::size_t>(line.state->q.size())};
    if (spec.write_positions) io::write_static_line_positions(root, line.id, positions);
    if (spec.write_tensions) io::write_static_line_tensions(root, line.id, line.element_tension);
  }
  for (const model::HermiteLineResult& line : model.hermite_lines()) {
    const model::HermiteLineSpec& spec = model.spec().hermite_lines[model.hermite_line_index(line.id)];
    const std::span<const double> positions{line.positions.data(), static_cast<std::size_t>(line.positions.size())};
    if (spec.write_positions) io::write_static_line_positions(root, line.id, positions);
    if (spec.write_tensions) io::write_static_line_tensions(root, line.id, line.element_tension);
  }
}

}  // namespace

int run_deck(const std::string& deck_path, const std::string& out_root, std::ostream& out,
             std::ostream& err) {
  print_banner(err);
  err << " Parsing CableDyn input file: " << deck_path << "\n";
  PreparedDeck prepared;
  // The model's warnings (a remeshed cable, a large control command) reach the console; its
  // informational messages do not (the driver prints its own summary of them).
  MessageSink messages;
  messages.set_listener([&err](const Message& message) {
    if (message.severity != Severity::kInfo)
      err << (message.severity == Severity::kWarning ? "WARNING: " : "ERROR: ") << message.text << "\n";
  });
  std::optional<model::Model> model;
  std::vector<io::ChannelSpec> channels;
  try {
    prepared = prepare(deck_path);
    note_ignored_moordyn_options(prepared.deck, err);
    model.emplace(prepared.spec, &messages);
    channels = checked_channels(prepared.deck, *model);
  } catch (const deck::DeckError& error) {
    err << "CableDyn_DeckDriver: " << error.what() << "\n";
    return fail(err, 1);
  } catch (const Error& error) {
    err << kDriver << ": " << error.what() << "\n";
    return fail(err, 1);
  }

  std::vector<int> line_ids;
  for (const model::LineSpec& line : prepared.spec.lines) line_ids.push_back(line.id);
  for (const model::HermiteLineSpec& line : prepared.spec.hermite_lines) line_ids.push_back(line.id);
  if (auto conflict = overwrite_conflict(out_root, deck_path, prepared.inputs, line_ids)) {
    err << *conflict << "\n";
    return fail(err, 1);
  }
  if (auto problem = probe_writable(out_root)) {
    err << *problem << "\n";
    return fail(err, 1);
  }
  std::string lock_error;
  std::optional<RunLock> lock = RunLock::acquire(out_root, lock_error);
  if (!lock) {
    err << lock_error << "\n";
    return fail(err, 1);
  }

  // TMax 0 selects the static initialisation only (docs/options.md); a deck with bending
  // cables then takes the static route and its files.
  const bool dynamic = prepared.spec.clock.is_dynamic() &&
                       (prepared.spec.hermite_lines.empty() || *prepared.spec.clock.t_max > 0.0);
  const io::OutputRoute route = dynamic ? dynamic_route(prepared.spec) : io::OutputRoute::kStatic;
  std::vector<double> values;
  try {
    try {
      model->solve_statics();
    } catch (const ConvergenceError& error) {
      err << kDriver << ": " << error.what() << "\n";
      io::open_main_output(out_root, route, channels, false);
      return fail(err, 2);
    }
    report_initial_state(*model, err);
    RangeGraphs ranges(prepared.deck, *model);

    if (!dynamic) {
      io::TimeSeriesWriter table = io::open_main_output(out_root, route, channels);
      model::channel_values(*model, channels, values);
      table.write_row(0.0, values);
      write_static_files(out_root, *model, true);
      ranges.sample(*model, 0.0);
      ranges.write(out_root);
      out << kDriver << ": converged run written to " << io::main_output_path(out_root) << "\n";
      return 0;
    }

    const double dt = *prepared.spec.clock.dt, t_max = *prepared.spec.clock.t_max;
    const long steps = std::lround(t_max / dt);
    // The Hermite route writes its converged initial state as .static.out (docs/outputs.md).
    if (!model->hermite_lines().empty()) write_static_files(out_root, *model, false);
    model->start_dynamics();
    io::TimeSeriesWriter table = io::open_main_output(out_root, route, channels);
    std::vector<io::TimeSeriesWriter> position_files, tension_files;
    std::vector<int> position_lines, tension_lines;
    std::vector<int> cable_position_lines, cable_tension_lines;  // into hermite_lines()
    for (const model::HermiteLineResult& line : model->hermite_lines()) {
      const model::HermiteLineSpec& spec = prepared.spec.hermite_lines[model->hermite_line_index(line.id)];
      if (spec.write_positions) {
        position_files.push_back(io::open_line_positions_history(out_root, line.id, line.line->node_count()));
        cable_position_lines.push_back(model->hermite_line_index(line.id));
      }
      if (spec.write_tensions) {
        tension_files.push_back(io::open_line_tensions_history(out_root, line.id, line.line->element_count()));
        cable_tension_lines.push_back(model->hermite_line_index(line.id));
      }
    }
    for (const model::LineResult& line : model->lines()) {
      const model::LineSpec& spec = prepared.spec.lines[model->line_index(line.id)];
      if (spec.write_positions) {
        position_files.push_back(io::open_line_positions_history(out_root, line.id, line.line->node_count()));
        position_lines.push_back(model->line_index(line.id));
      }
      if (spec.write_tensions) {
        tension_files.push_back(io::open_line_tensions_history(out_root, line.id, line.line->element_count()));
        tension_lines.push_back(model->line_index(line.id));
      }
    }
    const auto write_rows = [&](double t) {
      model::channel_values(*model, channels, values);
      table.write_row(t, values);
      // The bending cables' files come first (opened first), then the EI = 0 lines'.
      const std::size_t cable_p = cable_position_lines.size(), cable_t = cable_tension_lines.size();
      for (std::size_t k = 0; k < position_files.size(); ++k) {
        const Eigen::VectorXd& q = k < cable_p ? model->hermite_lines()[cable_position_lines[k]].positions
                                               : model->lines()[position_lines[k - cable_p]].state->q;
        position_files[k].write_row(t, std::span<const double>(q.data(), static_cast<std::size_t>(q.size())));
      }
      for (std::size_t k = 0; k < tension_files.size(); ++k)
        tension_files[k].write_row(t, k < cable_t ? model->hermite_lines()[cable_tension_lines[k]].element_tension
                                                  : model->lines()[tension_lines[k - cable_t]].element_tension);
      ranges.sample(*model, t);
    };
    write_rows(0.0);
    const bool failure_rows = !prepared.spec.failures.empty();
    std::size_t failures_printed = 0;
    if (failure_rows) write_failure_record(out_root, *model);
    out << "Dynamic simulation: " << steps << " step(s), simulated duration " << io::format_f(t_max, 12, 3)
        << " s, dtM = " << io::format_es(dt, 12, 5) << " s.\n";
    const auto start = std::chrono::steady_clock::now();
    long next_report = 1, iterations = 0;
    for (long step = 1; step <= steps; ++step) {
      try {
        model->advance(dt);
      } catch (const ConvergenceError& error) {
        table.flush();
        err << kDriver << ": " << error.what() << "\n";
        return fail(err, 2);
      }
      const double t_now = static_cast<double>(step) * dt;
      iterations += model->last_step_iterations();
      write_rows(t_now);
      if (failures_printed < model->failure_events().size()) {
        for (; failures_printed < model->failure_events().size(); ++failures_printed)
          out << model::failure_event_text(model->failure_events()[failures_printed]) << "\n";
        write_failure_record(out_root, *model);
      }
      // Progress in 5 % steps: step >= ceil(k steps / 20).
      while (next_report <= 20 && step * 20 >= next_report * steps) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double fraction = static_cast<double>(step) / static_cast<double>(steps);
        out << "Progress: " << io::format_f(100.0 * fraction, 6, 1) << "% | t = " << io::format_f(t_now, 12, 3)
            << " s | elapsed " << hms(elapsed) << " | ETA " << hms(elapsed * (1.0 - fraction) / fraction) << "\n";
        ++next_report;
      }
    }
    ranges.write(out_root);
    const dynamics::RecoveryStats stats = model->recovery_stats();
    if (stats.subdivided_intervals > 0)
      out << "Recovery audit: " << stats.subdivided_intervals << " interval(s) subdivided, deepest halving dt/"
          << (1 << stats.deepest_halving) << ".\n";
    if (!model->hermite_lines().empty()) {
      const model::HermiteRunStats cable = model->hermite_stats();
      out << "Finite-EI recovery: " << cable.subdivided_intervals << " interval(s) subdivided, largest subdivision "
          << cable.largest_subdivision << " substep(s).\n";
      if (cable.worst_tensile.occurred)
        out << "Tensile monitor: line " << cable.tensile_line << " worst three-element mean axial force "
            << e_format(cable.worst_tensile.mean_force) << " N against " << e_format(cable.worst_tensile.threshold)
            << " N at element " << cable.worst_tensile.centre_element + 1 << ", t = "
            << io::format_f(cable.worst_tensile.time, 12, 3) << " s.\n";
      else if (prepared.spec.hermite.tensile_safety != dynamics::TensileSafety::kOff)
        out << "Tensile monitor: no element-mean compression beyond the tolerance.\n";
    }
    if (failure_rows)
      out << "Line failures: " << model->failure_events().size() << " of " << prepared.spec.failures.size()
          << " FAILURE row(s) fired, recorded in " << out_root << ".failures.json.\n";
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::size_t line_count = model->lines().size() + model->hermite_lines().size();
    out << "Run summary: " << steps << " step(s) of " << line_count << " line(s), "
        << fixed(static_cast<double>(iterations) / static_cast<double>(std::max(steps, 1L)) /
                     static_cast<double>(std::max<std::size_t>(line_count, 1)), 2)
        << " Newton iterations per line step, wall " << fixed(wall, 2) << " s ("
        << real_time_ratio(t_max / std::max(wall, 1e-9)) << "x real time).\n";
    out << kDriver << ": converged run written to " << io::main_output_path(out_root) << "\n";
    return 0;
  } catch (const AdmissibilityError& error) {  // non-finite output, degenerate geometry
    err << kDriver << ": " << error.what() << "\n";
    return fail(err, 2);
  } catch (const Error& error) {
    err << kDriver << ": " << error.what() << "\n";
    return fail(err, 1);
  }
}

int check_deck(const std::string& deck_path, std::ostream& out, std::ostream& err) {
  // The deck is checked against the rules every consumer shares; rules of the standalone run
  // alone (its clock, its auxiliary files) and features this build cannot run yet are notes,
  // so a host-coupled deck (dtM without TMax) checks clean.
  deck::ParseSettings settings;
  settings.use = deck::DeckUse::kAny;
  const deck::CheckReport report = deck::check_deck(deck_path, settings);
  for (const deck::Diagnostic& diagnostic : report.diagnostics) err << diagnostic.text() << "\n";
  if (!report.ok()) {
    err << kDriver << ": " << report.diagnostics.size() << " error(s) in " << deck_path << "\n";
    return 1;
  }
  settings.use = deck::DeckUse::kStandalone;
  const deck::CheckReport standalone = deck::check_deck(deck_path, settings);
  for (const deck::Diagnostic& note : standalone.diagnostics)
    out << "note: to run standalone: " << note.text() << "\n";
  const std::vector<deck::Diagnostic> later = model::unsupported_features(*report.deck);
  for (const deck::Diagnostic& note : later) out << "note: " << note.text() << "\n";
  out << kDriver << ": " << deck_path << " is a valid deck"
      << (later.empty() ? "" : " (it needs features this build does not run yet)") << "\n";
  return 0;
}

int statics_json(const std::string& deck_path, std::ostream& out, std::ostream& err) {
  try {
    PreparedDeck prepared = prepare(deck_path);
    model::Model model(prepared.spec);
    model.solve_statics();
    io::write_statics_json(out, model::statics_report(model));
    return 0;
  } catch (const deck::DeckError& error) {
    err << "CableDyn_DeckDriver: " << error.what() << "\n";
    return 1;
  } catch (const ConvergenceError& error) {
    err << kDriver << ": " << error.what() << "\n";
    return 2;
  } catch (const AdmissibilityError& error) {
    err << kDriver << ": " << error.what() << "\n";
    return 2;
  } catch (const Error& error) {
    err << kDriver << ": " << error.what() << "\n";
    return 1;
  }
}

}  // namespace cabledyn::driver
