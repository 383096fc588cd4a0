#include "cabledyn_core/statics/hermite_adaptive_mesh.hpp"

#include <algorithm>

namespace cabledyn::statics {

MeshFragility diagnose_mesh_fragility(const line::HermiteLine& line, const Eigen::VectorXd& q) {
  MeshFragility out;
  for (int e = 0; e < line.element_count(); ++e) {
    const double L0 = line.elements()[e].params.unstretched_length;
    const double turn = L0 * line::hermite_peak_curvature(line.element_dofs(q, e), L0).value;
    out.largest_turn = std::max(out.largest_turn, turn);
    if (turn > kFragileTurn) {
      ++out.turning_elements;
      out.elements.push_back(e);
    }
  }
  const env::Environment& environment = line.environment();
  if (environment.has_seabed()) {
    const int n = line.node_count();
    std::vector<bool> on_seabed(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d x = q.segment<3>(6 * i);
      on_seabed[static_cast<std::size_t>(i)] = x.z() < environment.floor_at(x.x(), x.y()).z;
    }
    // Runs of equal contact state; a run touching either end of the line is bounded by the
    // support, not by the other state, so only interior runs can flicker.
    for (int start = 0; start < n;) {
      int end = start;
      while (end + 1 < n && on_seabed[static_cast<std::size_t>(end + 1)] == on_seabed[static_cast<std::size_t>(start)])
        ++end;
      const bool interior = start > 0 && end < n - 1;
      if (interior && end - start + 1 < kResolvedContactRun) {
        ++out.contact_islands;
        for (int e = std::max(0, start - 1); e <= std::min(line.element_count() - 1, end); ++e) out.elements.push_back(e);
      }
      start = end + 1;
    }
  }
  std::sort(out.elements.begin(), out.elements.end());
  out.elements.erase(std::unique(out.elements.begin(), out.elements.end()), out.elements.end());
  return out;
}

std::vector<int> elements_of_fragile_sections(const line::HermiteLine& line, const MeshFragility& fragility) {
  std::vector<bool> section_fragile(line.sections().size(), false);
  for (int e : fragility.elements) section_fragile[static_cast<std::size_t>(line.elements()[e].section)] = true;
  std::vector<int> out;
  for (int e = 0; e < line.element_count(); ++e)
    if (section_fragile[static_cast<std::size_t>(line.elements()[e].section)]) out.push_back(e);
  return out;
}

}  // namespace cabledyn::statics
