// A free point (a Point3 buoy, clump weight or connector): three translational DOFs carrying
// its weight and buoyancy and, below the surface, lumped Morison loads. spec: "Attached
// objects and line ends" (Free points), "Rigid-body time integration" (points keep the lines'
// generalised-alpha parameters). The lines attached to it are not seen here: the line-system
// solves (model/line_system_*.cpp) add their end reactions.
#pragma once

#include <string>

#include <Eigen/Core>

#include "cabledyn_core/env/fluid_field.hpp"

namespace cabledyn::object {

/// Properties of a free point as the deck gives them.
struct PointParams {
  double mass{0.0};          ///< kg, >= 0 (0: a massless connector)
  double volume{0.0};        ///< m^3, displaced, >= 0
  double drag_area{0.0};     ///< CdA, m^2, >= 0
  double added_mass_coefficient{0.0};  ///< Ca, >= 0
};

/// Throws InputError naming the point for a negative or non-finite property.
void validate(const PointParams& params, const std::string& name);

/// Water density and gravity the point loads need.
struct PointFluid {
  double water_density{1025.0};  ///< kg/m^3
  double gravity{9.80665};       ///< m/s^2
};

/// The external load on a point at one state (everything but its own inertia).
struct PointLoad {
  /// (rho V - m) g e_z + 1/2 rho CdA |u_r| u_r + rho V (1 + Ca) du/dt (the last two only
  /// below the surface), N.
  Eigen::Vector3d force{Eigen::Vector3d::Zero()};
  /// d force / d velocity of the point (drag), N s/m.
  Eigen::Matrix3d d_force_dv{Eigen::Matrix3d::Zero()};
  /// Added mass rho V Ca below the surface (isotropic), kg.
  double added_mass{0.0};
};

/// Net weight (m - rho V) g (N, + down): the point's static load scale.
double net_weight(const PointParams& params, const PointFluid& fluid);

/// The load at position x with velocity v in the fluid sample taken at x. A point is below
/// the surface when x_z < sample.surface_z.
PointLoad evaluate_point_load(const PointParams& params, const PointFluid& fluid,
                              const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                              const env::FluidSample& sample);

/// The load at position x with velocity v when a host samples the fluid at the point (the C
/// ABI's CableDyn_UpdatePointFluidFields, the original's documented point hydrodynamics):
/// weight and buoyancy (m - rho_w V) g as evaluate_point_load with the deck's rho_w, plus, when
/// wetted (x_z <= sample.surface_z, the host's waterline), 1/2 rho CdA |u - v| (u - v) +
/// rho V (1 + Ca) du/dt with rho = host_density and u, du/dt the host's velocity and
/// acceleration; added mass rho V Ca. host_density > 0 (the caller falls back to
/// evaluate_point_load with the deck's fluid at 0).
PointLoad evaluate_host_point_load(const PointParams& params, const PointFluid& fluid,
                                   const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                   const env::FluidSample& sample, double host_density);

}  // namespace cabledyn::object
