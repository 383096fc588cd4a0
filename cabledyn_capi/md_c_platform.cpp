#include "md_c_platform.hpp"

#include <cmath>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/euler_angles.hpp"

namespace cabledyn::capi::md_c {

NodeMotion node_motion_from_floats(const float* positions, const float* velocities, const float* accelerations,
                                   const char* function) {
  const float* const arrays[3] = {positions, velocities, accelerations};
  const char* const names[3] = {"positions", "velocities", "accelerations"};
  for (int k = 0; k < 3; ++k) {
    if (arrays[k] == nullptr) throw InputError(function, names[k], "is NULL but 6 values are required");
    for (int i = 0; i < 6; ++i)
      if (!std::isfinite(arrays[k][i]))
        throw InputError(function, std::string(names[k]) + "[" + std::to_string(i) + "]", "is not finite",
                         format_value(static_cast<double>(arrays[k][i])));
  }
  const auto vec = [](const float* data) {
    return Eigen::Vector3d(static_cast<double>(data[0]), static_cast<double>(data[1]), static_cast<double>(data[2]));
  };
  NodeMotion node;
  node.position = vec(positions);
  node.angles = vec(positions + 3);
  node.velocity = vec(velocities);
  node.angular_velocity = vec(velocities + 3);
  node.acceleration = vec(accelerations);
  node.angular_acceleration = vec(accelerations + 3);
  return node;
}

Eigen::Matrix3d platform_rotation(const Eigen::Vector3d& angles) {
  // The vessel convention is the same composition: roll about x, pitch about y, yaw about z.
  return math::vessel_rotation(math::VesselAngles{angles.x(), angles.y(), angles.z()});
}

dynamics::EndMotion carried_point_motion(const NodeMotion& node, const Eigen::Matrix3d& R_global_platform,
                                         const Eigen::Vector3d& offset) {
  const Eigen::Vector3d arm = R_global_platform * offset;
  const Eigen::Vector3d& w = node.angular_velocity;
  dynamics::EndMotion motion;
  motion.position = node.position + arm;
  motion.velocity = node.velocity + w.cross(arm);
  motion.acceleration = node.acceleration + node.angular_acceleration.cross(arm) + w.cross(w.cross(arm));
  return motion;
}

void add_point_load(NodeLoads& loads, const Eigen::Vector3d& node_position, const Eigen::Vector3d& point_position,
                    const Eigen::Vector3d& force) {
  loads.force += force;
  loads.moment += (point_position - node_position).cross(force);
}

}  // namespace cabledyn::capi::md_c
