// Unit: the turbine rows of a TURBINES deck's motionFile (deck/motion_file) and the TURBINES
// deck rules (deck/validate.cpp): each error names the file and line and the offending value.
#include <gtest/gtest.h>

#include <string>

#include "cabledyn_core/deck/motion_file.hpp"
#include "cabledyn_core/deck/parser.hpp"

namespace cabledyn::deck {
namespace {

// Two turbines, one Turbine point each; dtM 0.5 s, TMax 1 s: three grid times.
std::string turbine_deck(const std::string& extra_points = "", const std::string& extra_options = "") {
  return "--------------------- CableDyn Input File ---------------------\n"  // 1
         "turbine rows\n"                                                   // 2
         "--------------------- LINE TYPES ---------------------\n"         // 3
         "TypeName Diam MassDenInAir EA BA EI Cd_n Cd_t Ca_n Ca_t\n"        // 4
         "chain 0.1 100.0 1.0e9 -1.0 0.0 1.2 0.5 1.0 0.0\n"                 // 5
         "--------------------- POINTS ---------------------\n"             // 6
         "ID Type X Y Z\n"                                                  // 7
         "1 Turbine1 10.0 0.0 -10.0\n"                                      // 8
         "2 T2 -10.0 0.0 -10.0\n"                                           // 9
         "3 Fixed 150.0 0.0 -50.0\n" +                                      // 10
         extra_points +
         "--------------------- TURBINES ---------------------\n"
         "1 0.0 0.0 0.0\n"
         "2 300.0 0.0 0.0\n"
         "--------------------- LINES ---------------------\n"
         "1 1 3 -\n"
         "2 2 3 -\n"
         "--------------------- SECTIONS ---------------------\n"
         "1 chain 160.0 10\n"
         "2 chain 160.0 10\n"
         "--------------------- OPTIONS ---------------------\n"
         "50.0 WtrDpth\n0.5 dtM\n1.0 TMax\nmotion.txt motionFile\n" +
         extra_options;
}

Deck parsed(const std::string& text = turbine_deck()) {
  ParseSettings settings;
  settings.check_files = false;
  settings.use = DeckUse::kStandalone;  // the TURBINES rules are the standalone driver's
  return parse_deck(text, "farm.dat", settings);
}

std::string row(double t, int j, double x, const std::string& q = "1 0 0 0") {
  return std::to_string(t) + " " + std::to_string(j) + " " + std::to_string(x) + " 0 0 " + q +
         " 0 0 0 0 0 0 0 0 0 0 0 0\n";
}

std::string full_file() {
  std::string text = "# time J x y z q0 q1 q2 q3 vx vy vz wx wy wz ax ay az alx aly alz\n";
  for (const double t : {0.0, 0.5, 1.0}) text += row(t, 1, 0.0) + row(t, 2, 300.0);
  return text;
}

std::string error_of(const std::string& file, const Deck& deck = parsed()) {
  try {
    parse_turbine_motion_text(file, deck);
  } catch (const DeckError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(TurbineMotionFile, ReadsEveryTurbineAtEveryGridTime) {
  const Deck deck = parsed();
  const std::vector<TurbineMotionRow> rows = parse_turbine_motion_text(full_file(), deck);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[1].turbine, 2);
  EXPECT_DOUBLE_EQ(rows[1].position[0], 300.0);
  EXPECT_DOUBLE_EQ(rows[5].time, 1.0);
  EXPECT_EQ(rows[0].line, 2);
  // The point reader leaves a TURBINES deck's rows to the turbine reader.
  EXPECT_TRUE(read_motion_file(deck).empty());
}

TEST(TurbineMotionFile, ARowOfThePointFormIsRefusedWithItsWidth) {
  const std::string text = error_of(full_file() + "0.5 1 0 0 0 0 0 0 0 0 0\n");
  EXPECT_NE(text.find("motionFile line 8"), std::string::npos) << text;
  EXPECT_NE(text.find("expected 21 numbers"), std::string::npos) << text;
  EXPECT_NE(text.find("found 11"), std::string::npos) << text;
}

TEST(TurbineMotionFile, ATurbineOutsideTheSectionIsNamed) {
  const std::string text = error_of(full_file() + row(0.0, 3, 0.0));
  EXPECT_NE(text.find("motionFile line 8"), std::string::npos) << text;
  EXPECT_NE(text.find("references turbine 3, which is not in the TURBINES section"), std::string::npos) << text;
}

TEST(TurbineMotionFile, AMissingTurbineIsNamedWithItsRowCount) {
  std::string file;
  for (const double t : {0.0, 0.5, 1.0}) file += row(t, 1, 0.0);
  file += row(0.5, 2, 300.0);
  const std::string text = error_of(file);
  EXPECT_NE(text.find("motionFile must provide every turbine at every dtM time (turbine 2 has 1 of 3 rows)"),
            std::string::npos)
      << text;
}

TEST(TurbineMotionFile, ANonUnitQuaternionDuplicateOrOffGridRowIsRefused) {
  const std::string quaternion = error_of(row(0.0, 1, 0.0, "1.1 0 0 0") + full_file());
  EXPECT_NE(quaternion.find("motionFile line 1"), std::string::npos) << quaternion;
  EXPECT_NE(quaternion.find("|q| = 1.1"), std::string::npos) << quaternion;
  const std::string duplicate = error_of(full_file() + row(0.5, 2, 300.0));
  EXPECT_NE(duplicate.find("duplicate row for turbine 2 at this time"), std::string::npos) << duplicate;
  const std::string grid = error_of(row(0.25, 1, 0.0) + full_file());
  EXPECT_NE(grid.find("time is outside the dtM/TMax grid"), std::string::npos) << grid;
  const std::string range = error_of(row(0.0, 1, 2e6) + full_file());
  EXPECT_NE(range.find("column 3 value 2000000.000000 is beyond 1e6"), std::string::npos) << range;
}

TEST(TurbineDeckRules, ACoupledPointBesideTurbineRowsIsRefusedAtItsLine) {
  try {
    parsed(turbine_deck("4 Coupled 0.0 0.0 -5.0\n"));
    FAIL() << "a Coupled point on a TURBINES motionFile deck was accepted";
  } catch (const DeckError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("deck line 11"), std::string::npos) << text;
    EXPECT_NE(text.find("POINT 4 type Coupled cannot be driven on a TURBINES deck with a motionFile"),
              std::string::npos)
        << text;
  }
  // Without a motionFile the Coupled point is held, as on any deck.
  std::string held = turbine_deck("4 Coupled 0.0 0.0 -5.0\n");
  held.replace(held.find("motion.txt motionFile\n"), 22, "");
  EXPECT_NO_THROW(parsed(held));
}

TEST(TurbineDeckRules, ATurbinePointWithoutItsTurbineIsNamed) {
  std::string text = turbine_deck();
  text.replace(text.find("2 T2 "), 5, "2 T7 ");
  try {
    parsed(text);
    FAIL() << "a T7 point without turbine 7 was accepted";
  } catch (const DeckError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("deck line 9"), std::string::npos) << message;
    EXPECT_NE(message.find("POINT 2 type T7 needs turbine 7 in a TURBINES section"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace cabledyn::deck
