#include "cabledyn_core/line/hermite_element_extrema.hpp"

namespace cabledyn::line {

std::vector<HermiteElementExtrema> hermite_element_extrema(const HermiteLine& line,
                                                           const Eigen::VectorXd& q) {
  std::vector<HermiteElementExtrema> out;
  out.reserve(line.elements().size());
  const std::vector<double>& arc = line.node_arc_length();
  for (int e = 0; e < line.element_count(); ++e) {
    const HermiteElementParams& params = line.elements()[e].params;
    const Vec12 dofs = line.element_dofs(q, e);
    HermiteElementExtrema row;
    row.arc_start = arc[e];
    row.arc_end = arc[e + 1];
    row.peak_curvature = hermite_peak_curvature(dofs, params.unstretched_length);
    row.bend_moment_at_peak = params.bending_stiffness * row.peak_curvature.value;
    const AxialForceRange axial = hermite_axial_force_range(dofs, params.unstretched_length, params.axial_stiffness);
    row.minimum_axial = axial.minimum;
    row.maximum_axial = axial.maximum;
    out.push_back(row);
  }
  return out;
}

}  // namespace cabledyn::line
