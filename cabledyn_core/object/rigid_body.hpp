// A free Rigid6 body: its parameters, the loads it carries at one pose and velocity, its 6 x 6
// mass matrix about the reference point, and the SO(3) update of its orientation.
// spec: "Attached objects and line ends" (the Rigid6 bullet): a diagonal inertia about the
// centre of gravity; the mass matrix about the reference point with the CG offset c; weight at
// the CG; buoyancy rho g phi V at the centre of buoyancy (here the reference point) with the
// equivalent-sphere wetted fraction phi (bodyWetting moordyn: phi = 1; a body with C33/C44/C55
// keeps phi = 1); the heading-free restoring -C33 dz, -C44 tau_1 h_1 - C55 tau_2 h_2 about the
// deck pose; lumped Morison drag, fluid inertia and the isotropic added mass rho phi V Ca at
// the reference point, each scaled by phi; seabed contact over 1 m^2; EXTERNAL LOADS
// F - Blin v - Bquad |v| v (docs/bodies_vessels.md "Free Rigid6 bodies"). The lines are not
// seen here: the model adds their end forces with lever moments.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/env/environment.hpp"
#include "cabledyn_core/env/fluid_field.hpp"
#include "cabledyn_core/object/rigid_motion.hpp"

namespace cabledyn::object {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// One EXTERNAL LOADS row on a body: F - Blin v - Bquad |v| v at the reference point, per
/// axis, in global axes (CSys G) or in body axes (CSys L: force and velocity both body axes).
struct ExternalLoadParams {
  bool body_axes{false};
  Eigen::Vector3d force{Eigen::Vector3d::Zero()};              ///< N
  Eigen::Vector3d linear_damping{Eigen::Vector3d::Zero()};     ///< N s/m
  Eigen::Vector3d quadratic_damping{Eigen::Vector3d::Zero()};  ///< N s^2/m^2
};

/// A free body as the deck gives it.
struct RigidBodyParams {
  double mass{0.0};                                           ///< kg, > 0
  Eigen::Vector3d inertia{Eigen::Vector3d::Zero()};           ///< Ixx Iyy Izz about the CG, body axes, kg m^2, > 0
  Eigen::Vector3d center_of_gravity{Eigen::Vector3d::Zero()}; ///< c, body frame, from the reference point, m
  double volume{0.0};                                         ///< V, m^3, >= 0
  double c33{0.0};                                            ///< N/m
  double c44{0.0}, c55{0.0};                                  ///< N m/rad
  double drag_area{0.0};                                      ///< CdA, m^2, >= 0
  double added_mass_coefficient{0.0};                         ///< Ca, >= 0
  bool sphere_wetting{true};                                  ///< bodyWetting sphere (false: moordyn, phi = 1)
  bool fluid_inertia{true};                                   ///< bodyHydro morison (false: moordyn)
  std::vector<ExternalLoadParams> external;                   ///< EXTERNAL LOADS rows (they add)
  /// The deck pose: the reference of the hydrostatic restoring (z0 and the vertical axis).
  Eigen::Vector3d reference_position{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d reference_rotation{Eigen::Matrix3d::Identity()};

  bool has_restoring() const noexcept { return c33 != 0.0 || c44 != 0.0 || c55 != 0.0; }
};

/// Throws InputError naming the body for a non-positive mass or inertia, a negative or
/// non-finite volume, CdA, Ca, C33/C44/C55 or damping, or a non-finite offset.
void validate(const RigidBodyParams& params, const std::string& name);

/// The equivalent-sphere wetted fraction of a volume V whose centre lies at z_b under the
/// free surface eta: r_e = (3V / 4 pi)^(1/3), h = min(2 r_e, max(0, eta - z_b + r_e)),
/// phi = h^2 (3 r_e - h) / (4 r_e^3). V = 0 gives 1 below the surface and 0 above.
double sphere_wetted_fraction(double volume, double z_b, double eta);

/// The pose and velocity a load evaluation needs (global frame).
struct BodyPose {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};
  Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};
  Eigen::Vector3d omega{Eigen::Vector3d::Zero()};
};

/// The loads on a body at one pose (everything but its inertia and the lines), about the
/// reference point, global axes.
struct BodyLoads {
  Vector6 load{Vector6::Zero()};  ///< force (N), moment about the reference point (N m)
  /// d load / d [v; omega] (the drag, seabed damping and external damping), N s/m.
  Matrix6 d_load_dv{Matrix6::Zero()};
  double wetted_fraction{1.0};  ///< phi
  double added_mass{0.0};       ///< rho phi V Ca (isotropic, translational), kg
};

/// The body's loads at `pose` with the fluid sampled at the reference point (`sample`; the
/// statics pass the steady current, whose acceleration is zero) and the seabed of
/// `environment` (contact at the reference point over 1 m^2: kBot penetration, cBot rate).
BodyLoads evaluate_body_loads(const RigidBodyParams& params, const env::Environment& environment,
                              const BodyPose& pose, const env::FluidSample& sample);

/// The 6 x 6 structural mass matrix about the reference point in global axes, with the CG
/// offset c = R c_body: [[m I, -m [c]x], [m [c]x, R I_cg R^T - m [c]x^2]].
Matrix6 body_mass_matrix(const RigidBodyParams& params, const Eigen::Matrix3d& rotation);

/// The velocity terms of Newton-Euler about the reference point, on the right-hand side:
/// force -m omega x (omega x c), moment -omega x (I_cg omega) - m c x (omega x (omega x c)).
Vector6 body_velocity_terms(const RigidBodyParams& params, const Eigen::Matrix3d& rotation,
                            const Eigen::Vector3d& omega);

/// The orientation after the rotation vector dtheta applied in global axes:
/// R_next = exp([dtheta]x) R.
Eigen::Matrix3d rotate(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& dtheta);

}  // namespace cabledyn::object
