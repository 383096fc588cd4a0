// Motion of the model's points set by a host (the C ABI) instead of read from a motionFile:
// the committed motion at the model's time t and the target motion at t + dt that the next
// advance() steps to. The library keeps no clock of its own for the host: the host gives the
// motion at the end of each step, and a successful step makes that target the committed motion.
#pragma once

#include <cstddef>
#include <vector>

#include "cabledyn_core/dynamics/tension_line_stepper.hpp"

namespace cabledyn::model {

class HostMotion {
 public:
  /// Inactive: the model reads its points from the spec (deck positions or the motionFile).
  HostMotion() = default;

  /// Starts host driving of point_count points, each committed and targeted at its position
  /// (zero velocity and acceleration) until the host sets it.
  void activate(const std::vector<Eigen::Vector3d>& positions);
  bool active() const noexcept { return active_; }
  std::size_t point_count() const noexcept { return current_.size(); }

  /// The motion of point index at the end of the next step (t + dt). Throws InputError naming
  /// the point for an index out of range or a non-finite value.
  void set_target(std::size_t index, const dynamics::EndMotion& motion);
  /// Replaces the committed motion of point index now (and its target), as an UpdateStates
  /// or a restore does.
  void set_current(std::size_t index, const dynamics::EndMotion& motion);

  const dynamics::EndMotion& current(std::size_t index) const { return current_.at(index); }
  const dynamics::EndMotion& target(std::size_t index) const { return target_.at(index); }

  /// The motion at time t of a model whose committed time is committed_time: the committed
  /// motion at (or before) it, the target after it.
  const dynamics::EndMotion& at(std::size_t index, double t, double committed_time) const {
    return t > committed_time ? target_[index] : current_[index];
  }

  /// A step succeeded: the targets become the committed motion.
  void commit() { current_ = target_; }
  /// A step failed: the targets are dropped (they become the committed motion again).
  void discard_targets() { target_ = current_; }

 private:
  void check(std::size_t index, const dynamics::EndMotion& motion) const;

  bool active_{false};
  std::vector<dynamics::EndMotion> current_, target_;
};

}  // namespace cabledyn::model
