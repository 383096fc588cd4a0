// The cubic-Hermite bending element (EI > 0). spec: "The cubic-Hermite bending element",
// "Linear elasticity" (the two-sided axial law of the Hermite path), "Axial damping" (the
// Hermite form), the consistent self-weight of "Static equilibrium / Hermite path".
//
// Each node carries [r, m] with m = r' (the material tangent, |m| = 1 + eps); an element has 12
// DOFs in the order [r1 (xyz), m1 (xyz), r2 (xyz), m2 (xyz)] and no rotation variables. The
// centreline r(xi) = H1 r1 + H2 m1 + H3 r2 + H4 m2 on xi in [0, 1], s = L0 xi, so
// a = r' = r_xi / L0 and b = r'' = r_xixi / L0^2.
#pragma once

#include <Eigen/Core>

namespace cabledyn::line {

using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

/// Parameters of one Hermite element, fixed after meshing.
struct HermiteElementParams {
  double unstretched_length{0.0};  ///< L0, m (> 0)
  double axial_stiffness{0.0};     ///< EA, N
  double bending_stiffness{0.0};   ///< EI, N m^2 (>= 0)
  double axial_damping{0.0};       ///< BA, N s (resolved; >= 0)
  double mass_per_length{0.0};     ///< rho_A, kg per unstretched m
  int axial_quadrature_order{4};   ///< Gauss-Legendre points of the axial energy, 1..6
  int bending_quadrature_order{4}; ///< Gauss-Legendre points of the bending energy, 1..6
};

/// The four Hermite shape functions and their first two derivatives in xi at one xi. The
/// tangent shapes H2, H4 carry the factor L0.
struct HermiteShapes {
  double h[4];    ///< H1..H4
  double d1[4];   ///< dH/dxi
  double d2[4];   ///< d2H/dxi2
};
HermiteShapes hermite_shapes(double xi, double unstretched_length);

/// sum_i weights[i] x_i over the four 3-vector blocks of an element vector [r1, m1, r2, m2]: the
/// centreline (weights h), its xi-derivatives (d1, d2), or the same of a velocity vector.
Eigen::Vector3d hermite_combine(const double (&weights)[4], const Vec12& x);

/// Centreline quantities at one xi of an element state q.
struct HermitePoint {
  Eigen::Vector3d position;  ///< r(xi)
  Eigen::Vector3d a;         ///< r' = dr/ds (s the unstretched arc length)
  Eigen::Vector3d b;         ///< r'' = d2r/ds2
  double strain() const { return a.norm() - 1.0; }
  /// kappa^2 = |a x b|^2 / |a|^6 (1/m^2).
  double curvature_squared() const;
};
HermitePoint hermite_point(const Vec12& q, double xi, double unstretched_length);

/// Internal force and exact tangents of the element at one state.
struct HermiteElementForces {
  Vec12 internal_force{Vec12::Zero()};  ///< f_int = dU/dq plus the damping force, N and N m
  Mat12 stiffness{Mat12::Zero()};       ///< K_q = d f_int / d q (symmetric without damping)
  Mat12 damping{Mat12::Zero()};         ///< K_v = d f_int / d v
  double energy{0.0};                   ///< U_e, axial + bending strain energy, J
  double axial_energy{0.0};             ///< its axial part, J
  double bending_energy{0.0};           ///< its bending part, J
};

/// Energy, internal force and tangents at positions q and velocities v. The axial law is
/// two-sided (1/2 EA eps^2 for both signs). Throws AdmissibilityError naming the element if
/// |r'| vanishes at a quadrature point (the curvature is undefined there).
HermiteElementForces evaluate_hermite_element(const HermiteElementParams& params, const Vec12& q,
                                              const Vec12& v);

/// Strain energy only (J): the energy line search of the static minimisation.
double hermite_element_energy(const HermiteElementParams& params, const Vec12& q);

/// Consistent mass rho_A int N^T N ds on the Hermite shapes (four-point rule, exact for the
/// degree-6 integrand), block-diagonal per Cartesian component.
Mat12 hermite_element_mass(const HermiteElementParams& params);

/// Consistent nodal load of a uniform force per unstretched length f (N/m) over the element:
/// [L0/2 f, L0^2/12 f, L0/2 f, -L0^2/12 f] (the self-weight is f = -w e_z).
Vec12 hermite_uniform_load(double unstretched_length, const Eigen::Vector3d& force_per_length);

/// The extreme of a quantity inside one element, located by the spec's sampling-and-bisection
/// search (16 equal intervals, each bisected 5 to 12 times).
struct ElementExtreme {
  double xi{0.0};     ///< where, on [0, 1]
  double value{0.0};  ///< the value there
};

/// Peak curvature kappa (1/m) of the element: the search continues bisecting an interval while
/// the curvature at its midpoint departs from linear variation by more than 5 % of the local
/// maximum. The reported bending moment is EI times this value.
ElementExtreme hermite_peak_curvature(const Vec12& q, double unstretched_length);

/// The axial resultant N = EA (|r'| - 1) of largest magnitude inside the element (signed), with
/// the 2 % criterion relative to the largest local magnitude (at least 1 N).
ElementExtreme hermite_extreme_axial_force(const Vec12& q, double unstretched_length,
                                           double axial_stiffness);

/// The least and the greatest axial resultant EA (|r'| - 1) inside the element (signed; the
/// .elements.out columns), each by the same search in its own order with the 2 % criterion.
struct AxialForceRange {
  ElementExtreme minimum, maximum;
};
AxialForceRange hermite_axial_force_range(const Vec12& q, double unstretched_length,
                                          double axial_stiffness);

}  // namespace cabledyn::line
