// The MoorDyn face's sea calls: the fluid and seabed queries (Waves.h, Seafloor.h) and the
// external wave kinematics (host-sampled fluid at the line nodes, held over each step, through
// env::HostFluidField: issue 5's host-sampled fields).
#include <cmath>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/env/dispersion.hpp"
#include "moordyn_system.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::ObjectHandle;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;
using Kind = ObjectHandle::Kind;

// Publishes the nodes' current positions, MoorDyn's order (lines in deck order, node 0 at
// AttachA).
void publish_nodes(System& s) {
  const auto& lines = s.model().lines();
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const int nodes = lines[l].line->node_count();
    for (int i = 0; i < nodes; ++i) {
      const int core = s.line_swapped[l] ? nodes - 1 - i : i;
      s.external->publish_point(s.external_first[l] + static_cast<std::size_t>(i),
                                lines[l].state->q.segment<3>(3 * core));
    }
  }
}

int external_init(System& s, unsigned* n) {
  const char* const function = "MoorDyn_ExternalWaveKinInit";
  face::require_pointer(n, function, "n");
  if (s.initialized() && s.model().time() > 0.0)
    return face::refuse(&s, function, "must be called before the first MoorDyn_Step (the lines' fluid is fixed once "
                                      "the dynamics have advanced)",
                        MOORDYN_INVALID_VALUE);
  if (!s.external) {
    auto field = std::make_shared<cabledyn::env::HostFluidField>();
    std::vector<std::size_t> first;
    for (const auto& line : s.model().lines())
      first.push_back(field->reserve_points(static_cast<std::size_t>(line.line->node_count())));
    s.external = field;
    s.external_first = first;
    if (s.initialized()) {
      // Re-initialise at the current coupled state with the lines reading the host field.
      std::vector<double> x(s.coupled_dof()), xd(s.coupled_dof());
      face::committed_coupled_state(s, x.data(), xd.data());
      try {
        face::initialize_system(s, x.data(), xd.data(), function, s.no_ic);
      } catch (...) {
        s.external.reset();
        s.external_first.clear();
        throw;
      }
    } else {
      s.pending = face::build_model(s);
    }
  }
  publish_nodes(s);
  *n = static_cast<unsigned>(s.external->point_count());
  return MOORDYN_SUCCESS;
}

}  // namespace

namespace cabledyn::moordyn_face {
// Called by the Step (moordyn_lifecycle.cpp) after each committed call.
void republish_external_nodes(System& s) {
  if (s.external) publish_nodes(s);
}
}  // namespace cabledyn::moordyn_face

extern "C" {

MoorDynWaves MoorDyn_GetWaves(MoorDyn system) {
  System* s = face::find_system(system);
  if (s == nullptr) face::log_error(nullptr, "MoorDyn_GetWaves", "NULL or closed MoorDyn system handle");
  return s ? reinterpret_cast<MoorDynWaves>(&s->waves) : nullptr;
}

MoorDynSeafloor MoorDyn_GetSeafloor(MoorDyn system) {
  System* s = face::find_system(system);
  if (s == nullptr) face::log_error(nullptr, "MoorDyn_GetSeafloor", "NULL or closed MoorDyn system handle");
  return s ? reinterpret_cast<MoorDynSeafloor>(&s->seafloor) : nullptr;
}

int MoorDyn_GetWavesKin(MoorDynWaves waves, double x, double y, double z, double U[3], double Ud[3], double* zeta,
                        double* PDyn, MoorDynSeafloor seafloor) {
  (void)seafloor;  // the system's own seabed bounds its fluid
  const char* const function = "MoorDyn_GetWavesKin";
  return face::object_entry(waves, Kind::kWaves, function, [&](System& s, int) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw InputError(function, "(x, y, z)", "is not finite");
    const cabledyn::model::Model& model = s.model();
    const cabledyn::env::FluidField* fluid = model.dynamic_fluid();
    const cabledyn::env::FluidSample sample =
        fluid ? fluid->sample(Eigen::Vector3d(x, y, z), model.time()) : cabledyn::env::FluidSample{};
    for (int c = 0; c < 3; ++c) {
      if (U) U[c] = sample.velocity[c];
      if (Ud) Ud[c] = sample.acceleration[c];
    }
    if (zeta) *zeta = sample.surface_z;
    if (PDyn) *PDyn = model.spec().environment.water_density * sample.dynamic_pressure;
    return MOORDYN_SUCCESS;
  });
}

double WaveNumber(double Omega, double g, double h) {
  if (!(Omega > 0.0) || !(g > 0.0) || !(h > 0.0) || !std::isfinite(Omega) || !std::isfinite(g) || !std::isfinite(h))
    return 0.0;
  try {
    return cabledyn::env::solve_wavenumber(Omega, h, g);
  } catch (...) {
    return 0.0;
  }
}

int MoorDyn_GetDepthAt(MoorDynSeafloor seafloor, double x, double y, double* depth) {
  const char* const function = "MoorDyn_GetDepthAt";
  return face::object_entry(seafloor, Kind::kSeafloor, function, [&](System& s, int) {
    face::require_pointer(depth, function, "depth");
    const auto& environment = s.spec.environment;
    if (!environment.has_seabed()) throw InputError(function, "seabed", "is absent: the deck gives no WtrDpth or bathymetry");
    *depth = -environment.floor_at(x, y).z;
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_GetAverageDepth(MoorDynSeafloor seafloor, double* avgDepth) {
  const char* const function = "MoorDyn_GetAverageDepth";
  return face::object_entry(seafloor, Kind::kSeafloor, function, [&](System& s, int) {
    face::require_pointer(avgDepth, function, "avgDepth");
    const auto& environment = s.spec.environment;
    if (!environment.has_seabed()) throw InputError(function, "seabed", "is absent: the deck gives no WtrDpth or bathymetry");
    if (!environment.has_bathymetry()) {
      *avgDepth = *environment.water_depth;
      return MOORDYN_SUCCESS;
    }
    const auto& grid = *environment.bathymetry;
    double sum = 0.0;
    for (std::size_t j = 0; j < grid.y().size(); ++j)
      for (std::size_t i = 0; i < grid.x().size(); ++i) sum -= grid.node_z(static_cast<int>(i), static_cast<int>(j));
    *avgDepth = sum / static_cast<double>(grid.x().size() * grid.y().size());
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_GetMinDepth(MoorDynSeafloor seafloor, double* minDepth) {
  const char* const function = "MoorDyn_GetMinDepth";
  return face::object_entry(seafloor, Kind::kSeafloor, function, [&](System& s, int) {
    face::require_pointer(minDepth, function, "minDepth");
    const auto& environment = s.spec.environment;
    if (!environment.has_seabed()) throw InputError(function, "seabed", "is absent: the deck gives no WtrDpth or bathymetry");
    *minDepth = environment.has_bathymetry() ? -environment.bathymetry->highest_z() : *environment.water_depth;
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_ExternalWaveKinInit(MoorDyn system, unsigned int* n) {
  return face::system_entry(system, "MoorDyn_ExternalWaveKinInit", [&](System& s) { return external_init(s, n); });
}

int MoorDyn_ExternalWaveKinGetN(MoorDyn system, unsigned int* n) {
  return face::system_entry(system, "MoorDyn_ExternalWaveKinGetN", [&](System& s) {
    face::require_pointer(n, "MoorDyn_ExternalWaveKinGetN", "n");
    *n = s.external ? static_cast<unsigned>(s.external->point_count()) : 0u;
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_ExternalWaveKinGetCoordinates(MoorDyn system, double* r) {
  const char* const function = "MoorDyn_ExternalWaveKinGetCoordinates";
  return face::system_entry(system, function, [&](System& s) {
    if (!s.external)
      return face::refuse(&s, function, "no external wave kinematics: call MoorDyn_ExternalWaveKinInit first",
                          MOORDYN_INVALID_VALUE);
    face::require_pointer(r, function, "r");
    publish_nodes(s);
    const auto points = s.external->points();
    for (std::size_t i = 0; i < points.size(); ++i)
      for (int c = 0; c < 3; ++c) r[3 * i + c] = points[i][c];
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_ExternalWaveKinSet(MoorDyn system, const double* U, const double* Ud, double t) {
  const char* const function = "MoorDyn_ExternalWaveKinSet";
  return face::system_entry(system, function, [&](System& s) {
    if (!s.external)
      return face::refuse(&s, function, "no external wave kinematics: call MoorDyn_ExternalWaveKinInit first",
                          MOORDYN_INVALID_VALUE);
    face::require_pointer(U, function, "U");
    face::require_pointer(Ud, function, "Ud");
    if (!std::isfinite(t)) throw InputError(function, "t", "is not finite", cabledyn::format_value(t));
    // Validate everything first, so a bad value leaves the held samples untouched.
    const std::size_t n = s.external->point_count();
    for (std::size_t k = 0; k < 3 * n; ++k)
      if (!std::isfinite(U[k]) || !std::isfinite(Ud[k]))
        throw InputError(function, (std::isfinite(U[k]) ? "Ud[" : "U[") + std::to_string(k) + "]", "is not finite");
    for (std::size_t i = 0; i < n; ++i) {
      cabledyn::env::FluidSample sample;
      sample.velocity = Eigen::Vector3d(U[3 * i], U[3 * i + 1], U[3 * i + 2]);
      sample.acceleration = Eigen::Vector3d(Ud[3 * i], Ud[3 * i + 1], Ud[3 * i + 2]);
      s.external->set_sample(i, sample);
    }
    s.external->hold(t);
    // Samples set before the first step are part of the initial condition: the initial
    // accelerations are re-solved in the fluid they describe.
    if (s.initialized() && s.model().time() == 0.0) s.model().start_dynamics();
    return MOORDYN_SUCCESS;
  });
}

}  // extern "C"
