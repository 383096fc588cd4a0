// The C++ core driven as the C ABI host drives it, without the ABI: the independent path the
// ABI's loads are compared with (the deck through deck_to_spec, a Model with host-set motion,
// loads as the end reactions of each line summed at its two points).
#pragma once

#include <string>
#include <vector>

#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "capi_fixture.hpp"

namespace cabledyn::capi_test {

class CoreReference {
 public:
  explicit CoreReference(const std::string& deck_path)
      : model_(model::deck_to_spec(deck::read_deck(deck_path))) {
    std::vector<Eigen::Vector3d> positions;
    for (const auto& point : model_.spec().points) positions.push_back(point.position);
    model_.host_motion().activate(positions);
    model_.set_commit_unconverged(true);
    model_.solve_statics();
    model_.start_dynamics();
  }

  /// One step to t + dt with the Vessel points surged by x(t + dt); returns the loads of every
  /// point (3 per point, POINTS order: here every point is attached, so the ABI's layout).
  std::vector<double> step(double t_next, double dt) {
    const Surge s = oc3_surge(t_next);
    for (std::size_t k = 0; k < model_.spec().points.size(); ++k) {
      const model::PointSpec& point = model_.spec().points[k];
      dynamics::EndMotion motion;
      motion.position = point.position;
      if (point.kind != model::PointKind::kFixed) {
        motion.position.x() += s.x;
        motion.velocity.x() = s.v;
        motion.acceleration.x() = s.a;
      }
      model_.host_motion().set_target(k, motion);
    }
    model_.advance(dt);
    std::vector<double> loads(3 * model_.spec().points.size(), 0.0);
    for (int k = 0; k < static_cast<int>(model_.lines().size()); ++k) {
      const auto reaction = model_.stepper(k).end_reactions(model_.committed_state(k), model_.time());
      const model::LineSpec& line = model_.spec().lines[k];
      const int ends[2] = {model_.point_index(line.end_a_point), model_.point_index(line.end_b_point)};
      for (int end = 0; end < 2; ++end)
        for (int c = 0; c < 3; ++c) loads[3 * ends[end] + c] += reaction[3 * end + c];
    }
    return loads;
  }

  model::Model& model() { return model_; }

 private:
  model::Model model_;
};

}  // namespace cabledyn::capi_test
