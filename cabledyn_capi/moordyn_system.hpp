// What a MoorDyn handle points to (the MoorDyn v2 face, include/cabledyn/moordyn/): the deck's
// model before MoorDyn_Init and the capi::Session after it, MoorDyn's coupled layout (the
// Coupled bodies, 6 entries each in BODIES order, then the Coupled and Vessel points, 3 each
// in POINTS order), the deck's end order of each line, the logger and the object handles.
// Plain C++; the extern "C" functions are in moordyn_*.cpp.
#pragma once

#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cabledyn/moordyn/MoorDyn2.h"
#include "cabledyn_core/base/message_sink.hpp"
#include "cabledyn_core/deck/deck.hpp"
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
  enum class Kind { kLine, kPoint, kWaves, kSeafloor, kBody };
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

/// A MoorDyn `Coupled` body (moordyn_coupled_layout.cpp): the host moves it with 6 entries of
/// x and xd (x y z, m, and MoorDyn's angles rx ry rz, rad, R = Rx(rx) Ry(ry) Rz(rz); xd: the velocity
/// and the angular velocity in global axes) and takes 6 loads (force, and moment about the
/// reference point). The model carries its points as Coupled points the face moves rigidly
/// (x = r + R p, v = v_r + w x R p), so their state is in the checkpoint record.
struct CoupledBody {
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  int id{0};
  int deck_line{0};
  Vector6d deck_pose{Vector6d::Zero()};  ///< X0 Y0 Z0 (m), r0 p0 y0 (rad)
  std::vector<int> points;               ///< model point indices it carries, POINTS order
  std::vector<Eigen::Vector3d> offsets;  ///< each point's body-frame offset p, m
  /// The host's committed state at the model time (before Init: the deck pose at rest): the
  /// pose, angles as integrated (x + xd t, not wrapped), and xd.
  Vector6d x{Vector6d::Zero()}, xd{Vector6d::Zero()};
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
  /// MoorDyn's coupled layout: the Coupled bodies (first, BODIES order), then the index of
  /// each Coupled/Vessel point, in POINTS order.
  std::vector<CoupledBody> coupled_bodies;
  std::vector<int> coupled_points;
  std::vector<ObjectHandle> lines, points, bodies;  // sized once at creation: their addresses are the handles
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
  unsigned coupled_dof() const noexcept {
    return 6u * static_cast<unsigned>(coupled_bodies.size()) + 3u * static_cast<unsigned>(coupled_points.size());
  }
  /// Where the Coupled/Vessel points start in x, xd and f.
  unsigned first_point_dof() const noexcept { return 6u * static_cast<unsigned>(coupled_bodies.size()); }
};

/// Creates a system from a deck path (InputError / DeckError on failure).
std::unique_ptr<System> create_system(const std::string& path);
/// Rebuilds the system's model from its spec (statics not solved), wiring the host fluid
/// field when there is one. The Coupled bodies' points become Coupled points at their deck
/// pose (host_driven_spec).
std::unique_ptr<model::Model> build_model(System& system);
/// The spec the model runs: system.spec with each Coupled body's points made Coupled points at
/// r0 + R0 p and the body itself left to the face. moordyn_coupled_layout.cpp.
model::ModelSpec host_driven_spec(const System& system);
/// Collects the deck's Coupled bodies and their points into system.coupled_bodies; refuses by
/// name what the face cannot carry (a bending cable restrained at a body point).
/// moordyn_coupled_layout.cpp.
void collect_coupled_bodies(System& system, const deck::Deck& deck);

/// The committed coupled state in MoorDyn's layout (x, xd of coupled_dof() entries).
void committed_coupled_state(const System& system, double* x, double* xd);
/// Sets the committed motion of the coupled points (the bodies' points included) from x and
/// xd (NULL: at rest), as MoorDyn_Init does, and the bodies' committed state.
void set_coupled_current(System& system, model::Model& model, const double* x, const double* xd);
/// Sets the step targets at tau (s) into a step of length interval from the start-of-step x,
/// xd (moved linearly) and the committed velocities previous_xd (coupled_dof() entries).
void set_coupled_targets(const System& system, model::Model& model, const double* x, const double* xd,
                         const double* previous_xd, double tau, double interval);
/// The loads f in MoorDyn's layout at the committed state: each body's force and moment about
/// its reference point, then each point's force.
void coupled_loads(System& system, double* f);
/// The force and moment of body b at the committed state (N, N m about its reference point).
CoupledBody::Vector6d body_loads(System& system, std::size_t b);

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
