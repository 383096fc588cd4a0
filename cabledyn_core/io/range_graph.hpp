// The range graph of one line: <root>.Line<L>.range.out (docs/outputs.md, LINES Outputs flag r).
//
// At every node, the minimum, maximum and arithmetic mean over the samples of the window
// (every output time t >= RangeStart) of the node tension, curvature, bend moment, declination
// and, when the deck has a seabed, the seabed clearance. The model hands each sample as plain
// per-node values; the accumulator keeps three numbers per node and quantity and allocates
// nothing after construction.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace cabledyn::io {

/// The quantities of a range graph, in column order.
enum class RangeQuantity : std::size_t { kTension, kCurvature, kBendMoment, kDeclination, kClearance };
inline constexpr std::size_t kRangeQuantities = 5;

/// One sample of a line: one value per node for each quantity (clearance ignored when the
/// graph has none).
struct RangeSample {
  std::span<const double> tension;      ///< N, as Ten<L>N<J>
  std::span<const double> curvature;    ///< 1/m, as Curv<L>N<J>
  std::span<const double> bend_moment;  ///< N.m, as BendMom<L>N<J>
  std::span<const double> declination;  ///< deg, as L<L>N<J>Dec
  std::span<const double> clearance;    ///< m, node z minus the seabed elevation below it
};

/// Min / max / mean per node and quantity over the samples added.
class RangeGraph {
 public:
  /// arc_length: the deformed chord length from End A of each node at t = 0 (m).
  RangeGraph(int line_id, std::vector<double> arc_length, bool with_clearance);

  /// Adds one sample at time t (s). @throws InputError if a span is not one value per node;
  /// NonFiniteOutputError (nothing added) if a value is not finite.
  void add(double t, const RangeSample& sample);

  int line_id() const { return line_id_; }
  std::size_t node_count() const { return arc_length_.size(); }
  bool with_clearance() const { return with_clearance_; }
  long samples() const { return samples_; }
  double first_time() const { return first_time_; }
  double last_time() const { return last_time_; }
  const std::vector<double>& arc_length() const { return arc_length_; }
  double minimum(RangeQuantity quantity, std::size_t node) const;
  double maximum(RangeQuantity quantity, std::size_t node) const;
  double mean(RangeQuantity quantity, std::size_t node) const;

 private:
  struct Extent {
    double minimum{0.0}, maximum{0.0}, sum{0.0};
  };
  const Extent& extent(RangeQuantity quantity, std::size_t node) const;

  int line_id_{0};
  std::vector<double> arc_length_;
  bool with_clearance_{false};
  long samples_{0};
  double first_time_{0.0}, last_time_{0.0};
  std::array<std::vector<Extent>, kRangeQuantities> extents_;
};

/// The title line: "CableDyn range graph (line <L>; <n> samples from t = <t0> s to t = <t1> s;
/// public node order End A -> End B)", times written as Fortran F0.3 would ("0.000", "30.000").
std::string range_graph_title(const RangeGraph& graph);

/// Writes path (normally line_range_path(root, L)): title, header, units row, one row per node.
/// Columns: Node ArcLength, then Min Max Mean of Tension, Curvature, BendMoment, Declination and
/// (with a seabed) Clearance. @throws InputError if the graph has no sample or the file cannot
/// be opened.
void write_range_graph(const std::string& path, const RangeGraph& graph);

}  // namespace cabledyn::io
