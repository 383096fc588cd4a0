// Unit (it reads the shared decks, CABLEDYN_SHARED_DIR): free Rigid6 decks through deck_to_spec
// and the model.
//  * The original's accidental-limit-state decks (one free VolturnUS-S body on three chains,
//    EXTERNAL LOADS, a JONSWAP sea, bodyScheme staggered) run with the failure brought early:
//    the time-triggered copy (FailTime 2 s, TMax 6 s) detaches line 1 at t = 2 s and its end,
//    now on the reserve point, falls away from the fairlead; the tension-triggered copy (FailTen
//    just below line 1's static fairlead tension) fires at the first step, by tension.
//  * A checkpoint (format 6: the body's motion) taken before the failure and restored into a
//    fresh model continues bit-identically through the failure.
//  * A free-body deck under the default bodyScheme monolithic runs staggered with a note; a
//    Point3 body, a finite-EI line on a free body and EXTERNAL LOADS on a Coupled body are
//    refused by name and deck line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_checkpoint.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

std::filesystem::path shared_deck(const std::string& name) {
  return std::filesystem::path(CABLEDYN_SHARED_DIR) / "cabledyn_decks/examples" / name;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The deck with its OPTIONS value of `key` and its FAILURE row replaced.
std::filesystem::path variant(const std::string& name, const std::string& tag, double t_max,
                              const std::string& failure_row) {
  std::string text = read_text(shared_deck(name));
  text = std::regex_replace(text, std::regex(R"(\n1800\.0 +TMax)"), "\n" + std::to_string(t_max) + " TMax");
  text = std::regex_replace(text, std::regex(R"(\n1 +P1 +1 +[0-9.e+]+ +[0-9.e+]+\n)"), "\n" + failure_row + "\n");
  const std::filesystem::path dir = test::scratch_dir("als_" + tag);
  std::ofstream(dir / name) << text;
  return dir / name;
}

void march(Model& model, double t_end) {
  const double dt = *model.spec().clock.dt;
  while (model.time() < t_end - 0.5 * dt) model.advance(dt);
}

TEST(Rigid6Deck, TimeTriggeredLineBreakDetachesAndTheEndFalls) {
  if (!std::filesystem::exists(shared_deck("als_volturnus_line_break_time.dat"))) GTEST_SKIP() << "no shared decks";
  const deck::Deck deck = deck::read_deck(variant("als_volturnus_line_break_time.dat", "time", 6.0, "1 P1 1 2.0 0"));
  MessageSink messages;
  Model model(deck_to_spec(deck), &messages);
  model.solve_statics();
  model.start_dynamics();
  const Eigen::Vector3d start = model.bodies()[0].motion.position;
  // The EXTERNAL LOADS thrust toward 60 deg offsets the static pose that way.
  EXPECT_GT(start.x(), 1.0);
  EXPECT_GT(start.y(), 1.0);
  march(model, 6.0);
  ASSERT_EQ(model.failure_events().size(), 1u);
  EXPECT_NEAR(model.failure_events()[0].time, 2.0, 1e-9);
  EXPECT_FALSE(model.failure_events()[0].by_tension);
  const int reserve = model.point_index(model.failure_events()[0].reserve_point);
  const Eigen::Vector3d end = model.points()[reserve].motion.position;
  const Eigen::Vector3d fairlead = model.points()[model.point_index(1)].motion.position;
  EXPECT_LT(end.z(), fairlead.z() - 1.0) << "the detached end falls";
  EXPECT_TRUE(model.bodies()[0].motion.position.allFinite());
  EXPECT_NEAR(model.time(), 6.0, 1e-9);
}

TEST(Rigid6Deck, TensionTriggeredLineBreakFiresByTension) {
  if (!std::filesystem::exists(shared_deck("als_volturnus_line_break_tension.dat"))) GTEST_SKIP() << "no shared decks";
  // Line 1's static fairlead tension, then a copy whose FailTen lies just below it.
  double tension = 0.0;
  {
    Model statics(deck_to_spec(deck::read_deck(variant("als_volturnus_line_break_tension.dat", "probe", 0.1,
                                                       "1 P1 1 0 3.0e6"))));
    statics.solve_statics();
    tension = statics.lines()[0].end_force.head<3>().norm();
  }
  std::ostringstream row;
  row.precision(12);
  row << "1 P1 1 0 " << 0.97 * tension;
  Model model(deck_to_spec(deck::read_deck(variant("als_volturnus_line_break_tension.dat", "tension", 0.5, row.str()))));
  model.solve_statics();
  model.start_dynamics();
  march(model, 0.5);
  ASSERT_EQ(model.failure_events().size(), 1u);
  EXPECT_TRUE(model.failure_events()[0].by_tension);
  EXPECT_NEAR(model.failure_events()[0].time, 0.05, 1e-9);
}

TEST(Rigid6Deck, CheckpointBeforeTheBreakContinuesBitIdentically) {
  if (!std::filesystem::exists(shared_deck("als_volturnus_line_break_time.dat"))) GTEST_SKIP() << "no shared decks";
  const deck::Deck deck = deck::read_deck(variant("als_volturnus_line_break_time.dat", "restart", 2.0, "1 P1 1 1.0 0"));
  Model original(deck_to_spec(deck));
  original.solve_statics();
  original.start_dynamics();
  march(original, 0.5);
  const std::vector<std::uint8_t> record = save_state(original);
  EXPECT_EQ(record[4], 6u);  // format 6
  march(original, 2.0);
  Model restored(deck_to_spec(deck));
  restored.solve_statics();
  restored.start_dynamics();
  restore_state(restored, record);
  EXPECT_NEAR(restored.time(), 0.5, 1e-12);
  march(restored, 2.0);
  ASSERT_EQ(restored.failure_events().size(), 1u);
  EXPECT_EQ(save_state(restored), save_state(original));
  EXPECT_EQ(restored.bodies()[0].motion.position, original.bodies()[0].motion.position);
}

constexpr const char* kSmallDeck =
    "Rigid6 deck\n"
    "--------------------- LINE TYPES ---------------------\n"
    "TypeName Diam MassDenInAir EA BA EI Cd_n Cd_t Ca_n Ca_t\n"
    "(-) (m) (kg/m) (N) (N-s) (N-m^2) (-) (-) (-) (-)\n"
    "chain 0.1 100.0 5.0e8 -1.0 0.0 1.2 0.5 1.0 0.0\n"
    "cable 0.1 30.0 5.0e8 -1.0 1.0e4 1.2 0.5 1.0 0.0\n"
    "--------------------- BODIES ---------------------\n"
    "ID Type X Y Z Roll Pitch Yaw Mass Vol C33 C44 C55 CdA Ca Ixx Iyy Izz\n"
    "(-) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m3) (N/m) (Nm/rad) (Nm/rad) (m2) (-) (kgm2) (kgm2) (kgm2)\n"
    "@BODY@\n"
    "@LOADS@"
    "--------------------- POINTS ---------------------\n"
    "ID Type X Y Z\n(-) (-) (m) (m) (m)\n"
    "1 Body1 5.0 0.0 -2.0\n"
    "2 Fixed 100.0 0.0 -60.0\n"
    "--------------------- LINES ---------------------\n"
    "ID NodeA NodeB Outputs\n(-) (-) (-) (-)\n1 1 2 -\n"
    "--------------------- SECTIONS ---------------------\n"
    "LineID LineType Length NumSegs\n(-) (-) (m) (-)\n1 @TYPE@ 115.0 20\n"
    "--------------------- OPTIONS ---------------------\n"
    "100.0 WtrDpth\n0.05 dtM\n0.2 TMax\n";

std::string small_deck(const std::string& body, const std::string& type = "chain", const std::string& loads = "") {
  std::string text = kSmallDeck;
  text = std::regex_replace(text, std::regex("@BODY@"), body);
  text = std::regex_replace(text, std::regex("@TYPE@"), type);
  return std::regex_replace(text, std::regex("@LOADS@"), loads);
}

deck::Deck read_small(const std::string& text, const std::string& tag) {
  const std::filesystem::path dir = test::scratch_dir("small_" + tag);
  std::ofstream(dir / "deck.dat") << text;
  return deck::read_deck(dir / "deck.dat");
}

constexpr const char* kFreeBody = "1 Rigid6 0 0 -3 0 0 0 2.0e5 240 4.0e6 1.0e8 1.0e8 10 0.5 5e6 5e6 5e6";

TEST(Rigid6Deck, DefaultMonolithicSchemeRunsStaggeredWithANote) {
  MessageSink messages;
  // bodyIC deck: a body on one line has a neutral sway-yaw mode its static solve refuses.
  Model model(deck_to_spec(read_small(small_deck(kFreeBody) + "deck bodyIC\n", "note")), &messages);
  model.solve_statics();
  model.start_dynamics();
  model.advance(0.05);
  bool noted = false;
  for (const Message& message : messages.messages())
    noted = noted || message.text.find("monolithic body scheme is not built") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_TRUE(model.has_free_bodies());
}

void expect_refused(const deck::Deck& deck, const std::string& words) {
  try {
    deck_to_spec(deck);
    FAIL() << "accepted: " << words;
  } catch (const deck::DeckError& error) {
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("deck line "), std::string::npos) << error.what();
  }
}

TEST(Rigid6Deck, UnbuiltFreeBodyConstructsAreRefusedByName) {
  expect_refused(read_small(small_deck("1 Point3 0 0 -3 0 0 0 2.0e5 240 5.0e3 0 0 10 0.5"), "point3"),
                 "Point3 BODY 1 has C33");
  expect_refused(read_small(small_deck(kFreeBody, "cable"), "cable"), "finite-EI LINE 1 on the free Rigid6 BODY 1");
  const std::string loads =
      "--------------------- EXTERNAL LOADS ---------------------\n"
      "ID Object CSys Force Blin Bquad\n(-) (-) (-) (N) (N-s/m) (N-s2/m2)\n"
      "1 Body1 G 1.0e5|0|0 0 0\n";
  expect_refused(read_small(small_deck("1 Coupled 0 0 -3 0 0 0 2.0e5 240 0 0 0 10 0.5", "chain", loads), "coupled"),
                 "EXTERNAL LOADS 1 on Body1");
}

}  // namespace
}  // namespace cabledyn::model
