// <root>.elements.out: the extrema of the continuous fields inside every element of every
// finite-EI line, written by the cubic-Hermite route with .static.out (docs/outputs.md).
// Plain data in, a file out: the line evaluates the extrema, this file knows the layout.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace cabledyn::io {

/// One element's row; xi runs from 0 at the element's End-A side to 1 at its End-B side.
struct ElementExtremaRow {
  double arc_start{0.0}, arc_end{0.0};       ///< m, unstretched arc from End A
  double peak_xi{0.0}, peak_curvature{0.0};  ///< -, 1/m
  double bend_moment_at_peak{0.0};           ///< N.m
  double minimum_axial{0.0}, minimum_xi{0.0};  ///< N, -
  double maximum_axial{0.0}, maximum_xi{0.0};  ///< N, -
};

struct ElementExtremaLine {
  int line_id{0};
  std::vector<ElementExtremaRow> elements;  ///< element 1 (End A) first
};

/// The title line (bare, as the original writes it).
std::string elements_table_title();

/// Writes <path> (normally elements_path(root)): title, the 12-column header "LineID Element
/// ReferenceArcStart ReferenceArcEnd PeakXi PeakReferenceArc PeakCurvature BendMomentAtPeak
/// MinimumAxialResultant MinimumXi MaximumAxialResultant MaximumXi", units row, one row per
/// element of every line (PeakReferenceArc computed here from the arc span and PeakXi).
/// Nothing is written unless every value is finite.
/// @throws NonFiniteOutputError naming the line, element and column; InputError for an
///         unopenable file.
void write_elements_table(const std::string& path, std::span<const ElementExtremaLine> lines);

}  // namespace cabledyn::io
