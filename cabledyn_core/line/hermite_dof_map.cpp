#include "cabledyn_core/line/hermite_dof_map.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::line {

HermiteDofMap::HermiteDofMap(const std::vector<int>& index) : index_(index) {
  for (int entry : index_) free_ = std::max(free_, entry + 1);
}

HermiteDofMap::HermiteDofMap(int node_count, bool hold_end_a, bool hold_end_b,
                             const HermiteEndConnections& connections, std::string name)
    : name_(std::move(name)) {
  if (node_count < 2) throw InputError(name_, "node count", "must be at least 2", std::to_string(node_count));
  end_[0] = connections.a;
  end_[1] = connections.b;
  for (int end = 0; end < 2; ++end) {
    if (end_[end].kind == HermiteEndKind::kSpring && !(end_[end].stiffness >= 0.0 && std::isfinite(end_[end].stiffness)))
      throw InputError(name_, end == 0 ? "End A connection stiffness" : "End B connection stiffness",
                       "must be finite and >= 0", format_value(end_[end].stiffness));
    if (end_[end].restrained()) set_direction(end, end_[end].direction);
  }
  std::vector<char> prescribed(6 * node_count, 0);
  const int last = 6 * (node_count - 1);
  for (int k = 0; k < 3; ++k) {
    if (hold_end_a) prescribed[k] = 1;
    if (hold_end_b) prescribed[last + k] = 1;
  }
  if (end_[0].kind == HermiteEndKind::kRigid) prescribed[4] = prescribed[5] = 1;
  if (end_[1].kind == HermiteEndKind::kRigid) prescribed[last + 4] = prescribed[last + 5] = 1;
  index_.assign(6 * node_count, -1);
  for (int i = 0; i < 6 * node_count; ++i)
    if (!prescribed[i]) index_[i] = free_++;
}

bool HermiteDofMap::is_rigid_tangent(int dof) const noexcept {
  const int node = dof / 6;
  if (dof % 6 < 3) return false;
  if (node == 0 && end_[0].kind == HermiteEndKind::kRigid) return true;
  return node == node_count() - 1 && end_[1].kind == HermiteEndKind::kRigid;
}

void HermiteDofMap::set_direction(int end, const Eigen::Vector3d& direction) {
  const double length = direction.norm();
  if (!(length > 0.0) || !std::isfinite(length))
    throw InputError(name_, end == 0 ? "End A connection direction" : "End B connection direction",
                     "must be a non-zero finite vector", format_value(length));
  end_[end].direction = direction / length;
}

void HermiteDofMap::gather(const Eigen::VectorXd& full, Eigen::VectorXd& reduced) const {
  const int n = static_cast<int>(index_.size());
  for (int i = 0; i < n; ++i)
    if (index_[i] >= 0) reduced[index_[i]] = full[i];
  for (int end = 0; end < 2; ++end) {
    if (end_[end].kind != HermiteEndKind::kRigid) continue;
    const int slot = 6 * node_of(end) + 3;
    reduced[index_[slot]] = end_[end].direction.dot(full.segment<3>(slot));
  }
}

void HermiteDofMap::add_scaled(const Eigen::VectorXd& reduced, double alpha, Eigen::VectorXd& full) const {
  const int n = static_cast<int>(index_.size());
  for (int i = 0; i < n; ++i)
    if (index_[i] >= 0 && !is_rigid_tangent(i)) full[i] += alpha * reduced[index_[i]];
  for (int end = 0; end < 2; ++end) {
    if (end_[end].kind != HermiteEndKind::kRigid) continue;
    const int slot = 6 * node_of(end) + 3;
    full.segment<3>(slot) += (alpha * reduced[index_[slot]]) * end_[end].direction;
  }
}

double HermiteDofMap::component(const Eigen::VectorXd& full, int dof) const {
  if (is_rigid_tangent(dof)) return end_[dof / 6 == 0 ? 0 : 1].direction.dot(full.segment<3>(dof - dof % 6 + 3));
  return full[dof];
}

void HermiteDofMap::project(Eigen::VectorXd& q) const {
  for (int end = 0; end < 2; ++end) {
    if (end_[end].kind != HermiteEndKind::kRigid) continue;
    const int slot = 6 * node_of(end) + 3;
    q.segment<3>(slot) = q.segment<3>(slot).norm() * end_[end].direction;
  }
}

void HermiteDofMap::add_element_block(math::BandMatrix& tangent, const Mat12& block, int element) const {
  std::array<int, 12> dofs{};
  for (int k = 0; k < 12; ++k) dofs[k] = index_[6 * element + k];
  const bool rigid_first = element == 0 && end_[0].kind == HermiteEndKind::kRigid;
  const bool rigid_last = element + 2 == node_count() && end_[1].kind == HermiteEndKind::kRigid;
  if (!rigid_first && !rigid_last) {
    tangent.add_block(block, dofs);
    return;
  }
  // T^T B T with T the identity except the Rigid tangent's columns [d 0 0] (dm/ds = d).
  Mat12 reduced = block;
  auto reduce = [&](int offset, const Eigen::Vector3d& d) {
    const Eigen::Matrix<double, 12, 1> column = reduced.middleCols<3>(offset) * d;
    reduced.middleCols<3>(offset).setZero();
    reduced.col(offset) = column;
    const Eigen::Matrix<double, 1, 12> row = d.transpose() * reduced.middleRows<3>(offset);
    reduced.middleRows<3>(offset).setZero();
    reduced.row(offset) = row;
  };
  if (rigid_first) reduce(3, end_[0].direction);
  if (rigid_last) reduce(9, end_[1].direction);
  tangent.add_block(reduced, dofs);
}

void HermiteDofMap::add_position_block(math::BandMatrix& tangent, const Eigen::Matrix3d& block, int node) const {
  const std::array<int, 3> dofs{index_[6 * node], index_[6 * node + 1], index_[6 * node + 2]};
  tangent.add_block(block, dofs);
}

double HermiteDofMap::spring_energy(const Eigen::VectorXd& q) const {
  double energy = 0.0;
  for (int end = 0; end < 2; ++end) {
    if (end_[end].kind != HermiteEndKind::kSpring) continue;
    energy += evaluate_rotational_spring(end_[end].stiffness, q.segment<3>(6 * node_of(end) + 3),
                                         end_[end].direction, name_.c_str())
                  .energy;
  }
  return energy;
}

void HermiteDofMap::add_springs(const Eigen::VectorXd& q, double weight, Eigen::Ref<Eigen::VectorXd> residual,
                                math::BandMatrix* tangent) const {
  for (int end = 0; end < 2; ++end) {
    if (end_[end].kind != HermiteEndKind::kSpring) continue;
    const int slot = 6 * node_of(end) + 3;
    const RotationalSpring spring =
        evaluate_rotational_spring(end_[end].stiffness, q.segment<3>(slot), end_[end].direction, name_.c_str());
    residual.segment<3>(slot) += spring.gradient;
    if (tangent) {
      const std::array<int, 3> dofs{index_[slot], index_[slot + 1], index_[slot + 2]};
      const Eigen::Matrix3d block = weight * spring.hessian;
      tangent->add_block(block, dofs);
    }
  }
}

Eigen::Vector3d HermiteDofMap::connection_moment(const Eigen::VectorXd& q, const Eigen::VectorXd& residual,
                                                 int end) const {
  const int slot = 6 * node_of(end) + 3;
  return connection_moment(Eigen::Vector3d(q.segment<3>(slot)), Eigen::Vector3d(residual.segment<3>(slot)), end);
}

Eigen::Vector3d HermiteDofMap::connection_moment(const Eigen::Vector3d& m, const Eigen::Vector3d& tangent_residual,
                                                 int end) const {
  switch (end_[end].kind) {
    case HermiteEndKind::kSpring:
      return m.cross(evaluate_rotational_spring(end_[end].stiffness, m, end_[end].direction, name_.c_str()).gradient);
    case HermiteEndKind::kRigid:
      return -m.cross(tangent_residual);
    case HermiteEndKind::kPinned:
      break;
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace cabledyn::line
