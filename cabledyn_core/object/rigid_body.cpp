#include "cabledyn_core/object/rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/rotation.hpp"

namespace cabledyn::object {

void validate(const RigidBodyParams& p, const std::string& name) {
  require_positive(p.mass, name, "Mass");
  for (int k = 0; k < 3; ++k) {
    require_positive(p.inertia[k], name, k == 0 ? "Ixx" : (k == 1 ? "Iyy" : "Izz"));
    require_finite(p.center_of_gravity[k], name, "CG offset");
  }
  require_non_negative(p.volume, name, "Vol");
  require_non_negative(p.drag_area, name, "CdA");
  require_non_negative(p.added_mass_coefficient, name, "Ca");
  require_finite(p.c33, name, "C33");
  require_finite(p.c44, name, "C44");
  require_finite(p.c55, name, "C55");
  for (const ExternalLoadParams& e : p.external)
    for (int k = 0; k < 3; ++k) {
      require_finite(e.force[k], name, "EXTERNAL LOADS Fext");
      require_non_negative(e.linear_damping[k], name, "EXTERNAL LOADS Blin");
      require_non_negative(e.quadratic_damping[k], name, "EXTERNAL LOADS Bquad");
    }
}

double sphere_wetted_fraction(double volume, double z_b, double eta) {
  if (!(volume > 0.0)) return z_b < eta ? 1.0 : 0.0;
  const double r = std::cbrt(3.0 * volume / (4.0 * std::numbers::pi));
  const double h = std::min(2.0 * r, std::max(0.0, eta - z_b + r));
  return h * h * (3.0 * r - h) / (4.0 * r * r * r);
}

namespace {

// The tilt rotation vector tau of the body axis that was vertical at the deck pose, and the
// horizontal directions h1 (of the body x axis) and h2 = e_z x h1: the restoring moment
// -C44 tau.h1 h1 - C55 tau.h2 h2 does not depend on the heading.
Eigen::Vector3d restoring_moment(const RigidBodyParams& p, const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up = rotation * (p.reference_rotation.transpose() * ez);
  const Eigen::Vector3d axis = ez.cross(up);
  const double s = axis.norm(), c = ez.dot(up);
  const Eigen::Vector3d tau = s > 0.0 ? Eigen::Vector3d(axis * (std::atan2(s, c) / s)) : Eigen::Vector3d::Zero();
  Eigen::Vector3d h1 = rotation * Eigen::Vector3d::UnitX();
  h1.z() = 0.0;
  // A body x axis turned vertical has no horizontal direction: take the y axis's normal.
  if (h1.norm() < 1e-12) h1 = (rotation * Eigen::Vector3d::UnitY()).cross(ez);
  h1.normalize();
  const Eigen::Vector3d h2 = ez.cross(h1);
  return -p.c44 * tau.dot(h1) * h1 - p.c55 * tau.dot(h2) * h2;
}

}  // namespace

BodyLoads evaluate_body_loads(const RigidBodyParams& p, const env::Environment& environment, const BodyPose& pose,
                              const env::FluidSample& sample) {
  BodyLoads out;
  const double rho = environment.water_density, g = environment.gravity;
  const Eigen::Vector3d cg_arm = pose.rotation * p.center_of_gravity;
  // Weight at the CG.
  const Eigen::Vector3d weight(0.0, 0.0, -p.mass * g);
  out.load.head<3>() += weight;
  out.load.tail<3>() += cg_arm.cross(weight);
  // Wetted fraction: a hull with waterplane restoring, or MoorDyn's rule, is fully wet.
  const double phi = (p.has_restoring() || !p.sphere_wetting)
                         ? 1.0
                         : sphere_wetted_fraction(p.volume, pose.position.z(), sample.surface_z);
  out.wetted_fraction = phi;
  // Buoyancy at the centre of buoyancy (the reference point).
  out.load.z() += rho * g * phi * p.volume;
  // Hydrostatic restoring about the deck pose.
  out.load.z() -= p.c33 * (pose.position.z() - p.reference_position.z());
  if (p.c44 != 0.0 || p.c55 != 0.0) out.load.tail<3>() += restoring_moment(p, pose.rotation);
  // Morison drag on the relative velocity, fluid inertia and added mass, scaled by phi.
  if (phi > 0.0) {
    const Eigen::Vector3d relative = sample.velocity - pose.velocity;
    const double speed = relative.norm();
    const double k = 0.5 * rho * phi * p.drag_area;
    out.load.head<3>() += k * speed * relative;
    if (speed > 0.0)
      out.d_load_dv.topLeftCorner<3, 3>() -=
          k * (speed * Eigen::Matrix3d::Identity() + relative * relative.transpose() / speed);
    if (p.fluid_inertia) out.load.head<3>() += rho * phi * p.volume * (1.0 + p.added_mass_coefficient) * sample.acceleration;
    out.added_mass = rho * phi * p.volume * p.added_mass_coefficient;
  }
  // Seabed contact at the reference point over a 1 m^2 reference area (one-sided).
  if (environment.has_seabed()) {
    const double floor_z = environment.floor_at(pose.position.x(), pose.position.y()).z;
    const double penetration = floor_z - pose.position.z();
    if (penetration > 0.0) {
      out.load.z() += environment.seabed_stiffness * penetration - environment.seabed_damping * pose.velocity.z();
      out.d_load_dv(2, 2) -= environment.seabed_damping;
    }
  }
  // EXTERNAL LOADS rows, each F - Blin v - Bquad |v| v per axis of its frame.
  for (const ExternalLoadParams& e : p.external) {
    const Eigen::Matrix3d frame = e.body_axes ? pose.rotation : Eigen::Matrix3d::Identity();
    const Eigen::Vector3d v = frame.transpose() * pose.velocity;
    const Eigen::Vector3d f = e.force - e.linear_damping.cwiseProduct(v) -
                              e.quadratic_damping.cwiseProduct(v.cwiseAbs()).cwiseProduct(v);
    const Eigen::Vector3d rate = -(e.linear_damping + 2.0 * e.quadratic_damping.cwiseProduct(v.cwiseAbs()));
    out.load.head<3>() += frame * f;
    out.d_load_dv.topLeftCorner<3, 3>() += frame * rate.asDiagonal() * frame.transpose();
  }
  return out;
}

Matrix6 body_mass_matrix(const RigidBodyParams& p, const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d c = rotation * p.center_of_gravity;
  const Eigen::Matrix3d C = math::hat(c);
  Matrix6 m = Matrix6::Zero();
  m.topLeftCorner<3, 3>() = p.mass * Eigen::Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -p.mass * C;
  m.bottomLeftCorner<3, 3>() = p.mass * C;
  m.bottomRightCorner<3, 3>() = rotation * p.inertia.asDiagonal() * rotation.transpose() - p.mass * C * C;
  return m;
}

Vector6 body_velocity_terms(const RigidBodyParams& p, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& omega) {
  const Eigen::Vector3d c = rotation * p.center_of_gravity;
  const Eigen::Matrix3d inertia_cg = rotation * p.inertia.asDiagonal() * rotation.transpose();
  const Eigen::Vector3d centripetal = omega.cross(omega.cross(c));
  Vector6 out;
  out.head<3>() = -p.mass * centripetal;
  out.tail<3>() = -omega.cross(inertia_cg * omega) - p.mass * c.cross(centripetal);
  return out;
}

Eigen::Matrix3d rotate(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& dtheta) {
  return math::so3_exp(dtheta) * rotation;
}

}  // namespace cabledyn::object
