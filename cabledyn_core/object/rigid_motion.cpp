#include "cabledyn_core/object/rigid_motion.hpp"

#include <Eigen/Geometry>

namespace cabledyn::object {

CarriedPoint carry(const RigidMotion& m, const Eigen::Vector3d& offset) {
  const Eigen::Vector3d arm = m.rotation * offset;
  const Eigen::Vector3d spin = m.omega.cross(arm);
  CarriedPoint out;
  out.position = m.position + arm;
  out.velocity = m.velocity + spin;
  out.acceleration = m.acceleration + m.alpha.cross(arm) + m.omega.cross(spin);
  return out;
}

HeldPose::HeldPose(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
  motion_.position = position;
  motion_.rotation = rotation;
}

RigidMotion HeldPose::at(double) const { return motion_; }

BodyLoad resultant_about(const Eigen::Vector3d& reference, std::span<const Eigen::Vector3d> positions,
                         std::span<const Eigen::Vector3d> forces) {
  BodyLoad load;
  for (std::size_t k = 0; k < positions.size() && k < forces.size(); ++k) {
    load.force += forces[k];
    load.moment += (positions[k] - reference).cross(forces[k]);
  }
  return load;
}

}  // namespace cabledyn::object
