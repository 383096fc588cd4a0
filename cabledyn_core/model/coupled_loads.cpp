// The loads returned to prescribed objects with their analytic derivatives (spec "Tension and
// coupled loads"). Each line gives its end reactions with d/dq, d/dv, d/da condensed onto its
// two ends (TensionLineStepper::end_loads_with_derivatives). For an object carrying points k
// at arms a_k = x_k - r, a small motion (dr, dtheta) moves point j by dr - hat(a_j) dtheta (and
// likewise the rates: v_j = r' + omega x a_j, acc_j = r'' + alpha x a_j + ...), so with f_k the
// load on point k and K_kj its derivative with respect to point j,
//   dF/d(r, theta) = sum_kj K_kj [I, -hat(a_j)],
//   dM/d(r, theta) = sum_kj hat(a_k) K_kj [I, -hat(a_j)] + [0, sum_k hat(f_k) hat(a_k)] (d_dq only:
//   the arm turning under a fixed force).
#include <algorithm>
#include <string>

#include <Eigen/Geometry>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/rotation.hpp"
#include "cabledyn_core/model/model_runtime.hpp"

namespace cabledyn::model {

CoupledLoad Model::coupled_load_of(const std::vector<int>& points, const Eigen::Vector3d& reference,
                                   bool with_rotation) {
  CoupledLoad out;
  const auto member = [&](int index) { return std::find(points.begin(), points.end(), index) != points.end(); };
  // Maps a point's motion to the object's (translation, rotation): [I, -hat(a)].
  const auto carry_map = [&](int index) {
    Eigen::Matrix<double, 3, 6> map = Eigen::Matrix<double, 3, 6>::Zero();
    map.leftCols<3>().setIdentity();
    if (with_rotation) map.rightCols<3>() = -math::hat(point_results_[index].motion.position - reference);
    return map;
  };
  // Maps a point's force to the object's (force, moment): [I; hat(a)].
  const auto load_map = [&](int index) {
    Eigen::Matrix<double, 6, 3> map = Eigen::Matrix<double, 6, 3>::Zero();
    map.topRows<3>().setIdentity();
    if (with_rotation) map.bottomRows<3>() = math::hat(point_results_[index].motion.position - reference);
    return map;
  };
  for (auto& runtime : lines_) {
    const int ends[2] = {runtime->point_a, runtime->point_b};
    if (!member(ends[0]) && !member(ends[1])) continue;
    const dynamics::EndLoads loads = runtime->stepper->end_loads_with_derivatives(runtime->committed, time_);
    for (int r = 0; r < 2; ++r) {
      if (!member(ends[r])) continue;
      const Eigen::Matrix<double, 6, 3> to_load = load_map(ends[r]);
      const Eigen::Vector3d force = loads.force.segment<3>(3 * r);
      out.load += to_load * force;
      if (with_rotation) {
        const Eigen::Vector3d arm = point_results_[ends[r]].motion.position - reference;
        out.d_dq.bottomRightCorner<3, 3>() += math::hat(force) * math::hat(arm);
      }
      for (int c = 0; c < 2; ++c) {
        if (!member(ends[c])) continue;  // the line's other end on another object: held here
        const Eigen::Matrix<double, 3, 6> from_motion = carry_map(ends[c]);
        out.d_dq += to_load * loads.d_dq.block<3, 3>(3 * r, 3 * c) * from_motion;
        out.d_dv += to_load * loads.d_dv.block<3, 3>(3 * r, 3 * c) * from_motion;
        out.d_da += to_load * loads.d_da.block<3, 3>(3 * r, 3 * c) * from_motion;
      }
    }
  }
  return out;
}

CoupledLoad Model::point_coupled_load(int point_id) {
  const int index = point_index(point_id);
  if (index < 0) throw InputError("point " + std::to_string(point_id), "coupled load", "no such point");
  if (free_of_point_[index] >= 0)
    throw InputError("point " + std::to_string(point_id), "coupled load", "is a free point, not a prescribed one");
  return coupled_load_of({index}, point_results_[index].motion.position, false);
}

CoupledLoad Model::body_coupled_load(int body_id) {
  for (std::size_t b = 0; b < body_results_.size(); ++b) {
    if (body_results_[b].id != body_id) continue;
    std::vector<int> points;
    for (std::size_t k = 0; k < body_of_point_.size(); ++k)
      if (body_of_point_[k] == static_cast<int>(b)) points.push_back(static_cast<int>(k));
    return coupled_load_of(points, body_results_[b].motion.position, true);
  }
  throw InputError("body " + std::to_string(body_id), "coupled load", "no such body");
}

}  // namespace cabledyn::model
