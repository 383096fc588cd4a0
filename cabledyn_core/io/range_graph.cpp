#include "cabledyn_core/io/range_graph.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/io/fortran_format.hpp"
#include "cabledyn_core/io/table_writer.hpp"

namespace cabledyn::io {
namespace {

constexpr std::array<const char*, kRangeQuantities> kNames{"Tension", "Curvature", "BendMoment", "Declination",
                                                           "Clearance"};
constexpr std::array<const char*, kRangeQuantities> kUnits{"(N)", "(1/m)", "(N.m)", "(deg)", "(m)"};

std::string line_object(int line_id) { return "line " + std::to_string(line_id); }

std::string f0_3(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3f", value == 0.0 ? 0.0 : value);
  return buffer;
}

}  // namespace

RangeGraph::RangeGraph(int line_id, std::vector<double> arc_length, bool with_clearance)
    : line_id_(line_id), arc_length_(std::move(arc_length)), with_clearance_(with_clearance) {
  for (std::vector<Extent>& column : extents_) column.resize(arc_length_.size());
}

void RangeGraph::add(double t, const RangeSample& sample) {
  const std::size_t n = arc_length_.size();
  const std::array<std::span<const double>, kRangeQuantities> columns{
      sample.tension, sample.curvature, sample.bend_moment, sample.declination, sample.clearance};
  const std::size_t used = with_clearance_ ? kRangeQuantities : kRangeQuantities - 1;
  // Check the whole sample first, so a bad one leaves the graph as it was.
  for (std::size_t q = 0; q < used; ++q) {
    if (columns[q].size() != n)
      throw InputError(line_object(line_id_), "range graph sample",
                       std::string("needs one ") + kNames[q] + " value per node");
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(columns[q][i]))
        require_finite_output(columns[q][i], "range graph", line_object(line_id_) + " node " + std::to_string(i + 1),
                              kNames[q], "the sample is not added");
  }
  for (std::size_t q = 0; q < used; ++q) {
    for (std::size_t i = 0; i < n; ++i) {
      Extent& e = extents_[q][i];
      const double value = columns[q][i];
      if (samples_ == 0) {
        e = {value, value, value};
      } else {
        e.minimum = std::min(e.minimum, value);
        e.maximum = std::max(e.maximum, value);
        e.sum += value;
      }
    }
  }
  if (samples_ == 0) first_time_ = t;
  last_time_ = t;
  ++samples_;
}

const RangeGraph::Extent& RangeGraph::extent(RangeQuantity quantity, std::size_t node) const {
  return extents_.at(static_cast<std::size_t>(quantity)).at(node);
}

double RangeGraph::minimum(RangeQuantity quantity, std::size_t node) const { return extent(quantity, node).minimum; }
double RangeGraph::maximum(RangeQuantity quantity, std::size_t node) const { return extent(quantity, node).maximum; }
double RangeGraph::mean(RangeQuantity quantity, std::size_t node) const {
  return extent(quantity, node).sum / static_cast<double>(std::max(samples_, 1L));
}

std::string range_graph_title(const RangeGraph& graph) {
  return "CableDyn range graph (line " + std::to_string(graph.line_id()) + "; " + std::to_string(graph.samples()) +
         " samples from t = " + f0_3(graph.first_time()) + " s to t = " + f0_3(graph.last_time()) +
         " s; public node order End A -> End B)";
}

void write_range_graph(const std::string& path, const RangeGraph& graph) {
  if (graph.samples() == 0)
    throw InputError(line_object(graph.line_id()), "range graph", "has no sample in the window t >= RangeStart");
  const std::size_t used = graph.with_clearance() ? kRangeQuantities : kRangeQuantities - 1;
  std::vector<std::string> header{"Node", "ArcLength"};
  std::vector<std::string> units{"(-)", "(m)"};
  for (std::size_t q = 0; q < used; ++q) {
    for (const char* statistic : {"Min", "Max", "Mean"}) {
      header.push_back(std::string(kNames[q]) + statistic);
      units.push_back(kUnits[q]);
    }
  }
  std::string text = range_graph_title(graph) + "\n";
  append_tab_line(text, header);
  append_tab_line(text, units);
  for (std::size_t i = 0; i < graph.node_count(); ++i) {
    append_i0(text, static_cast<long long>(i + 1));
    text += '\t';
    append_real(text, graph.arc_length()[i], kValueFormat);
    for (std::size_t q = 0; q < used; ++q) {
      const auto quantity = static_cast<RangeQuantity>(q);
      for (const double value : {graph.minimum(quantity, i), graph.maximum(quantity, i), graph.mean(quantity, i)}) {
        text += '\t';
        append_real(text, value, kValueFormat);
      }
    }
    text += '\n';
  }
  OutputFile file(path);
  file.write(text);
  file.close();
}

}  // namespace cabledyn::io
