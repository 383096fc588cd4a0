// Integration: recomputes a range graph from the main table of the same run and compares.
//   range_graph_check <root>.out <root>.Line<L>.range.out <L> <RangeStart> <seabed z>
// The .out must list Ten<L>N<J>, Curv<L>N<J>, BendMom<L>N<J>, L<L>N<J>Dec and L<L>N<J>pz of every
// node. Over the rows with t >= RangeStart, the minimum and maximum of each channel must be
// the range graph's exactly (both files print the same doubles as ES15.7E3, so the texts must
// agree), the mean must agree with the mean of the printed values to their 8 significant
// digits, clearance is pz minus the flat seabed elevation, and the title states the number of
// samples and the first and last time. Exit 0 on agreement, 1 with a message otherwise.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "range_graph_check: %s\n", message.c_str());
  std::exit(1);
}

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, '\t');) fields.push_back(field);
  return fields;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream file(path);
  if (!file) fail("cannot open " + path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  return lines;
}

struct Stat {
  std::string min_text, max_text;
  double min{INFINITY}, max{-INFINITY}, sum{0.0};
  void add(const std::string& text, double value) {
    if (value < min) min = value, min_text = text;
    if (value > max) max = value, max_text = text;
    sum += value;
  }
};

std::string trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(' ');
  return a == std::string::npos ? std::string() : s.substr(a);
}

std::string es15_7(double value) {
  // ES15.7E3 as the writer formats it, enough to compare a recomputed clearance.
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.7E", value);
  std::string text = buffer;
  const std::size_t e = text.find('E');
  const int exponent = std::atoi(text.c_str() + e + 1);
  char tail[16];
  std::snprintf(tail, sizeof tail, "E%c%03d", exponent < 0 ? '-' : '+', std::abs(exponent));
  return text.substr(0, e) + tail;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) fail("usage: range_graph_check <out> <range.out> <line id> <RangeStart> <seabed z>");
  const std::string line = argv[3];
  const double range_start = std::atof(argv[4]);
  const double seabed_z = std::atof(argv[5]);

  const std::vector<std::string> out = read_lines(argv[1]);
  if (out.size() < 3) fail("the .out has no rows");
  const std::vector<std::string> header = split_tabs(out[1]);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;

  std::map<std::string, Stat> stats;  // key: "<quantity>:<node>"
  long samples = 0;
  std::string first_time, last_time;
  int nodes = 0;
  while (column.count("Ten" + line + "N" + std::to_string(nodes + 1))) ++nodes;
  if (nodes == 0) fail("the .out lists no Ten" + line + "N<J> channel");
  for (std::size_t r = 2; r < out.size(); ++r) {
    const std::vector<std::string> row = split_tabs(out[r]);
    const double t = std::atof(row.at(0).c_str());
    if (t < range_start - 1e-9) continue;
    char time_text[32];
    std::snprintf(time_text, sizeof time_text, "%.3f", t);
    if (samples == 0) first_time = time_text;
    last_time = time_text;
    ++samples;
    for (int j = 1; j <= nodes; ++j) {
      const std::string n = std::to_string(j);
      const std::pair<const char*, std::string> channels[] = {{"Tension", "Ten" + line + "N" + n},
                                                               {"Curvature", "Curv" + line + "N" + n},
                                                               {"BendMoment", "BendMom" + line + "N" + n},
                                                               {"Declination", "L" + line + "N" + n + "Dec"}};
      for (const auto& [quantity, name] : channels) {
        if (!column.count(name)) fail("the .out lacks " + name);
        const std::string& text = row.at(column[name]);
        stats[std::string(quantity) + ":" + n].add(trim(text), std::atof(text.c_str()));
      }
      const std::string pz = "L" + line + "N" + n + "pz";
      if (!column.count(pz)) fail("the .out lacks " + pz);
      const double clearance = std::atof(row.at(column[pz]).c_str()) - seabed_z;
      stats["Clearance:" + n].add(trim(es15_7(clearance)), clearance);
    }
  }

  const std::vector<std::string> range = read_lines(argv[2]);
  const std::string title = "CableDyn range graph (line " + line + "; " + std::to_string(samples) + " samples from t = " +
                            first_time + " s to t = " + last_time + " s; public node order End A -> End B)";
  if (range.at(0) != title) fail("title \"" + range.at(0) + "\", expected \"" + title + "\"");
  const std::vector<std::string> range_header = split_tabs(range.at(1));
  const char* quantities[] = {"Tension", "Curvature", "BendMoment", "Declination", "Clearance"};
  std::vector<std::string> expected_header{"Node", "ArcLength"};
  for (const char* q : quantities)
    for (const char* s : {"Min", "Max", "Mean"}) expected_header.push_back(std::string(q) + s);
  if (range_header != expected_header) fail("unexpected header: " + range.at(1));
  if (range.at(2) != "(-)\t(m)\t(N)\t(N)\t(N)\t(1/m)\t(1/m)\t(1/m)\t(N.m)\t(N.m)\t(N.m)\t(deg)\t(deg)\t(deg)\t(m)\t(m)\t(m)")
    fail("unexpected units row: " + range.at(2));
  if (static_cast<int>(range.size()) != 3 + nodes) fail("expected one row per node");
  int compared = 0;
  for (int j = 1; j <= nodes; ++j) {
    const std::vector<std::string> row = split_tabs(range[static_cast<std::size_t>(2 + j)]);
    if (row.at(0) != std::to_string(j)) fail("row " + std::to_string(j) + " is node " + row.at(0));
    for (std::size_t q = 0; q < 5; ++q) {
      const Stat& s = stats[std::string(quantities[q]) + ":" + std::to_string(j)];
      const std::string where = std::string(quantities[q]) + " at node " + std::to_string(j);
      const std::string min = trim(row.at(2 + 3 * q)), max = trim(row.at(3 + 3 * q));
      const double mean = std::atof(row.at(4 + 3 * q).c_str());
      const double expected_mean = s.sum / static_cast<double>(samples);
      // Clearance is recomputed here, so its extrema agree to the printed digits only.
      const bool exact = q != 4;
      if (exact && (min != s.min_text || max != s.max_text))
        fail(where + ": min/max " + min + "/" + max + ", the .out history gives " + s.min_text + "/" + s.max_text);
      const double scale = std::max({std::fabs(s.min), std::fabs(s.max), 1e-12});
      // Clearance is recomputed from pz printed with 8 significant digits: pz ~ the seabed
      // depth carries a rounding of 5e-8 |seabed z|, which the difference keeps.
      const double clearance_rounding = exact ? 0.0 : 1e-7 * std::fabs(seabed_z);
      if (!exact && (std::fabs(std::atof(min.c_str()) - s.min) > 1e-6 * scale + clearance_rounding ||
                     std::fabs(std::atof(max.c_str()) - s.max) > 1e-6 * scale + clearance_rounding))
        fail(where + ": min/max " + min + "/" + max + " differ from the .out history");
      // The .out values carry 8 significant digits: their mean agrees to about 1e-7 of the scale.
      if (std::fabs(mean - expected_mean) > 1e-6 * scale + clearance_rounding)
        fail(where + ": mean " + row.at(4 + 3 * q) + ", the .out history gives " + std::to_string(expected_mean));
      ++compared;
    }
  }
  std::printf("range_graph_check: %d node quantities over %ld samples agree\n", compared, samples);
  return 0;
}
