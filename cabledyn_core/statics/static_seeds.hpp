// Seeds of the EI = 0 static solve. spec: "Static equilibrium" / "EI = 0 path", step 1:
// the analytic extensible catenary (grounded on the seabed plane through the anchor, or fully
// suspended), the catenary lowered by the static penetration (a soft seabed), the H -> 0
// limit with the excess on the seabed (folded down a slope that keeps falling past the
// fairlead, else slack), the other catenary variant, and a two-leg polyline of
// the line length. Seed nodes deeper below the seabed than their static penetration are
// lifted onto it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/line/tension_line.hpp"

namespace cabledyn::statics {

struct Seed {
  std::string name;   ///< e.g. "grounded catenary"
  Eigen::VectorXd q;  ///< node positions, 3 per node, ends on end_a and end_b
};

/// The seeds in the order the solve tries them. A seed that cannot be built (e.g. a
/// catenary with no admissible solution) is left out and its reason appended to notes.
std::vector<Seed> static_seeds(const line::TensionLine& line, const Eigen::Vector3d& end_a,
                               const Eigen::Vector3d& end_b, std::vector<std::string>& notes);

/// True if the anchor (End B) lies on the seabed within max(1 mm, 1e-5 |z_floor|).
bool anchor_on_seabed(const line::TensionLine& line, const Eigen::Vector3d& end_b);

}  // namespace cabledyn::statics
