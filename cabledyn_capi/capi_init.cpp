// Initialisation entry points of the C ABI: InitDeck (a deck through the parser, the model
// builder and the static solve) and the raw-array InitLine / InitLines. Every Init is atomic:
// the new session replaces the handle's only when everything succeeded.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <string_view>

#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/io/channels.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model_outputs.hpp"
#include "capi_entry.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::capi::Handle;
using cabledyn::capi::Needs;

// deck_path_len bytes; an embedded NUL ends the text early and trailing blanks are ignored.
std::string path_argument(const char* text, int length, const char* function) {
  if (text == nullptr) throw InputError(function, "deck_path", "is NULL");
  if (length < 1) throw InputError(function, "deck_path_len", "must be at least 1", std::to_string(length));
  std::string_view view(text, static_cast<std::size_t>(length));
  view = view.substr(0, view.find('\0'));
  while (!view.empty() && (view.back() == ' ' || view.back() == '\t')) view.remove_suffix(1);
  if (view.empty()) throw InputError(function, "deck_path", "is empty");
  return std::string(view);
}

}  // namespace

// Deck content the C ABI cannot run (docs/capi.md "CableDyn_InitDeck"): the host owns the
// motion and the waves. Shared with the MoorDyn face (capi_session.hpp).
void cabledyn::capi::refuse_host_owned_features(const cabledyn::deck::Deck& deck, bool host_sets_controls,
                                                 bool face_moves_coupled_bodies) {
  const auto& options = deck.options;
  if (options.motion_file.value)
    throw InputError("deck line " + std::to_string(options.motion_file.line), "motionFile",
                     "is not supported through the C ABI: prescribe the motion with CableDyn_Step");
  if (options.waves.value.model != cabledyn::deck::WaveSpec::Model::kNone)
    throw InputError("deck line " + std::to_string(options.waves.line), "waves",
                     "is not supported through the C ABI: the library keeps no clock to evaluate them");
  // Supported by the standalone driver or the OpenFAST module only (the original's list).
  const auto refuse_section = [](const auto& rows, const char* section, const char* where) {
    if (!rows.empty())
      throw InputError("deck line " + std::to_string(rows.front().line), section,
                       std::string("is not supported through the C ABI (") + where + ")");
  };
  refuse_section(deck.failures, "FAILURE", "line failures run in the standalone driver and the OpenFAST module");
  if (!host_sets_controls)
    refuse_section(deck.controls, "CONTROL", "this face has no control-channel call: CableDyn_SetLineControl sets them");
  refuse_section(deck.turbines, "TURBINES",
                 "FAST.Farm coupling is not built yet; the standalone driver runs TURBINES decks");
  for (const cabledyn::deck::Point& point : deck.points) {
    using Kind = cabledyn::deck::PointKind;
    if (point.kind == Kind::kTurbine)
      throw InputError("deck line " + std::to_string(point.line), "POINTS type \"" + point.type_as_written + "\"",
                       "is not supported through the C ABI (FAST.Farm coupling is not built yet; the standalone "
                       "driver runs TURBINES decks)");
  }
  // Prescribed bodies and the standalone vessel need a 6-DOF host motion the ABI does not carry
  // yet; the MoorDyn face carries Coupled bodies (its 6-entry coupled blocks) and nothing else.
  for (const cabledyn::deck::Body& body : deck.bodies) {
    if (!face_moves_coupled_bodies)
      throw InputError("deck line " + std::to_string(body.line), "BODIES",
                       "is not supported through the C ABI in this build (bodies need a 6-DOF host motion)");
    if (body.kind == cabledyn::deck::BodyKind::kFixed)
      throw InputError("deck line " + std::to_string(body.line),
                       "BODIES " + std::to_string(body.id) + " type \"" + body.type_as_written + "\"",
                       "is not supported through the MoorDyn face (its Body.h handles count the Coupled "
                       "bodies only; give the body's points as Fixed points)");
    if (body.kind != cabledyn::deck::BodyKind::kCoupled)
      throw InputError("deck line " + std::to_string(body.line),
                       "BODIES " + std::to_string(body.id) + " type \"" + body.type_as_written + "\"",
                       "is not supported through the MoorDyn face (only Coupled/Vessel bodies: a free Rigid6 body "
                       "runs in the standalone driver only, and CoupledPinned bodies are not built)");
  }
  if (options.vessel_motion.value || options.vessel_rao.value)
    throw InputError("deck line " + std::to_string(std::max(options.vessel_motion.line, options.vessel_rao.line)),
                     "vesselMotion/vesselRAO", "is not supported through the C ABI: the host prescribes the motion");
  if (!options.wave_trains.empty())
    throw InputError("deck line " + std::to_string(options.wave_trains.front().line), "wavetrain",
                     "is not supported through the C ABI: the library keeps no clock to evaluate them");
}

namespace {

int init_deck(Handle& handle, const char* deck_path, int deck_path_len) {
  const char* const function = "CableDyn_InitDeck";
  const std::string path = path_argument(deck_path, deck_path_len, function);
  cabledyn::deck::ParseSettings settings;
  settings.use = cabledyn::deck::DeckUse::kStandalone;
  settings.host_sets_controls = true;  // CONTROL channels: CableDyn_SetLineControl
  const cabledyn::deck::Deck deck = cabledyn::deck::read_deck(path, settings);
  cabledyn::capi::refuse_host_owned_features(deck, true);
  cabledyn::model::ModelSpec spec = cabledyn::model::deck_to_spec(deck);
  // A deck with finite-EI lines takes the aggregate route (docs/capi.md).
  const bool aggregate = !spec.hermite_lines.empty();
  double dt_m = 0.0;
  if (aggregate) {
    const std::string cable = "LINE " + std::to_string(spec.hermite_lines.front().id) + " (a finite-EI line, deck line " +
                              std::to_string(spec.hermite_lines.front().deck_line) + ")";
    if (!deck.options.dt_m.value)
      throw InputError("OPTIONS", "dtM",
                       "must be declared for a deck with finite-EI lines (the C ABI's aggregate route, " + cable +
                           "): every CableDyn_Step must use it");
    dt_m = *deck.options.dt_m.value;
    if (spec.current || spec.sea)
      throw InputError("deck line " + std::to_string(deck.options.current.line), "current",
                       "is not supported through the C ABI for a deck with finite-EI lines (the aggregate route, " +
                           cable + ", runs in still water)");
    // Every step from its committed state alone, so a restored state continues bit-identically.
    spec.hermite.reuse_factor_across_steps = false;
  }
  auto model = std::make_unique<cabledyn::model::Model>(std::move(spec), &handle.messages);
  // OUTPUTS are parsed and checked (a host may evaluate them with CableDyn_EvalChannel); no
  // file is written.
  std::vector<cabledyn::io::ChannelToken> tokens;
  for (const auto& channel : deck.outputs) tokens.push_back({channel.name, channel.line});
  std::vector<cabledyn::io::ChannelSpec> channels =
      cabledyn::io::parse_channels(tokens, cabledyn::model::output_catalog(*model));
  cabledyn::model::require_evaluable(channels);

  std::vector<Eigen::Vector3d> positions;
  for (const auto& point : model->spec().points) positions.push_back(point.position);
  model->host_motion().activate(positions);
  model->set_commit_unconverged(true);
  model->solve_statics();
  model->start_dynamics();
  std::unique_ptr<cabledyn::capi::Session> session = cabledyn::capi::make_session(std::move(model), aggregate);
  session->dt_m = dt_m;
  session->channels = std::move(channels);
  for (const auto& point : deck.points)
    if (point.kind == cabledyn::deck::PointKind::kConnect) session->connect_point_ids.push_back(point.id);
  handle.session = std::move(session);
  handle.initialized = true;
  return CD_C_OK;
}

// The checks of one raw line's arrays (docs/capi.md "CableDyn_InitLine").
void check_raw_line(const char* function, int n_nodes, int n_elem, const double* q0, const double* v0,
                    const int* elem_conn, const double* l0, const double* ea, const double* rho_a,
                    const int* fixed_dofs, int n_fixed) {
  using cabledyn::capi::require_array;
  using cabledyn::capi::require_finite_array;
  if (n_nodes < 2) throw InputError(function, "n_nodes", "must be at least 2", std::to_string(n_nodes));
  if (n_elem < 1) throw InputError(function, "n_elem", "must be at least 1", std::to_string(n_elem));
  if (n_fixed < 0) throw InputError(function, "n_fixed", "must be at least 0", std::to_string(n_fixed));
  require_array(q0, 3LL * n_nodes, function, "q0");
  require_array(v0, 3LL * n_nodes, function, "v0");
  require_array(elem_conn, 2LL * n_elem, function, "elem_conn");
  require_array(l0, n_elem, function, "l0");
  require_array(ea, n_elem, function, "ea");
  require_array(rho_a, n_elem, function, "rho_a");
  require_array(fixed_dofs, n_fixed, function, "fixed_dofs");
  require_finite_array(q0, 3 * n_nodes, function, "q0");
  require_finite_array(v0, 3 * n_nodes, function, "v0");
  for (int e = 0; e < n_elem; ++e) {
    for (const auto& [values, name] : {std::pair{l0, "l0"}, std::pair{ea, "ea"}, std::pair{rho_a, "rho_a"}})
      if (!(values[e] > 0.0) || !std::isfinite(values[e]))
        throw InputError(function, std::string(name) + "[" + std::to_string(e) + "]", "must be finite and > 0",
                         cabledyn::format_value(values[e]));
    for (int k = 0; k < 2; ++k)
      if (elem_conn[2 * e + k] < 1 || elem_conn[2 * e + k] > n_nodes)
        throw InputError(function, "elem_conn[" + std::to_string(2 * e + k) + "]",
                         "must be a 1-based node index in [1, " + std::to_string(n_nodes) + "]",
                         std::to_string(elem_conn[2 * e + k]));
  }
  std::set<int> seen;
  for (int k = 0; k < n_fixed; ++k) {
    if (fixed_dofs[k] < 1 || fixed_dofs[k] > 3 * n_nodes)
      throw InputError(function, "fixed_dofs[" + std::to_string(k) + "]",
                       "must be a 1-based DOF index in [1, " + std::to_string(3 * n_nodes) + "]",
                       std::to_string(fixed_dofs[k]));
    if (!seen.insert(fixed_dofs[k]).second)
      throw InputError(function, "fixed_dofs[" + std::to_string(k) + "]", "repeats a DOF", std::to_string(fixed_dofs[k]));
  }
}

void check_rho_inf(const char* function, double rho_inf) {
  if (!(rho_inf >= 0.0 && rho_inf <= 1.0))
    throw InputError(function, "rho_inf", "must be in [0, 1]", cabledyn::format_value(rho_inf));
}

// One raw line's arrays (already checked) as the core's 0-based spec.
cabledyn::dynamics::RawLineSpec raw_line(int n_nodes, int n_elem, const double* q0, const double* v0,
                                         const int* elem_conn, const double* l0, const double* ea,
                                         const double* rho_a, const int* fixed_dofs, int n_fixed) {
  cabledyn::dynamics::RawLineSpec spec;
  spec.node_count = n_nodes;
  spec.q0 = Eigen::Map<const Eigen::VectorXd>(q0, 3 * n_nodes);
  spec.v0 = Eigen::Map<const Eigen::VectorXd>(v0, 3 * n_nodes);
  for (int e = 0; e < n_elem; ++e) {
    spec.elements.push_back({elem_conn[2 * e] - 1, elem_conn[2 * e + 1] - 1});
    spec.unstretched_length.push_back(l0[e]);
    spec.axial_stiffness.push_back(ea[e]);
    spec.mass_per_length.push_back(rho_a[e]);
  }
  for (int k = 0; k < n_fixed; ++k) spec.prescribed_dofs.push_back(fixed_dofs[k] - 1);
  return spec;
}

// The new session replaces the handle's only once the system is built (atomic Init).
int install_raw(Handle& handle, std::vector<cabledyn::dynamics::RawLineSpec> lines, std::vector<int> map,
                int tension_only, double rho_inf) {
  auto session = std::make_unique<cabledyn::capi::Session>();
  session->raw = std::make_unique<cabledyn::dynamics::RawTrussSystem>(std::move(lines), std::move(map),
                                                                      tension_only != 0, rho_inf);
  handle.session = std::move(session);
  handle.initialized = true;
  return CD_C_OK;
}

}  // namespace

extern "C" {

void CableDyn_InitDeck(void* handle, const char* deck_path, int deck_path_len, int* err_stat) {
  *err_stat = cabledyn::capi::entry(handle, "CableDyn_InitDeck", Needs::kHandle,
                                    [&](Handle& h) { return init_deck(h, deck_path, deck_path_len); });
}

void CableDyn_InitLine(void* handle, int n_nodes, int n_elem, const double* q0, const double* v0,
                       const int* elem_conn, const double* l0, const double* ea, const double* rho_a,
                       const int* fixed_dofs, int n_fixed, int tension_only, double rho_inf, int* err_stat) {
  *err_stat = cabledyn::capi::entry(handle, "CableDyn_InitLine", Needs::kHandle, [&](Handle& h) -> int {
    check_raw_line("CableDyn_InitLine", n_nodes, n_elem, q0, v0, elem_conn, l0, ea, rho_a, fixed_dofs, n_fixed);
    check_rho_inf("CableDyn_InitLine", rho_inf);
    std::vector<cabledyn::dynamics::RawLineSpec> lines;
    lines.push_back(raw_line(n_nodes, n_elem, q0, v0, elem_conn, l0, ea, rho_a, fixed_dofs, n_fixed));
    return install_raw(h, std::move(lines), {}, tension_only, rho_inf);
  });
}

void CableDyn_InitLines(void* handle, int n_lines, const int* n_nodes, const int* n_elem, const int* n_fixed,
                        const double* q0, const double* v0, const int* elem_conn, const double* l0,
                        const double* ea, const double* rho_a, const int* fixed_dofs, const int* coupled_map,
                        int n_coupled_map, int tension_only, double rho_inf, int* err_stat) {
  const char* const function = "CableDyn_InitLines";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kHandle, [&](Handle& h) -> int {
    std::vector<cabledyn::dynamics::RawLineSpec> lines;
    if (n_lines < 1) throw InputError(function, "n_lines", "must be at least 1", std::to_string(n_lines));
    cabledyn::capi::require_array(n_nodes, n_lines, function, "n_nodes");
    cabledyn::capi::require_array(n_elem, n_lines, function, "n_elem");
    cabledyn::capi::require_array(n_fixed, n_lines, function, "n_fixed");
    long long nodes = 0, elements = 0, fixed = 0;
    for (int i = 0; i < n_lines; ++i) {
      const std::string line = "line " + std::to_string(i + 1);
      const long long node_offset = 3 * nodes, elem_offset = elements, fixed_offset = fixed;
      if (n_nodes[i] < 2 || n_elem[i] < 1 || n_fixed[i] < 0)
        throw InputError(function, line, "needs n_nodes >= 2, n_elem >= 1 and n_fixed >= 0");
      cabledyn::capi::require_array(q0, 1, function, "q0");
      cabledyn::capi::require_array(v0, 1, function, "v0");
      cabledyn::capi::require_array(elem_conn, 1, function, "elem_conn");
      cabledyn::capi::require_array(l0, 1, function, "l0");
      cabledyn::capi::require_array(ea, 1, function, "ea");
      cabledyn::capi::require_array(rho_a, 1, function, "rho_a");
      check_raw_line(function, n_nodes[i], n_elem[i], q0 + node_offset, v0 + node_offset,
                     elem_conn + 2 * elem_offset, l0 + elem_offset, ea + elem_offset, rho_a + elem_offset,
                     fixed_dofs ? fixed_dofs + fixed_offset : nullptr, n_fixed[i]);
      lines.push_back(raw_line(n_nodes[i], n_elem[i], q0 + node_offset, v0 + node_offset, elem_conn + 2 * elem_offset,
                               l0 + elem_offset, ea + elem_offset, rho_a + elem_offset,
                               fixed_dofs ? fixed_dofs + fixed_offset : nullptr, n_fixed[i]));
      nodes += n_nodes[i];
      elements += n_elem[i];
      fixed += n_fixed[i];
    }
    if (n_coupled_map != 0 && n_coupled_map != 6 * n_lines)
      throw InputError(function, "n_coupled_map", "must be 0 or 6 n_lines = " + std::to_string(6 * n_lines),
                       std::to_string(n_coupled_map));
    cabledyn::capi::require_array(coupled_map, n_coupled_map, function, "coupled_map");
    check_rho_inf(function, rho_inf);
    std::vector<int> map;
    for (int k = 0; k < n_coupled_map; ++k) {
      if (coupled_map[k] < 1)
        throw InputError(function, "coupled_map[" + std::to_string(k) + "]", "must be a positive 1-based system DOF",
                         std::to_string(coupled_map[k]));
      map.push_back(coupled_map[k] - 1);
    }
    return install_raw(h, std::move(lines), std::move(map), tension_only, rho_inf);
  });
}

}  // extern "C"
