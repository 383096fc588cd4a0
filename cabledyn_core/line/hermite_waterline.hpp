// The buoyancy a cubic-Hermite element loses above the free surface. spec: "Buoyancy and
// wetting" (the Hermite paragraph: the waterline crossings of the cubic centreline height, the
// load rho g A int_dry N^T ds in closed form against the Hermite shapes, its tangent the exact
// rate at which the crossings move) and "Static equilibrium / Hermite path" (the circular-
// segment partial immersion of the section over the band |z| < D/2, shared by the statics and
// the dynamics).
//
// The element's self-weight is the submerged weight w = (rho_A - rho A) g everywhere; this is
// the correction that puts back rho g A D(h) per unstretched metre, h = z - eta the height of
// the centreline above the surface and D the dry fraction of the section: the step H(h) for a
// sharp waterline (band half-width 0), the circular segment for |h| < D/2. With
// z(xi) - eta(xi) a cubic in xi, the element splits at the roots of h = +-D/2 (the band edges;
// h = 0, the crossings, for the sharp law) into pieces that are dry, wet or in the band. Dry
// pieces are integrated exactly (a two-point Gauss rule on each piece integrates the cubic
// shapes exactly); wet pieces carry nothing; band pieces use a composite 48-point rule in a
// parameter phi with xi - xi_edge = (b - a)(1 - cos phi) at each band-edge end, which absorbs
// the (distance)^(3/2) contact of the circular segment there. The load derives from the potential
// rho g A L0 int G(h) dxi, G' = D, so its tangent rho g A L0 int D'(h) N N^T dxi is symmetric;
// for the sharp law it is the spec's rho g A L0 sum_c N(xi_c) N(xi_c)^T / |z'(xi_c)|.
#pragma once

#include <array>

#include <Eigen/Core>

#include "cabledyn_core/line/hermite_element.hpp"

namespace cabledyn::line {

/// A cubic in xi: c[0] + c[1] xi + c[2] xi^2 + c[3] xi^3.
struct UnitCubic {
  std::array<double, 4> c{0.0, 0.0, 0.0, 0.0};
  double value(double xi) const { return c[0] + xi * (c[1] + xi * (c[2] + xi * c[3])); }
  double slope(double xi) const { return c[1] + xi * (2.0 * c[2] + xi * 3.0 * c[3]); }
};

/// Real roots in [0, 1] of a cubic, increasing, at most three: the cubic is split at its
/// critical points into monotone pieces and a root bracketed by a sign change on a piece is
/// found by safeguarded Newton-bisection to round-off, so close (near-double) roots are
/// separated and a root at an end is reported when the value there is exactly zero. A double
/// root that does not change sign is reported only when the value at the extreme is exactly
/// zero; a cubic identically zero has no roots.
struct UnitRoots {
  std::array<double, 3> xi{0.0, 0.0, 0.0};
  int count{0};
};
UnitRoots cubic_roots_in_unit(const UnitCubic& cubic);

/// The height of the element centreline above its surface, z(xi) - eta(xi), eta the quadratic
/// through the surface elevations at the three hydrodynamic Gauss points (still water: zero).
UnitCubic hermite_height_above_surface(const Vec12& q, double unstretched_length,
                                       const std::array<double, 3>& surface_at_gauss_points);

/// The dry fraction D(h) of a circular section of radius r (band_half_width) whose centre is h
/// above the surface, its derivative and its integral G(h) = int_{-r}^h D: the circular segment
/// [acos(-u) + u sqrt(1 - u^2)] / pi, u = h / r, for |h| < r; 0 below, 1 above (G = h). For
/// r = 0 the step H(h) (derivative zero off h = 0, G = max(h, 0)).
struct DryFraction {
  double fraction{0.0};
  double slope{0.0};      ///< dD/dh, 1/m
  double integral{0.0};   ///< G(h), m
};
DryFraction dry_fraction(double height, double band_half_width);

/// The recovery of one element.
struct WaterlineRecovery {
  /// rho g A L0 int D(h) N dxi on the element's vertical DOFs [r1z, m1z, r2z, m2z]: the
  /// buoyancy lost above the surface, a downward load (N; N m on the tangent DOFs).
  Eigen::Vector4d load{Eigen::Vector4d::Zero()};
  /// d load / d [r1z, m1z, r2z, m2z] with the surface held (symmetric, positive semidefinite).
  Eigen::Matrix4d stiffness{Eigen::Matrix4d::Zero()};
  /// rho g A L0 int G(h) dxi, J: the potential whose gradient is load.
  double energy{0.0};
  /// L0 int D dxi: the dry length in unstretched metres (the band counted by its fraction).
  double dry_length{0.0};
  /// Crossings of the sharp waterline (h = 0) inside [0, 1]; with a band, of its edges.
  int crossings{0};
};

/// The recovery of one element whose centreline height above the surface is `height`.
/// buoyancy_per_length = rho g A (N/m); band_half_width = D/2 for the circular segment, 0 for
/// the sharp waterline of the spec's closed form. The sharp law's tangent counts a crossing at
/// an element end (a waterline through a node) with weight 1/2 in each of the two elements
/// sharing the node, so the assembled tangent is the one-sided rate from either side; a tangency
/// (z' = 0 at the crossing) contributes nothing (its rate is unbounded; the band law is smooth
/// there).
WaterlineRecovery hermite_waterline_recovery(const UnitCubic& height, double unstretched_length,
                                             double buoyancy_per_length, double band_half_width);

}  // namespace cabledyn::line
