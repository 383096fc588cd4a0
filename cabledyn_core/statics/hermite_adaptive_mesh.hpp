// adaptive_mesh True (docs/options.md, docs/theory_hermite_cable.md "adaptive_mesh"): the
// diagnosis of a static state whose mesh is fragile, i.e. resolved only barely, and so the
// elements the static solve splits before it accepts the state. spec "Static equilibrium /
// Hermite path" ("with adaptive_mesh, exhausting the refinement cap while the curvature or
// contact topology remains under-resolved is reported"); the original's options page: refinement
// "when the static curvature diagnosis or mesh-scale contact chatter is fragile. Multiple
// adequately sampled grounded runs are allowed".
//
// Two symptoms, with thresholds of ours (the original does not publish its own):
//  * curvature: an element turning by more than kFragileTurn (L0 kappa, the sampled peak
//    curvature times the unstretched length), a third of the step-4 fold limit of 0.7 at
//    which a state is rejected;
//  * contact chatter: a run of fewer than kResolvedContactRun nodes on the seabed between
//    nodes off it, or off it between nodes on it (a touchdown that flickers at the mesh
//    scale). Grounded runs of kResolvedContactRun nodes or more are adequately sampled,
//    however many there are.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/line/hermite_line.hpp"

namespace cabledyn::statics {

inline constexpr double kFragileTurn = 0.7 / 3.0;
inline constexpr int kResolvedContactRun = 3;

struct MeshFragility {
  std::vector<int> elements;     ///< to split, 0-based line numbering, sorted, unique
  int turning_elements{0};       ///< elements turning by more than kFragileTurn
  double largest_turn{0.0};      ///< max L0 kappa over the elements
  int contact_islands{0};        ///< contact runs (on or off the seabed) shorter than kResolvedContactRun
  bool fragile() const noexcept { return !elements.empty(); }
};

/// The fragility of the static state q (6 per node) on `line`. A node is on the seabed when it
/// lies below the floor under it (the penalty contact is then active). The elements of an
/// island are those with a node in it (so the island's neighbours on both sides are split).
/// @throws AdmissibilityError if a tangent vanishes inside an element (no curvature there).
MeshFragility diagnose_mesh_fragility(const line::HermiteLine& line, const Eigen::VectorXd& q);

/// Every element of each section that holds a fragile element: what one adaptive pass splits
/// in two. Refining whole sections keeps each section's elements equal; splitting the fragile
/// elements alone leaves element-length jumps inside a section that spoil the peak curvature
/// (measured on the Gulf of Mexico lazy wave: docs/theory_hermite_cable.md "adaptive_mesh").
std::vector<int> elements_of_fragile_sections(const line::HermiteLine& line, const MeshFragility& fragility);

}  // namespace cabledyn::statics
