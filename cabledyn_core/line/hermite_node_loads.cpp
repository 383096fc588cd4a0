#include "cabledyn_core/line/hermite_node_loads.hpp"

namespace cabledyn::line {

std::vector<Eigen::Vector3d> hermite_node_bending_force(const HermiteLine& line, const Eigen::VectorXd& q,
                                                        const Eigen::VectorXd& v) {
  std::vector<Eigen::Vector3d> force(static_cast<std::size_t>(line.node_count()), Eigen::Vector3d::Zero());
  for (int e = 0; e < line.element_count(); ++e) {
    const HermiteElementParams& params = line.elements()[e].params;
    HermiteElementParams without_bending = params;
    without_bending.bending_stiffness = 0.0;
    const Vec12 qe = line.element_dofs(q, e), ve = line.element_dofs(v, e);
    const Vec12 bending = evaluate_hermite_element(params, qe, ve).internal_force -
                          evaluate_hermite_element(without_bending, qe, ve).internal_force;
    // DOFs [r1, m1, r2, m2]: the position rows are 0..2 and 6..8.
    force[e] -= bending.segment<3>(0);
    force[e + 1] -= bending.segment<3>(6);
  }
  return force;
}

std::vector<Eigen::Matrix3d> hermite_node_translational_mass(const HermiteLine& line, const std::vector<Mat12>& masses) {
  std::vector<Eigen::Matrix3d> mass(static_cast<std::size_t>(line.node_count()), Eigen::Matrix3d::Zero());
  for (int e = 0; e < line.element_count(); ++e) {
    const Mat12& m = masses[static_cast<std::size_t>(e)];
    for (int node = 0; node < 2; ++node) {
      const int row = 6 * node;  // r1 at 0, r2 at 6
      mass[e + node] += m.block<3, 3>(row, 0) + m.block<3, 3>(row, 6);
    }
  }
  return mass;
}

}  // namespace cabledyn::line
