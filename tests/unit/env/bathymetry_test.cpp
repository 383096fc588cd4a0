// Unit: the structured bathymetry (spec "Seabed contact": bilinear, clamped outside), its two
// file layouts with the deck's auxiliary-record rules (docs/seabed.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/env/bathymetry_file.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::env {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_bathymetry(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(BathymetryGrid, PlanarGridIsInterpolatedExactlyWithItsSlope) {
  // z = -80 + 0.01 x - 0.02 y on non-uniform axes: bilinear reproduces a plane.
  const std::vector<double> x{-10.0, 40.0, 300.0}, y{-5.0, 2.0, 20.0, 21.0};
  std::vector<double> z;
  for (double yj : y)
    for (double xi : x) z.push_back(-80.0 + 0.01 * xi - 0.02 * yj);
  const BathymetryGrid grid(x, y, z);
  for (const auto& [px, py] : {std::pair{0.0, 0.0}, {123.4, 17.0}, {40.0, 2.0}, {299.9, 20.5}}) {
    const FloorPoint p = grid.at(px, py);
    EXPECT_NEAR(p.z, -80.0 + 0.01 * px - 0.02 * py, 1e-12);
    EXPECT_NEAR(p.dz_dx, 0.01, 1e-14);
    EXPECT_NEAR(p.dz_dy, -0.02, 1e-14);
  }
}

TEST(BathymetryGrid, BilinearInsideACellAndClampedOutside) {
  const BathymetryGrid grid({0.0, 10.0}, {0.0, 20.0}, {-50.0, -60.0, -70.0, -40.0});
  // Centre: mean of the four corners; the saddle term shows in the slope.
  const FloorPoint centre = grid.at(5.0, 10.0);
  EXPECT_DOUBLE_EQ(centre.z, -55.0);
  EXPECT_DOUBLE_EQ(centre.dz_dx, 0.5 * (-10.0 + 30.0) / 10.0);
  EXPECT_DOUBLE_EQ(centre.dz_dy, 0.5 * (-20.0 + 20.0) / 20.0);
  // Outside in x: the edge value, no slope along x, the slope along y kept.
  const FloorPoint beyond = grid.at(25.0, 10.0);
  EXPECT_DOUBLE_EQ(beyond.z, grid.at(10.0, 10.0).z);
  EXPECT_EQ(beyond.dz_dx, 0.0);
  EXPECT_DOUBLE_EQ(beyond.dz_dy, grid.at(10.0, 10.0).dz_dy);
  const FloorPoint corner = grid.at(-3.0, -8.0);
  EXPECT_DOUBLE_EQ(corner.z, -50.0);
  EXPECT_EQ(corner.dz_dx, 0.0);
  EXPECT_EQ(corner.dz_dy, 0.0);
}

TEST(BathymetryGrid, BadAxesAreNamed) {
  try {
    BathymetryGrid({0.0, 0.0}, {0.0, 1.0}, {-1, -1, -1, -1});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "bathymetry x axis: must be strictly increasing (value: 0)");
  }
}

TEST(BathymetryFile, PointListInAnyOrderWithCommentsAndBom) {
  const std::string text =
      "\xEF\xBB\xBF# x (m)    y (m)    depth (m, positive down)\n"
      "410.0  -10.0  79.5   ! east edge\n"
      "\n"
      "-10.0  -10.0  80.0\n"
      "-- a MoorDyn-style comment\n"
      "-10.0   10.0  80.0 -- trailing\n"
      "4.1e2   1d1   7.95+1\r\n";  // Fortran forms: 1d1 = 10, 7.95+1 = 79.5
  const BathymetryFile file = parse_bathymetry(text);
  EXPECT_EQ(file.layout, BathymetryLayout::kCableDyn);
  ASSERT_EQ(file.grid.x().size(), 2u);
  ASSERT_EQ(file.grid.y().size(), 2u);
  EXPECT_DOUBLE_EQ(file.grid.node_z(1, 1), -79.5);
  EXPECT_DOUBLE_EQ(file.grid.node_z(0, 0), -80.0);
  EXPECT_NEAR(file.grid.at(200.0, 0.0).dz_dx, 0.5 / 420.0, 1e-15);
}

TEST(BathymetryFile, CoordinatesWithinSixteenEpsilonAreOneGridLine) {
  const double close = 1.0 + 4.0 * std::numeric_limits<double>::epsilon();
  char row[64];
  std::snprintf(row, sizeof row, "%.17g 1 30\n", close);
  const BathymetryFile file = parse_bathymetry(std::string("0 0 30\n1 0 30\n0 1 30\n") + row);
  EXPECT_EQ(file.grid.x().size(), 2u);
}

TEST(BathymetryFile, MoorDynSeafloorGridIsRead) {
  // MoorDyn's SeafloorFile layout: "nx ny", the x axis, the y axis, then "x y z" rows with z
  // the seabed height (negative), in any order.
  const std::string text =
      "3 2\n"
      "-50.0 0.0 50.0\n"
      "-2.0 2.0\n"
      "-50.0 -2.0 -40.0\n-50.0 2.0 -40.0\n0.0 -2.0 -30.0\n"
      "50.0 2.0 -20.0\n0.0 2.0 -30.0\n50.0 -2.0 -20.0\n";
  const BathymetryFile file = parse_bathymetry(text, "seafloorFile");
  EXPECT_EQ(file.layout, BathymetryLayout::kMoorDyn);
  EXPECT_DOUBLE_EQ(file.grid.at(25.0, 0.0).z, -25.0);
  EXPECT_DOUBLE_EQ(file.grid.at(25.0, 0.0).dz_dx, 0.2);
}

TEST(BathymetryFile, MoorDynSampleFromItsRepositoryIsRead) {
  // The 3-D seafloor of MoorDyn v2.7.1's tests (100 x 5 nodes, a slope from z = -40 at
  // x = -50 to -20 at x = 50), read where the shared copy of MoorDyn's decks lives.
  const char* root = std::getenv("CABLEDYN_MOORDYN_DECKS");
  const std::filesystem::path path = std::filesystem::path(root ? root : "/work/shared/moordyn_decks") /
                                     "tests/Mooring/3D_seafloor/seafloor_profile_3d.txt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "MoorDyn decks not found at " << path;
  const BathymetryFile file = read_bathymetry_file(path.string(), "SeafloorFile");
  EXPECT_EQ(file.layout, BathymetryLayout::kMoorDyn);
  EXPECT_EQ(file.grid.x().size(), 100u);
  EXPECT_EQ(file.grid.y().size(), 5u);
  EXPECT_NEAR(file.grid.at(0.0, 0.0).z, -30.0, 1e-9);
  EXPECT_NEAR(file.grid.at(10.0, 1.5).dz_dx, 0.2, 1e-9);
}

TEST(BathymetryFile, RowErrorsNameTheFileLineAndRow) {
  EXPECT_EQ(error_of("0 0 30\n1 0\n"), "bathymetryFile line 2: rows must be \"x y depth\" [row: 1 0]");
  EXPECT_EQ(error_of("# header\n0 0 -3\n"),
            "bathymetryFile line 2: depth must be greater than zero (value: -3) [row: 0 0 -3]");
  EXPECT_EQ(error_of("0 0 30\n1,5 0 30\n"),
            "bathymetryFile line 2: column 1 value \"1,5\" contains \",\" [row: 1,5 0 30]");
  EXPECT_EQ(error_of("0 \"0\" 30\n"), "bathymetryFile line 1: column 2 must be an unquoted number [row: 0 \"0\" 30]");
  EXPECT_EQ(error_of("0 0 nan\n"), "bathymetryFile line 1: value \"nan\" is not a finite number [row: 0 0 nan]");
  EXPECT_EQ(error_of("0 0 1e-310\n"), "bathymetryFile line 1: value \"1e-310\" is subnormal [row: 0 0 1e-310]");
  EXPECT_EQ(error_of("0 0 3x\n"), "bathymetryFile line 1: column 3 value \"3x\" is not a number [row: 0 0 3x]");
  EXPECT_EQ(error_of("x y depth\n"), "bathymetryFile line 1: column 1 value \"x\" is not a number [row: x y depth]");
  EXPECT_EQ(error_of(std::string("0 0\xC2\xA0") + "30\n"),
            "bathymetryFile line 1: contains the non-ASCII whitespace character U+00A0 [row: 0 0\xC2\xA0" "30]");
  EXPECT_EQ(error_of(std::string("0 0 30\n1 0 30", 13) + std::string(1, '\0') + "\n"),
            "bathymetryFile line 2: contains a NUL character [row: 1 0 30\\0]");
  EXPECT_EQ(error_of("0 0 30 # a long comment is fine: " + std::string(600, 'c') + "\n1 0 30\n0 1 30\n1 1 30\n"),
            "no error");
  EXPECT_EQ(error_of("0 0 30" + std::string(520, ' ') + "1\n"), "bathymetryFile line 1 is longer than 512 characters");
}

TEST(BathymetryFile, GridErrorsAreNamed) {
  EXPECT_EQ(error_of("0 0 30\n1 0 30\n0 1 30\n1 0 31\n"),
            "bathymetryFile line 4: bathymetry file has duplicate x/y entries (also on line 2) [row: 1 0 31]");
  EXPECT_EQ(error_of("0 0 30\n1 0 30\n0 1 30\n2 1 30\n"),
            "bathymetryFile: bathymetry file grid is incomplete (no row for x = 2, y = 0)");
  EXPECT_EQ(error_of("0 0 30\n0 1 30\n"),
            "bathymetryFile: bathymetry file needs a grid of at least 2 x 2 nodes (it has 1 x 2)");
  EXPECT_EQ(error_of("# nothing\n\n"), "bathymetryFile: the file holds no grid rows");
  EXPECT_EQ(error_of("2 2\n0 1\n0 1\n0 0 -1\n0 1 -1\n1 0 -1\n1.5 1 -1\n"),
            "bathymetryFile line 7: x = 1.5 is not one of the grid's x coordinates [row: 1.5 1 -1]");
  EXPECT_EQ(error_of("2 2\n0 1\n1 0\n"),
            "bathymetryFile line 3: y coordinates must be strictly increasing (column 2) [row: 1 0]");
  EXPECT_EQ(error_of("2 2\n0 1\n0 1\n0 0 5\n"),
            "bathymetryFile line 4: the seabed height z must lie below still water, z < 0 (value: 5) [row: 0 0 5]");
  EXPECT_EQ(error_of("2.5 2\n"), "bathymetryFile line 1: nx must be a whole number of at least 2 (value: 2.5) [row: 2.5 2]");
  try {
    read_bathymetry_file("/nonexistent/site.bty");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "cannot open bathymetryFile: /nonexistent/site.bty");
  }
}

TEST(BathymetryFile, ReadsAFileFromDisk) {
  const std::filesystem::path path = test::scratch_dir("bathymetry") / "site.bty";
  {
    std::ofstream out(path);
    out << "0 0 100\n100 0 90\n0 50 100\n100 50 90\n";
  }
  const BathymetryFile file = read_bathymetry_file(path.string());
  std::filesystem::remove(path);
  EXPECT_DOUBLE_EQ(file.grid.at(50.0, 25.0).z, -95.0);
}

}  // namespace
}  // namespace cabledyn::env
