#include "cabledyn_core/model/host_motion.hpp"

#include <string>

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::model {

void HostMotion::activate(const std::vector<Eigen::Vector3d>& positions) {
  current_.assign(positions.size(), dynamics::EndMotion{});
  for (std::size_t k = 0; k < positions.size(); ++k) current_[k].position = positions[k];
  target_ = current_;
  active_ = true;
}

void HostMotion::check(std::size_t index, const dynamics::EndMotion& motion) const {
  if (index >= current_.size())
    throw InputError("host motion", "point index", "is out of range (" + std::to_string(current_.size()) +
                                                       " points)", std::to_string(index));
  const std::string name = "point index " + std::to_string(index);
  for (int k = 0; k < 3; ++k) {
    require_finite(motion.position[k], name, "position");
    require_finite(motion.velocity[k], name, "velocity");
    require_finite(motion.acceleration[k], name, "acceleration");
  }
}

void HostMotion::set_target(std::size_t index, const dynamics::EndMotion& motion) {
  check(index, motion);
  target_[index] = motion;
}

void HostMotion::set_current(std::size_t index, const dynamics::EndMotion& motion) {
  check(index, motion);
  current_[index] = motion;
  target_[index] = motion;
}

}  // namespace cabledyn::model
