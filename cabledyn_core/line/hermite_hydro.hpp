// Morison loads on one cubic-Hermite element, integrated over the deformed length at three
// Gauss points. spec: "Hydrodynamic loads" (drag, added mass and fluid inertia) and its Hermite
// paragraph of "Buoyancy and wetting": a Gauss point above the local surface carries no load;
// the consistent added mass int N^T m_a N ds is evaluated at the start of each step and held.
//
// The buoyancy lost by the part of a surface-piercing element above the surface is not a
// Morison load: line/hermite_waterline recovers it exactly over the dry intervals.
#pragma once

#include <array>

#include <Eigen/Core>

#include "cabledyn_core/env/fluid_field.hpp"
#include "cabledyn_core/line/hermite_element.hpp"
#include "cabledyn_core/load/morison.hpp"

namespace cabledyn::line {

/// Number of Gauss points of the distributed hydrodynamic loads.
inline constexpr int kHermiteHydroPoints = 3;

/// Positions of the element's hydrodynamic Gauss points (where the fluid is sampled).
std::array<Eigen::Vector3d, kHermiteHydroPoints> hermite_hydro_points(const Vec12& q, double unstretched_length);

struct HermiteHydroLoads {
  Vec12 force{Vec12::Zero()};       ///< external force: drag + fluid inertia (N, N m)
  Mat12 d_force_dq{Mat12::Zero()};  ///< its position derivative (fluid gradient omitted)
  Mat12 d_force_dv{Mat12::Zero()};  ///< its velocity derivative
};

/// Drag and fluid inertia at q, v with the fluid sampled at the three Gauss points.
HermiteHydroLoads evaluate_hermite_hydro(const load::HydroCoefficients& coefficients, double density,
                                         double unstretched_length, const Vec12& q, const Vec12& v,
                                         const std::array<env::FluidSample, kHermiteHydroPoints>& fluid);

/// The consistent added mass int N^T rho A [Ca_n (I - tt) + Ca_t tt] N ds over the deformed
/// length at the configuration q (submerged Gauss points only).
Mat12 hermite_added_mass(const load::HydroCoefficients& coefficients, double density,
                         double unstretched_length, const Vec12& q,
                         const std::array<env::FluidSample, kHermiteHydroPoints>& fluid);

}  // namespace cabledyn::line
