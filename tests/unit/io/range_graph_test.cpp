// Unit: the range-graph accumulator and file (io/range_graph.hpp) against a direct computation
// of the minimum, maximum and mean of fixed-seed samples, and the file layout of docs/outputs.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

#include "cabledyn_core/io/fortran_format.hpp"
#include "cabledyn_core/io/range_graph.hpp"
#include "cabledyn_core/io/table_writer.hpp"

namespace cabledyn::io {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kNodes = 4;

// samples[s][q][i]: sample s, quantity q, node i.
using Samples = std::vector<std::array<std::vector<double>, kRangeQuantities>>;

Samples random_samples(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1e3, 1e5);
  Samples samples(static_cast<std::size_t>(count));
  for (auto& sample : samples)
    for (auto& quantity : sample) {
      quantity.resize(kNodes);
      for (double& v : quantity) v = value(rng);
    }
  return samples;
}

RangeGraph accumulate(const Samples& samples, bool clearance, double t0 = 2.0, double dt = 0.5) {
  RangeGraph graph(7, {0.0, 10.0, 20.5, 31.0}, clearance);
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const auto& q = samples[s];
    graph.add(t0 + dt * static_cast<double>(s), {q[0], q[1], q[2], q[3], q[4]});
  }
  return graph;
}

TEST(RangeGraph, MinMaxAndMeanAreThoseOfTheSamples) {
  const Samples samples = random_samples(37, 11);
  const RangeGraph graph = accumulate(samples, true);
  EXPECT_EQ(graph.samples(), 37);
  EXPECT_EQ(graph.first_time(), 2.0);
  EXPECT_EQ(graph.last_time(), 2.0 + 0.5 * 36);
  for (std::size_t q = 0; q < kRangeQuantities; ++q) {
    for (std::size_t i = 0; i < kNodes; ++i) {
      double lo = samples[0][q][i], hi = lo, sum = 0.0;
      for (const auto& sample : samples) {
        lo = std::min(lo, sample[q][i]);
        hi = std::max(hi, sample[q][i]);
        sum += sample[q][i];
      }
      const auto quantity = static_cast<RangeQuantity>(q);
      EXPECT_EQ(graph.minimum(quantity, i), lo);
      EXPECT_EQ(graph.maximum(quantity, i), hi);
      EXPECT_NEAR(graph.mean(quantity, i), sum / 37.0, 1e-12 * std::max(std::fabs(lo), std::fabs(hi)));
    }
  }
}

TEST(RangeGraph, OneSampleIsItsOwnMinimumMaximumAndMean) {
  const Samples samples = random_samples(1, 3);
  const RangeGraph graph = accumulate(samples, false, 0.0);
  for (std::size_t i = 0; i < kNodes; ++i) {
    EXPECT_EQ(graph.minimum(RangeQuantity::kTension, i), samples[0][0][i]);
    EXPECT_EQ(graph.maximum(RangeQuantity::kTension, i), samples[0][0][i]);
    EXPECT_EQ(graph.mean(RangeQuantity::kTension, i), samples[0][0][i]);
  }
}

TEST(RangeGraph, ANonFiniteOrShortSampleIsRefusedAndLeavesTheGraphAsItWas) {
  const Samples samples = random_samples(2, 5);
  RangeGraph graph = accumulate(samples, false);
  auto bad = samples[0];
  bad[1][2] = std::nan("");
  EXPECT_THROW(graph.add(9.0, {bad[0], bad[1], bad[2], bad[3], bad[4]}), NonFiniteOutputError);
  const std::vector<double> short_column(kNodes - 1, 0.0);
  EXPECT_THROW(graph.add(9.0, {short_column, bad[0], bad[0], bad[0], {}}), InputError);
  EXPECT_EQ(graph.samples(), 2);
  EXPECT_EQ(graph.last_time(), 2.5);
  EXPECT_EQ(graph.maximum(RangeQuantity::kCurvature, 2), std::max(samples[0][1][2], samples[1][1][2]));
}

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream file(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  return lines;
}

TEST(RangeGraph, TheFileHasTitleHeaderUnitsAndOneRowPerNode) {
  const fs::path path = fs::temp_directory_path() / ("cabledyn_range_" + std::to_string(::getpid()) + ".out");
  const Samples samples = random_samples(3, 9);
  const RangeGraph with_seabed = accumulate(samples, true, 30.0, 0.05);
  write_range_graph(path.string(), with_seabed);
  std::vector<std::string> lines = lines_of(path);
  ASSERT_EQ(lines.size(), 3 + kNodes);
  EXPECT_EQ(lines[0], "CableDyn range graph (line 7; 3 samples from t = 30.000 s to t = 30.100 s; public node "
                      "order End A -> End B)");
  EXPECT_EQ(lines[1], "Node\tArcLength\tTensionMin\tTensionMax\tTensionMean\tCurvatureMin\tCurvatureMax\t"
                      "CurvatureMean\tBendMomentMin\tBendMomentMax\tBendMomentMean\tDeclinationMin\tDeclinationMax\t"
                      "DeclinationMean\tClearanceMin\tClearanceMax\tClearanceMean");
  EXPECT_EQ(lines[2], "(-)\t(m)\t(N)\t(N)\t(N)\t(1/m)\t(1/m)\t(1/m)\t(N.m)\t(N.m)\t(N.m)\t(deg)\t(deg)\t(deg)\t(m)\t(m)\t"
                      "(m)");
  // Row 3 (node 3): I0 node, ES15.7E3 values in column order.
  std::string expected = "3\t" + format_es(20.5, 15, 7, 3);
  for (std::size_t q = 0; q < kRangeQuantities; ++q) {
    const auto quantity = static_cast<RangeQuantity>(q);
    for (const double v : {with_seabed.minimum(quantity, 2), with_seabed.maximum(quantity, 2), with_seabed.mean(quantity, 2)})
      expected += "\t" + format_es(v, 15, 7, 3);
  }
  EXPECT_EQ(lines[5], expected);

  // Without a seabed the Clearance columns are absent.
  write_range_graph(path.string(), accumulate(samples, false));
  lines = lines_of(path);
  EXPECT_EQ(lines[1].find("Clearance"), std::string::npos);
  EXPECT_EQ(std::count(lines[3].begin(), lines[3].end(), '\t'), 2 + 3 * 4 - 1);
  fs::remove(path);
  EXPECT_THROW(write_range_graph(path.string(), RangeGraph(1, {0.0, 1.0}, false)), InputError);
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace cabledyn::io
