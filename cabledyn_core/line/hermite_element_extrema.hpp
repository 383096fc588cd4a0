// The extrema of the continuous fields inside every element of a bending cable: the peak
// curvature with the bending moment there, and the least and greatest axial resultant, each
// located by the spec's sampling-and-bisection search over the whole cubic field, so a peak
// between nodes or quadrature points is not missed. The rows of <root>.elements.out
// (docs/outputs.md); spec "The cubic-Hermite bending element" (curvature and axial-resultant
// recovery).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/line/hermite_line.hpp"

namespace cabledyn::line {

struct HermiteElementExtrema {
  double arc_start{0.0}, arc_end{0.0};  ///< unstretched arc length from End A to its ends, m
  ElementExtreme peak_curvature;        ///< 1/m, at xi on [0, 1] (0: the End-A side)
  double bend_moment_at_peak{0.0};      ///< N m, EI x the peak curvature
  ElementExtreme minimum_axial, maximum_axial;  ///< N, EA (|r'| - 1)
};

/// One entry per element of the line at the state q (6 per node), End A first.
/// @throws AdmissibilityError if a tangent vanishes inside an element (no curvature there).
std::vector<HermiteElementExtrema> hermite_element_extrema(const HermiteLine& line,
                                                           const Eigen::VectorXd& q);

}  // namespace cabledyn::line
