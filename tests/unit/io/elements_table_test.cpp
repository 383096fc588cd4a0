// Unit: <root>.elements.out (docs/outputs.md): the original's title, the 12-column header and
// units row, one row per element with integer keys, ES15.7E3 values and PeakReferenceArc from
// the arc span; a non-finite value names the line, element and column and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "cabledyn_core/io/elements_table.hpp"
#include "cabledyn_core/io/output_paths.hpp"
#include "cabledyn_core/io/table_writer.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::io {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ElementsTable, LayoutIsTheOriginalsTwelveColumns) {
  const std::string path = elements_path((test::scratch_dir("elements") / "case").string());
  ElementExtremaLine line;
  line.line_id = 7;
  line.elements.push_back({0.0, 2.0, 0.25, 0.0968, 1926.32, -12.5, 1.0, 9320.17, 0.0});
  line.elements.push_back({2.0, 4.0, 1.0, 0.05, 995.0, 100.0, 0.5, 200.0, 0.75});
  const ElementExtremaLine lines[] = {line};
  write_elements_table(path, lines);
  EXPECT_EQ(read(path),
            "CableDyn continuous Hermite-element extrema (public order End A -> End B)\n"
            "LineID\tElement\tReferenceArcStart\tReferenceArcEnd\tPeakXi\tPeakReferenceArc\tPeakCurvature\t"
            "BendMomentAtPeak\tMinimumAxialResultant\tMinimumXi\tMaximumAxialResultant\tMaximumXi\n"
            "(-)\t(-)\t(m)\t(m)\t(-)\t(m)\t(1/m)\t(N.m)\t(N)\t(-)\t(N)\t(-)\n"
            "7\t1\t 0.0000000E+000\t 2.0000000E+000\t 2.5000000E-001\t 5.0000000E-001\t 9.6800000E-002\t"
            " 1.9263200E+003\t-1.2500000E+001\t 1.0000000E+000\t 9.3201700E+003\t 0.0000000E+000\n"
            "7\t2\t 2.0000000E+000\t 4.0000000E+000\t 1.0000000E+000\t 4.0000000E+000\t 5.0000000E-002\t"
            " 9.9500000E+002\t 1.0000000E+002\t 5.0000000E-001\t 2.0000000E+002\t 7.5000000E-001\n");
}

TEST(ElementsTable, NonFiniteValueNamesItsPlaceAndWritesNothing) {
  const std::string path = elements_path((test::scratch_dir("elements") / "case").string());
  ElementExtremaLine line;
  line.line_id = 3;
  line.elements.push_back({0.0, 1.0, 0.5, 0.01, 1.0, 1.0, 0.0, 2.0, 1.0});
  line.elements.push_back({1.0, 2.0, 0.5, std::numeric_limits<double>::quiet_NaN(), 1.0, 1.0, 0.0, 2.0, 1.0});
  const ElementExtremaLine lines[] = {line};
  try {
    write_elements_table(path, lines);
    FAIL() << "a NaN was written";
  } catch (const NonFiniteOutputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("line 3 element 2"), std::string::npos) << what;
    EXPECT_NE(what.find("PeakCurvature"), std::string::npos) << what;
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace cabledyn::io
