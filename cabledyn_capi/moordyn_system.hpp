// What a MoorDyn handle points to (the MoorDyn v2 face, include/cabledyn/moordyn/): the deck's
// model before MoorDyn_Init and the capi::Session after it, MoorDyn's coupled layout (Coupled
// and Vessel points only, POINTS order), the deck's end order of each line, the logger and
// the object handles. Plain C++; the extern "C" functions are in moordyn_*.cpp.
#pragma once

#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cabledyn/moordyn/MoorDyn2.h"
#include "cabledyn_core/base/message_sink.hpp"
#include "cabledyn_core/env/host_fluid.hpp"
#include "cabledyn_core/model/model.hpp"
#include "capi_session.hpp"

namespace cabledyn::moordyn_face {

struct System;

/// Which of the model's lines a MoorDyn line handle reaches (moordyn_objects.hpp line_ref).
struct LineRef {
  bool bending{false};  ///< a finite-EI cable (Model::hermite_lines) rather than an EI = 0 line
  int index{0};         ///< into Model::lines() or Model::hermite_lines()
};

/// The object a MoorDynLine / MoorDynPoint / MoorDynWaves / MoorDynSeafloor points to: its
/// system and its index (model line or point index). Owned by the system.
struct ObjectHandle {
  enum class Kind { kLine, kPoint, kWaves, kSeafloor };
  Kind kind{Kind::kLine};
  System* system{nullptr};
  int index{0};
};

/// MoorDyn's two thresholds: messages at or above `verbosity` go to stderr, at or above
/// `log_level` to the log file (when one is open).
class Logger {
 public:
  void write(int level, const std::string& text) noexcept;
  int verbosity{MOORDYN_MSG_LEVEL};
  int log_level{MOORDYN_MSG_LEVEL};
  std::ofstream file;
};

struct System {
  static constexpr unsigned kMagic = 0x4D447953u;
  unsigned magic{kMagic};
  std::string deck_path;
  /// The spec the model is built from, kept to rebuild it (MoorDyn_Init again, or with the
  /// host-sampled fluid of MoorDyn_ExternalWaveKinInit).
  model::ModelSpec spec;
  /// Before MoorDyn_Init: the built model (statics not solved); after: null (in session).
  std::unique_ptr<model::Model> pending;
  std::unique_ptr<capi::Session> session;
  MessageSink messages;
  Logger logger;
  /// Per model line: true when the deck wrote it anchor first, so the deck's AttachA is the
  /// core's End B and MoorDyn's node i is the core's node N - i.
  std::vector<bool> line_swapped;
  /// The same per bending cable (Model::hermite_lines order).
  std::vector<bool> hermite_swapped;
  /// MoorDyn's lines, both kinds, in the deck's LINES order: a line handle's index is its
  /// position here (MoorDyn_GetLine(l) is line_refs[l - 1]).
  std::vector<LineRef> line_refs;
  /// MoorDyn's coupled layout: the index of each Coupled/Vessel point, in POINTS order.
  std::vector<int> coupled_points;
  std::vector<ObjectHandle> lines, points;  // sized once at creation: their addresses are the handles
  ObjectHandle waves{ObjectHandle::Kind::kWaves}, seafloor{ObjectHandle::Kind::kSeafloor};
  /// Host-sampled fluid at the line nodes (MoorDyn_ExternalWaveKinInit), or null; the first
  /// sampling index of each line.
  std::shared_ptr<env::HostFluidField> external;
  std::vector<std::size_t> external_first;
  /// MoorDyn_Init_NoIC: the free points start at their deck positions, at rest (the core's
  /// bodyIC rule) instead of at their static force balance.
  bool no_ic{false};
  double dt_max{0.01};
  double cfl{0.5};

  bool initialized() const noexcept { return session != nullptr; }
  /// The model (the session's after Init). Throws InputError if a failed re-initialisation
  /// left the system without one.
  model::Model& model() { return const_cast<model::Model&>(std::as_const(*this).model()); }
  const model::Model& model() const;
  unsigned coupled_dof() const noexcept { return 3u * static_cast<unsigned>(coupled_points.size()); }
};

/// Creates a system from a deck path (InputError / DeckError on failure).
std::unique_ptr<System> create_system(const std::string& path);
/// Rebuilds the system's model from its spec (statics not solved), wiring the host fluid
/// field when there is one.
std::unique_ptr<model::Model> build_model(System& system);

/// MoorDyn_Init: statics with the coupled points at x, dynamics started with them moving at
/// xd (NULL: at rest). Atomic. moordyn_lifecycle.cpp.
int initialize_system(System& system, const double* x, const double* xd, const char* function, bool no_ic);
/// Re-publishes the line nodes as the external-kinematics sampling points (after a step).
/// moordyn_waves.cpp.
void republish_external_nodes(System& system);

/// Registry of live systems and their object handles (the face's only process-wide state,
/// as the core ABI's handle registry).
void register_system(System* system);
/// Removes the system and its objects; returns it if it was live.
System* unregister_system(void* raw) noexcept;
System* find_system(const void* raw) noexcept;
/// The live object of that kind, or nullptr.
ObjectHandle* find_object(const void* raw, ObjectHandle::Kind kind) noexcept;

/// Logs "function: text" at the error level of system (stderr when system is null).
void log_error(System* system, const char* function, const std::string& text) noexcept;

/// Maps the current exception to a MoorDyn code and logs it, prefixed by function.
int code_from_current_exception(System* system, const char* function) noexcept;

/// The body of every per-system call: a NULL or closed handle is MOORDYN_INVALID_VALUE with a
/// message; exceptions become codes; nothing crosses.
template <class Body>
int system_entry(void* raw, const char* function, Body&& body) noexcept {
  System* system = find_system(raw);
  if (system == nullptr) {
    log_error(nullptr, function, "NULL or closed MoorDyn system handle");
    return MOORDYN_INVALID_VALUE;
  }
  try {
    return body(*system);
  } catch (...) {
    return code_from_current_exception(system, function);
  }
}

/// As system_entry for an object handle of the given kind.
template <class Body>
int object_entry(const void* raw, ObjectHandle::Kind kind, const char* function, Body&& body) noexcept {
  ObjectHandle* object = find_object(raw, kind);
  if (object == nullptr) {
    log_error(nullptr, function, "NULL, closed or foreign object handle");
    return MOORDYN_INVALID_VALUE;
  }
  try {
    return body(*object->system, object->index);
  } catch (...) {
    return code_from_current_exception(object->system, function);
  }
}

/// Logs "function: text" and returns code (for refusals that are not exceptions).
int refuse(System* system, const char* function, const std::string& text, int code) noexcept;

/// Throws InputError unless the system has been initialised.
void require_initialized(const System& system, const char* function);
/// Throws InputError naming the argument when a required pointer is NULL.
void require_pointer(const void* data, const char* function, const char* name);

}  // namespace cabledyn::moordyn_face
