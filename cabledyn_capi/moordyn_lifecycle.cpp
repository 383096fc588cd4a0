// The MoorDyn face's system calls (MoorDyn2.h): create, logging, coupled size, Init, Step,
// Close, and the time-step and scheme queries. Step keeps MoorDyn's meaning (the start-of-step
// x and xd moved linearly over the step) over the core's implicit step (docs/capi.md, "The
// MoorDyn face").
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/model/model_checkpoint.hpp"
#include "moordyn_system.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;

constexpr const char* kSchemeName = "generalised-alpha";

// MoorDyn's default deck when the host passes NULL.
constexpr const char* kDefaultDeck = "Mooring/lines.txt";

void require_finite_values(const double* data, unsigned count, const char* function, const char* name) {
  for (unsigned k = 0; k < count; ++k)
    if (!std::isfinite(data[k]))
      throw InputError(function, std::string(name) + "[" + std::to_string(k) + "]", "is not finite",
                       cabledyn::format_value(data[k]));
}

}  // namespace

// Statics with the coupled points at x, dynamics started with them moving at xd. Atomic: the
// system changes only when everything succeeded.
int cabledyn::moordyn_face::initialize_system(System& system, const double* x, const double* xd, const char* function,
                                              bool no_ic) {
  const unsigned n = system.coupled_dof();
  if (n > 0) face::require_pointer(x, function, "x");
  if (n > 0 && x) require_finite_values(x, n, function, "x");
  if (n > 0 && xd) require_finite_values(xd, n, function, "xd");
  const bool previous_no_ic = system.no_ic;
  system.no_ic = no_ic;
  std::unique_ptr<cabledyn::model::Model> model =
      system.initialized() || no_ic != previous_no_ic ? face::build_model(system) : std::move(system.pending);
  try {
    std::vector<Eigen::Vector3d> positions;
    for (const auto& point : model->spec().points) positions.push_back(point.position);
    model->host_motion().activate(positions);
    face::set_coupled_current(system, *model, x, xd);
    model->set_commit_unconverged(true);
    model->solve_statics();
    model->start_dynamics();
  } catch (...) {
    system.no_ic = previous_no_ic;
    if (!system.initialized()) system.pending = face::build_model(system);  // keep a usable model
    throw;
  }
  system.session = cabledyn::capi::make_session(std::move(model));
  for (std::size_t b = 0; b < system.coupled_bodies.size(); ++b)
    for (int c = 0; c < 6; ++c) {
      system.coupled_bodies[b].x[c] = x[6 * b + c];
      system.coupled_bodies[b].xd[c] = xd ? xd[6 * b + c] : 0.0;
    }
  system.logger.write(MOORDYN_MSG_LEVEL, std::string(function) + ": static equilibrium solved, dynamics started");
  return MOORDYN_SUCCESS;
}

namespace {

int step(System& system, const double* x, const double* xd, double* f, double* t, double* dt) {
  const char* const function = "MoorDyn_Step";
  face::require_pointer(t, function, "t");
  face::require_pointer(dt, function, "dt");
  face::require_initialized(system, function);
  const unsigned n = system.coupled_dof();
  if (n > 0) face::require_pointer(f, function, "f");
  if (!std::isfinite(*dt)) throw InputError(function, "dt", "is not finite", cabledyn::format_value(*dt));
  if (*dt <= 0.0) {
    face::coupled_loads(system, f);
    return MOORDYN_SUCCESS;
  }
  if (n > 0) {
    face::require_pointer(x, function, "x");
    face::require_pointer(xd, function, "xd");
    require_finite_values(x, n, function, "x");
    require_finite_values(xd, n, function, "xd");
  }
  cabledyn::model::Model& model = *system.session->model;
  const double interval = *dt;
  // Steps no longer than dt_max, equal; the last ends exactly at dt.
  const int count = std::max(1, static_cast<int>(std::ceil(interval / system.dt_max - 1e-9)));
  // The coupled velocities of the previous call are the committed ones (Init set them to its
  // xd, each Step to its own): the change of xd over the call gives the acceleration.
  std::vector<double> previous_x(n), previous_xd(n);
  face::committed_coupled_state(system, previous_x.data(), previous_xd.data());
  const std::vector<std::uint8_t> before = cabledyn::model::save_state(model);
  try {
    double elapsed = 0.0;
    for (int s = 1; s <= count; ++s) {
      const double tau = s == count ? interval : interval * s / count;
      face::set_coupled_targets(system, model, x, xd, previous_xd.data(), tau, interval);
      model.advance(tau - elapsed);
      elapsed = tau;
      if (!model.last_step_converged())
        system.logger.write(MOORDYN_WRN_LEVEL, std::string(function) + ": t = " +
                                                   cabledyn::format_value(model.time()) +
                                                   " s: the step did not converge; its best iterate was kept");
    }
    // The bodies end the call where MoorDyn's do: x + xd dt, moving at xd.
    for (std::size_t b = 0; b < system.coupled_bodies.size(); ++b)
      for (int c = 0; c < 6; ++c) {
        system.coupled_bodies[b].x[c] = x[6 * b + c] + xd[6 * b + c] * interval;
        system.coupled_bodies[b].xd[c] = xd[6 * b + c];
      }
    face::coupled_loads(system, f);
  } catch (...) {
    model.host_motion().discard_targets();
    cabledyn::model::restore_state(model, before);
    for (std::size_t b = 0; b < system.coupled_bodies.size(); ++b)
      for (int c = 0; c < 6; ++c) {
        system.coupled_bodies[b].x[c] = previous_x[6 * b + c];
        system.coupled_bodies[b].xd[c] = previous_xd[6 * b + c];
      }
    throw;
  }
  face::republish_external_nodes(system);
  *t = model.time();
  return MOORDYN_SUCCESS;
}

}  // namespace

extern "C" {

MoorDyn MoorDyn_Create(const char* infilename) {
  const char* const function = "MoorDyn_Create";
  try {
    const std::string path = infilename ? infilename : kDefaultDeck;
    if (!std::ifstream(path)) {
      face::log_error(nullptr, function, "cannot open the deck \"" + path + "\" (MOORDYN_INVALID_INPUT_FILE)");
      return nullptr;
    }
    std::unique_ptr<System> system = face::create_system(path);
    face::register_system(system.get());
    return reinterpret_cast<MoorDyn>(system.release());
  } catch (...) {
    face::code_from_current_exception(nullptr, function);
    return nullptr;
  }
}

int MoorDyn_NCoupledDOF(MoorDyn system, unsigned int* n) {
  return face::system_entry(system, "MoorDyn_NCoupledDOF", [&](System& s) {
    face::require_pointer(n, "MoorDyn_NCoupledDOF", "n");
    *n = s.coupled_dof();
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_SetVerbosity(MoorDyn system, int verbosity) {
  return face::system_entry(system, "MoorDyn_SetVerbosity", [&](System& s) {
    s.logger.verbosity = verbosity;
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_SetLogFile(MoorDyn system, const char* log_path) {
  const char* const function = "MoorDyn_SetLogFile";
  return face::system_entry(system, function, [&](System& s) {
    if (s.logger.file.is_open()) s.logger.file.close();
    if (log_path == nullptr || *log_path == '\0') return MOORDYN_SUCCESS;
    s.logger.file.open(log_path, std::ios::out | std::ios::trunc);
    if (!s.logger.file)
      return face::refuse(&s, function, std::string("cannot open the log file \"") + log_path + "\"",
                          MOORDYN_INVALID_OUTPUT_FILE);
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_SetLogLevel(MoorDyn system, int verbosity) {
  return face::system_entry(system, "MoorDyn_SetLogLevel", [&](System& s) {
    s.logger.log_level = verbosity;
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_Log(MoorDyn system, int level, const char* msg) {
  return face::system_entry(system, "MoorDyn_Log", [&](System& s) {
    face::require_pointer(msg, "MoorDyn_Log", "msg");
    s.logger.write(level, msg);
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_Init(MoorDyn system, const double* x, const double* xd) {
  return face::system_entry(system, "MoorDyn_Init", [&](System& s) { return face::initialize_system(s, x, xd, "MoorDyn_Init", false); });
}

int MoorDyn_Init_NoIC(MoorDyn system, const double* x, const double* xd) {
  return face::system_entry(system, "MoorDyn_Init_NoIC",
                            [&](System& s) { return face::initialize_system(s, x, xd, "MoorDyn_Init_NoIC", true); });
}

int MoorDyn_Step(MoorDyn system, const double* x, const double* xd, double* f, double* t, double* dt) {
  return face::system_entry(system, "MoorDyn_Step", [&](System& s) { return step(s, x, xd, f, t, dt); });
}

int MoorDyn_Close(MoorDyn system) {
  System* s = face::unregister_system(system);
  if (s == nullptr) return face::refuse(nullptr, "MoorDyn_Close", "NULL or closed MoorDyn system handle", MOORDYN_INVALID_VALUE);
  delete s;
  return MOORDYN_SUCCESS;
}

int MoorDyn_GetDt(MoorDyn system, double* dt) {
  return face::system_entry(system, "MoorDyn_GetDt", [&](System& s) {
    face::require_pointer(dt, "MoorDyn_GetDt", "dt");
    *dt = s.dt_max;
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_SetDt(MoorDyn system, double dt) {
  return face::system_entry(system, "MoorDyn_SetDt", [&](System& s) {
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw InputError("MoorDyn_SetDt", "dt", "must be finite and > 0", cabledyn::format_value(dt));
    s.dt_max = dt;
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_GetCFL(MoorDyn system, double* cfl) {
  return face::system_entry(system, "MoorDyn_GetCFL", [&](System& s) {
    face::require_pointer(cfl, "MoorDyn_GetCFL", "cfl");
    *cfl = s.cfl;
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_SetCFL(MoorDyn system, double cfl) {
  return face::system_entry(system, "MoorDyn_SetCFL", [&](System& s) {
    if (!(cfl > 0.0) || !std::isfinite(cfl))
      throw InputError("MoorDyn_SetCFL", "cfl", "must be finite and > 0", cabledyn::format_value(cfl));
    s.cfl = cfl;  // stored and answered: the implicit step has no CFL limit
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_GetTimeScheme(MoorDyn system, char* name, size_t* name_len) {
  return face::system_entry(system, "MoorDyn_GetTimeScheme", [&](System&) {
    const std::size_t size = std::strlen(kSchemeName) + 1;
    if (name_len) *name_len = size;
    if (name) std::memcpy(name, kSchemeName, size);
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_SetTimeScheme(MoorDyn system, const char* name) {
  const char* const function = "MoorDyn_SetTimeScheme";
  return face::system_entry(system, function, [&](System& s) {
    face::require_pointer(name, function, "name");
    const std::string wanted(name);
    if (wanted == kSchemeName || wanted == "generalized-alpha") return MOORDYN_SUCCESS;
    return face::refuse(&s, function,
                        "only CableDyn's implicit \"" + std::string(kSchemeName) +
                            "\" scheme is built; MoorDyn's scheme \"" + wanted + "\" is not",
                        MOORDYN_INVALID_VALUE);
  });
}

}  // extern "C"
