// The free coordinates of a bending cable under its end conditions: which DOFs are prescribed
// (held end positions), and how a Rigid end's tangent is reduced to one free coordinate.
// spec: "End connections (Hermite lines)", "Linear algebra" (Rigid constraints in band).
//
// Every DOF of the line keeps its global meaning in the state vectors. The free coordinates
// are numbered node by node; a free DOF maps to one of them, a prescribed one to -1. At a Rigid
// end m = s d, with d the end's current reference direction: slot 6 i + 3 of that node maps to
// the free coordinate s (its residual is d . r_m, its increment moves m along d), slots
// 6 i + 4 and 6 i + 5 map to -1. The two eliminated coordinates are exact, so the constraint
// holds to round-off at every iterate; the band stays at 11. A rotational-spring end keeps its
// three tangent coordinates free and adds the spring's energy, force and stiffness.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/line/hermite_element.hpp"
#include "cabledyn_core/line/hermite_end_connection.hpp"
#include "cabledyn_core/math/band_matrix.hpp"

namespace cabledyn::line {

class HermiteDofMap {
 public:
  HermiteDofMap() = default;
  /// A plain map (no end connection): entry i is the free index of DOF i or -1.
  HermiteDofMap(const std::vector<int>& index);  // NOLINT: the plain map converts implicitly
  /// The map of a line of node_count nodes with the listed position ends held and the end
  /// tangents restrained as connections say (directions from connections, normalised).
  /// Throws InputError for a zero direction or a negative spring stiffness.
  HermiteDofMap(int node_count, bool hold_end_a, bool hold_end_b, const HermiteEndConnections& connections,
                std::string name = "line");

  std::span<const int> index() const noexcept { return index_; }
  int free_count() const noexcept { return free_; }
  int node_count() const noexcept { return static_cast<int>(index_.size()) / 6; }
  const HermiteEndConnection& connection(int end) const noexcept { return end_[end]; }
  bool has_rigid_end() const noexcept {
    return end_[0].kind == HermiteEndKind::kRigid || end_[1].kind == HermiteEndKind::kRigid;
  }
  bool is_rigid_tangent(int dof) const noexcept;
  /// The current reference direction of end 0 (A) or 1 (B); normalised. Throws InputError
  /// for a zero or non-finite direction.
  void set_direction(int end, const Eigen::Vector3d& direction);
  const Eigen::Vector3d& direction(int end) const noexcept { return end_[end].direction; }

  /// reduced[k] = the free coordinate k's component of a line vector (r at a free DOF; d . r_m
  /// at a Rigid end's s).
  void gather(const Eigen::VectorXd& full, Eigen::VectorXd& reduced) const;
  /// full += alpha * (the line vector of the free increments reduced).
  void add_scaled(const Eigen::VectorXd& reduced, double alpha, Eigen::VectorXd& full) const;
  /// The free coordinate's component of full at DOF i (i mapped, >= 0).
  double component(const Eigen::VectorXd& full, int dof) const;
  /// Puts every Rigid end's tangent on its ray: m <- |m| d (m kept at its magnitude).
  void project(Eigen::VectorXd& q) const;

  /// Adds a 12 x 12 element block (element e, DOFs 6e .. 6e + 11) through the map, reduced
  /// at a Rigid end (T^T B T with dm/ds = d).
  void add_element_block(math::BandMatrix& tangent, const Mat12& block, int element) const;
  /// Adds a 3 x 3 block on the position DOFs of node i.
  void add_position_block(math::BandMatrix& tangent, const Eigen::Matrix3d& block, int node) const;

  /// The rotational springs: energy; their force into residual and weight x stiffness into
  /// tangent (if not null).
  double spring_energy(const Eigen::VectorXd& q) const;
  void add_springs(const Eigen::VectorXd& q, double weight, Eigen::Ref<Eigen::VectorXd> residual,
                   math::BandMatrix* tangent) const;
  /// The moment the cable exerts on the object holding end 0 or 1 (N m, global axes):
  /// m x g_m, g_m = dU/dm for a spring, -r_m (the line's residual on the tangent without the
  /// constraint) for a Rigid end, zero for a pinned one.
  Eigen::Vector3d connection_moment(const Eigen::VectorXd& q, const Eigen::VectorXd& residual, int end) const;
  /// The same from the end tangent m and the residual on its three coordinates.
  Eigen::Vector3d connection_moment(const Eigen::Vector3d& m, const Eigen::Vector3d& tangent_residual, int end) const;

 private:
  int node_of(int end) const noexcept { return end == 0 ? 0 : node_count() - 1; }
  std::vector<int> index_;
  int free_{0};
  HermiteEndConnection end_[2];
  std::string name_{"line"};
};

}  // namespace cabledyn::line
