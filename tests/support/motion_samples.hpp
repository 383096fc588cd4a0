// The motionFile rows of a deck as the model's prescribed-motion samples (position, velocity
// and acceleration of each row's point), as the standalone driver hands them to deck_to_spec.
#pragma once

#include <vector>

#include "cabledyn_core/deck/deck.hpp"
#include "cabledyn_core/deck/motion_file.hpp"
#include "cabledyn_core/model/model_spec.hpp"

namespace cabledyn::test {

inline std::vector<model::MotionSample> motion_samples(const deck::Deck& deck) {
  std::vector<model::MotionSample> samples;
  for (const deck::MotionRow& row : deck::read_motion_file(deck)) {
    model::MotionSample sample;
    sample.time = row.time;
    sample.point = row.point;
    sample.motion.position = {row.values[0], row.values[1], row.values[2]};
    sample.motion.velocity = {row.values[3], row.values[4], row.values[5]};
    sample.motion.acceleration = {row.values[6], row.values[7], row.values[8]};
    samples.push_back(sample);
  }
  return samples;
}

}  // namespace cabledyn::test
