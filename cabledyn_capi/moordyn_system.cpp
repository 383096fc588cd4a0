#include "moordyn_system.hpp"

#include <algorithm>
#include <iostream>
#include <mutex>
#include <new>
#include <unordered_map>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/io/channels.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model_outputs.hpp"

namespace cabledyn::moordyn_face {
namespace {

struct Registry {
  std::mutex mutex;
  std::unordered_map<const void*, System*> systems;
  std::unordered_map<const void*, ObjectHandle*> objects;
};

Registry& registry() {
  static Registry instance;
  return instance;
}

// A Coupled or Vessel point is one of MoorDyn's coupled points; Fixed and Free are not.
bool is_coupled(model::PointKind kind) {
  return kind == model::PointKind::kCoupled || kind == model::PointKind::kVessel;
}

}  // namespace

void Logger::write(int level, const std::string& text) noexcept {
  try {
    if (level >= verbosity) std::cerr << text << '\n';
    if (file.is_open() && level >= log_level) file << text << '\n' << std::flush;
  } catch (...) {
    // A failing stream must not fail the call that logs.
  }
}

const model::Model& System::model() const {
  if (session) return *session->model;
  if (!pending) throw InputError("MoorDyn system", "model", "is missing: a failed MoorDyn_Init could not rebuild it");
  return *pending;
}

std::unique_ptr<model::Model> build_model(System& system) {
  model::ModelSpec spec = host_driven_spec(system);
  if (system.no_ic) spec.points_at_deck_position = true;
  auto model = std::make_unique<model::Model>(std::move(spec), &system.messages);
  // The lines' dynamics read the host's samples, which are then committed state (in the record).
  if (system.external) model->use_dynamic_fluid(system.external);
  return model;
}

std::unique_ptr<System> create_system(const std::string& path) {
  auto system = std::make_unique<System>();
  system->deck_path = path;
  System* raw = system.get();
  system->messages.set_listener([raw](const Message& message) {
    const int level = message.severity == Severity::kError     ? MOORDYN_ERR_LEVEL
                      : message.severity == Severity::kWarning ? MOORDYN_WRN_LEVEL
                                                               : MOORDYN_DBG_LEVEL;
    raw->logger.write(level, message.text);
  });
  // A host drives the system: the coupled-use rules (no dtM/TMax needed, host-owned motion).
  deck::ParseSettings settings;
  settings.use = deck::DeckUse::kCoupled;
  const deck::Deck deck = deck::read_deck(path, settings);
  capi::refuse_host_owned_features(deck, false, true);
  system->spec = model::deck_to_spec(deck);
  collect_coupled_bodies(*system, deck);
  // Save/Load and Deserialize restore a state: every bending-cable step from its committed
  // state alone (no factor kept from the step before), so a restored run is bit-identical.
  system->spec.hermite.reuse_factor_across_steps = false;
  if (system->spec.clock.dt) system->dt_max = *system->spec.clock.dt;
  system->pending = build_model(*system);
  std::vector<io::ChannelToken> tokens;
  for (const auto& channel : deck.outputs) tokens.push_back({channel.name, channel.line});
  // The face writes no output file: the channels are only checked, the Coupled bodies' (which
  // the face, not the model, carries) included.
  io::OutputCatalog catalog = model::output_catalog(*system->pending);
  for (const CoupledBody& body : system->coupled_bodies) catalog.body_ids.push_back(body.id);
  model::require_evaluable(io::parse_channels(tokens, catalog));

  const auto swapped_of = [&deck](int id) {
    for (const deck::Line& row : deck.lines)
      if (row.id == id) return row.swapped;
    return false;
  };
  for (const model::LineSpec& line : system->spec.lines) system->line_swapped.push_back(swapped_of(line.id));
  for (const model::HermiteLineSpec& line : system->spec.hermite_lines)
    system->hermite_swapped.push_back(swapped_of(line.id));
  // MoorDyn numbers the lines in deck order, whichever kind (EI = 0 or bending) each is.
  for (const deck::Line& row : deck.lines) {
    const auto& tension = system->spec.lines;
    const auto& bending = system->spec.hermite_lines;
    const auto is_row = [&row](const auto& line) { return line.id == row.id; };
    if (auto found = std::find_if(tension.begin(), tension.end(), is_row); found != tension.end())
      system->line_refs.push_back({false, static_cast<int>(found - tension.begin())});
    else if (auto cable = std::find_if(bending.begin(), bending.end(), is_row); cable != bending.end())
      system->line_refs.push_back({true, static_cast<int>(cable - bending.begin())});
    else
      throw InputError("MoorDyn system", "line " + std::to_string(row.id), "has no model line (internal)");
  }
  const auto& points = system->spec.points;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (is_coupled(points[k].kind)) system->coupled_points.push_back(static_cast<int>(k));
  for (std::size_t l = 0; l < system->line_refs.size(); ++l)
    system->lines.push_back({ObjectHandle::Kind::kLine, raw, static_cast<int>(l)});
  for (std::size_t k = 0; k < points.size(); ++k)
    system->points.push_back({ObjectHandle::Kind::kPoint, raw, static_cast<int>(k)});
  for (std::size_t b = 0; b < system->coupled_bodies.size(); ++b)
    system->bodies.push_back({ObjectHandle::Kind::kBody, raw, static_cast<int>(b)});
  system->waves.system = raw;
  system->seafloor.system = raw;
  return system;
}

void register_system(System* system) {
  std::lock_guard lock(registry().mutex);
  registry().systems[system] = system;
  for (auto* list : {&system->lines, &system->points, &system->bodies})
    for (ObjectHandle& object : *list) registry().objects[&object] = &object;
  registry().objects[&system->waves] = &system->waves;
  registry().objects[&system->seafloor] = &system->seafloor;
}

System* unregister_system(void* raw) noexcept {
  try {
    std::lock_guard lock(registry().mutex);
    auto found = registry().systems.find(raw);
    if (found == registry().systems.end()) return nullptr;
    System* system = found->second;
    registry().systems.erase(found);
    for (auto* list : {&system->lines, &system->points, &system->bodies})
      for (ObjectHandle& object : *list) registry().objects.erase(&object);
    registry().objects.erase(&system->waves);
    registry().objects.erase(&system->seafloor);
    return system;
  } catch (...) {
    return nullptr;
  }
}

System* find_system(const void* raw) noexcept {
  if (raw == nullptr) return nullptr;
  try {
    std::lock_guard lock(registry().mutex);
    auto found = registry().systems.find(raw);
    return found == registry().systems.end() ? nullptr : found->second;
  } catch (...) {
    return nullptr;
  }
}

ObjectHandle* find_object(const void* raw, ObjectHandle::Kind kind) noexcept {
  if (raw == nullptr) return nullptr;
  try {
    std::lock_guard lock(registry().mutex);
    auto found = registry().objects.find(raw);
    if (found == registry().objects.end() || found->second->kind != kind) return nullptr;
    return found->second;
  } catch (...) {
    return nullptr;
  }
}

void log_error(System* system, const char* function, const std::string& text) noexcept {
  try {
    const std::string message = std::string(function) + ": " + text;
    if (system)
      system->logger.write(MOORDYN_ERR_LEVEL, message);
    else
      std::cerr << message << '\n';
  } catch (...) {
  }
}

int refuse(System* system, const char* function, const std::string& text, int code) noexcept {
  log_error(system, function, text);
  return code;
}

int code_from_current_exception(System* system, const char* function) noexcept {
  try {
    throw;
  } catch (const Error& error) {
    log_error(system, function, error.what());
    switch (error.kind()) {
      case ErrorKind::kInput: return MOORDYN_INVALID_VALUE;
      case ErrorKind::kConvergence: return MOORDYN_NAN_ERROR;
      case ErrorKind::kAdmissibility: return MOORDYN_INVALID_VALUE;
    }
    return MOORDYN_UNHANDLED_ERROR;
  } catch (const std::bad_alloc&) {
    log_error(system, function, "allocation failed");
    return MOORDYN_MEM_ERROR;
  } catch (const std::exception& error) {
    log_error(system, function, std::string("internal error: ") + error.what());
    return MOORDYN_UNHANDLED_ERROR;
  } catch (...) {
    log_error(system, function, "unknown internal error");
    return MOORDYN_UNHANDLED_ERROR;
  }
}

void require_initialized(const System& system, const char* function) {
  if (!system.initialized())
    throw InputError(function, "system", "is not initialised: call MoorDyn_Init first");
}

void require_pointer(const void* data, const char* function, const char* name) {
  if (data == nullptr) throw InputError(function, name, "is NULL");
}

}  // namespace cabledyn::moordyn_face
