// The EI = 0 two-node tension element. spec: "The EI = 0 tension element", "Linear
// elasticity", "Axial damping". DOF order of the 6-vector: [r_a (xyz), r_b (xyz)].
#pragma once

#include <Eigen/Core>

namespace cabledyn::line {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// Parameters of one element, fixed after meshing.
struct TensionElementParams {
  double unstretched_length{0.0};  ///< L0, m (> 0)
  double axial_stiffness{0.0};     ///< EA, N
  double axial_damping{0.0};       ///< BA, N s (resolved; >= 0)
  double mass_per_length{0.0};     ///< rho_A, kg per unstretched m
  /// dL0/dt, m/s: nonzero only on an element whose length is commanded (CONTROL, End A). The
  /// damping then acts on the true strain rate d(l/L0)/dt (docs/theory_ei0_line.md).
  double unstretched_length_rate{0.0};
};

/// How the elastic law treats compression (eps < 0): the stiffness factor r applied to EA.
/// 1 is the two-sided law (compression-capable statics), 0 tension-only (the dynamics and the
/// accepted static state), in between the softened compressed branch of the static stages.
struct CompressionLaw {
  double stiffness_factor{0.0};
  static constexpr CompressionLaw two_sided() { return {1.0}; }
  static constexpr CompressionLaw tension_only() { return {0.0}; }
};

/// Internal force and exact tangents at one state.
struct TensionElementForces {
  Vec6 internal_force{Vec6::Zero()};  ///< f_int = [-N t; +N t], N
  Mat6 stiffness{Mat6::Zero()};       ///< K_q = d f_int / d q (material + geometric + damping)
  Mat6 damping{Mat6::Zero()};         ///< K_v = d f_int / d v
  double elastic_tension{0.0};        ///< T = r EA eps (N), 0 for a slack tension-only element
  double damping_tension{0.0};        ///< T_d = BA/L0 (t.(v_b - v_a) - (l/L0) dL0/dt), N
  double strain{0.0};                 ///< eps = l/L0 - 1
  double length{0.0};                 ///< l, stretched chord length, m
  Eigen::Vector3d tangent{Eigen::Vector3d::UnitX()};  ///< t = (r_b - r_a)/l
  /// Reported (effective) tension: elastic plus damping share.
  double tension() const noexcept { return elastic_tension + damping_tension; }
};

/// Evaluates the element at positions q and velocities v (6-vectors, m and m/s).
/// Throws AdmissibilityError if the two nodes coincide (l below 1e-12 L0): the tangent is
/// undefined there.
TensionElementForces evaluate_tension_element(const TensionElementParams& params,
                                              CompressionLaw law, const Vec6& q,
                                              const Vec6& v);

/// Consistent mass rho_A L0 / 6 [2I I; I 2I].
Mat6 tension_element_mass(const TensionElementParams& params);

/// Elastic strain energy of the element under the given law (J), for energy checks and the
/// static energy line search: 1/2 EA L0 eps^2 (times r in compression).
double tension_element_energy(const TensionElementParams& params, CompressionLaw law,
                              const Vec6& q);

/// Resolves the line-type damping column: BA >= 0 is a damping in N s; BA < 0 is a target
/// damping ratio zeta = -BA of the element's axial mode, BA = zeta L0 sqrt(EA rho_A).
double resolve_axial_damping(double ba_input, double unstretched_length,
                             double axial_stiffness, double mass_per_length);

}  // namespace cabledyn::line
