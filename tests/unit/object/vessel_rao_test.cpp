// Unit: the displacement RAO table: complex linear interpolation in period and heading, the
// nearest period outside the table, headings modulo 360 with no interpolation across the wrap,
// and the table and file checks naming what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/model/vessel_files.hpp"
#include "cabledyn_core/object/vessel_rao.hpp"

namespace cabledyn::object {
namespace {

// Block at heading h: two periods (5, 10 s); surge RAO 1 + h/100 at phase 0 (5 s) and the same
// amplitude at phase 180 deg (10 s); the other DOFs carry the heading as a real value.
RaoBlock block(double heading) {
  RaoBlock b;
  b.heading_deg = heading;
  b.periods = {5.0, 10.0};
  RaoValues low, high;
  for (int j = 0; j < 6; ++j) low[j] = high[j] = {heading, 0.0};
  low[0] = {1.0 + heading / 100.0, 0.0};
  high[0] = {-(1.0 + heading / 100.0), 0.0};
  b.values = {low, high};
  return b;
}

RaoTable table_0_to_345() {
  std::vector<RaoBlock> blocks;
  for (int h = 0; h <= 345; h += 15) blocks.push_back(block(h));
  return RaoTable(blocks);
}

TEST(RaoTable, InterpolatesTheComplexValueLinearlyInPeriod) {
  const RaoTable table = table_0_to_345();
  // Halfway between phase 0 and phase 180 of equal amplitude: the complex mean is zero (an
  // amplitude/phase interpolation would give the full amplitude at 90 deg).
  EXPECT_NEAR(std::abs(table.at(7.5, 0.0)[0]), 0.0, 1e-15);
  EXPECT_NEAR(table.at(6.25, 0.0)[0].real(), 0.5, 1e-15);
  // Outside the periods: the nearest row.
  EXPECT_DOUBLE_EQ(table.at(1.0, 0.0)[0].real(), 1.0);
  EXPECT_DOUBLE_EQ(table.at(50.0, 0.0)[0].real(), -1.0);
}

TEST(RaoTable, InterpolatesLinearlyInHeading) {
  const RaoTable table = table_0_to_345();
  EXPECT_NEAR(table.at(5.0, 10.0)[2].real(), 10.0, 1e-12);
  EXPECT_NEAR(table.at(5.0, 40.0)[0].real(), 1.4, 1e-12);
  EXPECT_DOUBLE_EQ(table.at(5.0, 345.0)[2].real(), 345.0);
}

TEST(RaoTable, HeadingsAreTakenModulo360) {
  const RaoTable table = table_0_to_345();
  EXPECT_NEAR(table.at(5.0, 370.0)[2].real(), 10.0, 1e-9);
  EXPECT_NEAR(table.at(5.0, -330.0)[2].real(), 30.0, 1e-9);
  EXPECT_NEAR(table.at(5.0, 360.0)[2].real(), 0.0, 1e-9);
  EXPECT_NEAR(table.at(5.0, 720.0 + 45.0)[2].real(), 45.0, 1e-9);
}

TEST(RaoTable, AHeadingBeyondTheLastTabulatedOneIsRejectedNotWrapped) {
  const RaoTable table = table_0_to_345();
  EXPECT_THROW(table.at(5.0, 350.0), InputError);
  EXPECT_THROW(table.at(5.0, -5.0), InputError);
  EXPECT_THROW(table.at(5.0, 359.9), InputError);
  try {
    table.at(5.0, 350.0);
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("350"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("wrap"), std::string::npos) << error.what();
  }
}

TEST(RaoTable, ATableReaching360CoversTheWrap) {
  std::vector<RaoBlock> blocks{block(0.0), block(180.0), block(360.0)};
  blocks[2].values[0][2] = {0.0, 0.0};  // at 360 the same physical heading as 0
  const RaoTable table(blocks);
  EXPECT_NEAR(table.at(5.0, 270.0)[2].real(), 90.0, 1e-9);  // between 180 (180) and 360 (0)
}

TEST(RaoTable, RejectsInconsistentBlocks) {
  std::vector<RaoBlock> blocks{block(0.0), block(30.0)};
  blocks[1].periods = {5.0, 12.0};
  EXPECT_THROW(RaoTable{blocks}, InputError);
  std::vector<RaoBlock> unordered{block(30.0), block(0.0)};
  EXPECT_THROW(RaoTable{unordered}, InputError);
  std::vector<RaoBlock> outside{block(400.0)};
  EXPECT_THROW(RaoTable{outside}, InputError);
  EXPECT_THROW(RaoTable{{}}, InputError);
}

TEST(RaoFile, ReadsBlocksConvertingDegreesAndLags) {
  const std::string text =
      "# comment\n"
      "HEADING 0\n"
      "5.0  1.0 90.0  0 0  0.5 0  2.0 0  0 0  0 0\n"
      "10.0 1.0 90.0  0 0  0.5 0  2.0 0  0 0  0 0\n";
  const RaoTable table = model::parse_vessel_rao_text(text, "rao.txt");
  const RaoValues v = table.at(5.0, 0.0);
  // A e^{-iP}: surge amplitude 1 lagging 90 deg is -i.
  EXPECT_NEAR(v[0].real(), 0.0, 1e-15);
  EXPECT_NEAR(v[0].imag(), -1.0, 1e-15);
  EXPECT_NEAR(v[3].real(), 2.0 * std::numbers::pi / 180.0, 1e-15);  // deg/m -> rad/m
}

TEST(RaoFile, ErrorsNameTheFileAndLine) {
  try {
    model::parse_vessel_rao_text("HEADING 0\n5.0 1 0 0 0\n", "rao.txt");
    FAIL() << "a short row was accepted";
  } catch (const deck::DeckError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("rao.txt"), std::string::npos) << text;
    EXPECT_NE(text.find("line 2"), std::string::npos) << text;
    EXPECT_NE(text.find("13 values"), std::string::npos) << text;
  }
  EXPECT_THROW(model::parse_vessel_rao_text("5.0 1 0 0 0 0 0 0 0 0 0 0 0\n", "rao.txt"), deck::DeckError);
  EXPECT_THROW(model::parse_vessel_rao_text("HEADING 0\n5.0 -1 0 0 0 0 0 0 0 0 0 0 0\n", "rao.txt"), deck::DeckError);
}

TEST(VesselMotionFile, ReadsAngleAndQuaternionRows) {
  const std::string text =
      "0.0 1 2 3  0 0 90  0 0 0 0 0 0 0 0 0 0 0 0\n"
      "1.0 1 2 3  0.7071067811865476 0 0 0.7071067811865476  0 0 0 0 0 0 0 0 0 0 0 0\n";
  const auto rows = model::parse_vessel_motion_text(text, "motion.txt");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR((rows[0].rotation - rows[1].rotation).norm(), 0.0, 1e-15);  // both yaw 90 deg
  EXPECT_NEAR(rows[0].rotation(1, 0), 1.0, 1e-15);
  EXPECT_EQ(rows[1].line, 2);
  EXPECT_THROW(model::parse_vessel_motion_text("0.0 1 2 3 0 0 0\n", "motion.txt"), deck::DeckError);
  EXPECT_THROW(model::parse_vessel_motion_text("0.0 1 2 3  0.9 0 0 0  0 0 0 0 0 0 0 0 0 0 0 0\n", "motion.txt"),
               deck::DeckError);
}

}  // namespace
}  // namespace cabledyn::object
