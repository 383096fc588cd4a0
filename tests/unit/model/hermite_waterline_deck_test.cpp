// A finite-EI cable that pierces the free surface through the deck and the model (the route
// `cabledyn <deck> <root>` takes): the original's Gulf of Mexico lazy-wave deck on a coarse mesh
// with its hang-off raised 3 m above the still water. Its statics converge with the top of the
// cable dry, a held march in still water keeps the static tensions, and a march in Airy waves
// (whose elevation moves the waterline along the cable) converges. Verification of the route,
// in the unit tier because it reads the shared decks (CABLEDYN_SHARED_DIR).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

std::filesystem::path shared_deck(const char* name) {
  return std::filesystem::path(CABLEDYN_SHARED_DIR) / "cabledyn_decks/examples" / name;
}

// The Gulf of Mexico deck, coarse (64 elements), its hang-off at z = +3 m, with extra edits.
std::filesystem::path raised_hang_off(const std::string& name, std::vector<std::pair<std::string, std::string>> edits) {
  edits.insert(edits.end(), {{"1       bare      68.114   448", "1       bare      68.114   28"},
                             {"1       buoy      50.000   320", "1       buoy      50.000   20"},
                             {"1       bare      52.101   256", "1       bare      52.101   16"},
                             {"\"Curv1N383\"", "\"Curv1N25\""},
                             {"\"BendMom1N383\"", "\"BendMom1N25\""},
                             {"1   Coupled  5.0     0.0  -14.0", "1   Coupled  5.0     0.0  3.0"}});
  std::ifstream in(shared_deck("lozon_gomex80_power_cable.dat"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const std::filesystem::path path = test::scratch_dir("hermite_waterline") / (name + ".dat");
  std::ofstream(path) << text;
  return path;
}

// Elements of the model's cable with a waterline crossing at its committed state (still water).
int piercing_elements(const HermiteLineResult& cable) {
  line::HermiteStaticOptions options;
  options.buoyancy_recovery = true;
  int count = 0;
  for (int e = 0; e < cable.line->element_count(); ++e)
    count += cable.line->element_waterline(cable.state->q, e, options).crossings > 0;
  return count;
}

TEST(HermiteWaterlineDeck, CableHungFromAboveTheSurfaceSolvesAndStaysAtRest) {
  if (!std::filesystem::exists(shared_deck("lozon_gomex80_power_cable.dat"))) GTEST_SKIP() << "no shared decks";
  Model model(deck_to_spec(deck::read_deck(raised_hang_off("still", {}))));
  model.solve_statics();
  const HermiteLineResult& cable = model.hermite_lines().front();
  EXPECT_EQ(piercing_elements(cable), 1);
  // The hang-off carries more than the submerged deck's 9.32 kN: its top 3 m are dry and the
  // line hangs 17 m higher.
  const double tension = cable.end_force.head<3>().norm();
  EXPECT_GT(tension, 9320.0);
  EXPECT_TRUE(std::isfinite(tension));
  model.start_dynamics();
  for (int step = 0; step < 40; ++step) model.advance(0.05);
  EXPECT_NEAR(model.hermite_lines().front().end_force.head<3>().norm(), tension, 1e-6 * tension);
  RecordProperty("FairTen1_N", std::to_string(tension));
}

TEST(HermiteWaterlineDeck, CableHungFromAboveTheSurfaceRunsInWaves) {
  if (!std::filesystem::exists(shared_deck("lozon_gomex80_power_cable.dat"))) GTEST_SKIP() << "no shared decks";
  Model model(deck_to_spec(deck::read_deck(
      raised_hang_off("waves", {{"none      waves", "airy 2.0 8.0 0.0 waves"}}))));
  model.solve_statics();
  const double tension = model.hermite_lines().front().end_force.head<3>().norm();
  model.start_dynamics();
  double low = tension, high = tension;
  for (int step = 0; step < 160; ++step) {  // one period of the 8 s wave
    model.advance(0.05);
    const double now = model.hermite_lines().front().end_force.head<3>().norm();
    low = std::min(low, now);
    high = std::max(high, now);
  }
  EXPECT_NEAR(model.time(), 8.0, 1e-9);
  // The wave moves the waterline over the top element and loads the cable: the tension swings.
  EXPECT_LT(low, tension);
  EXPECT_GT(high, tension);
  RecordProperty("tension_range_N", std::to_string(low) + " .. " + std::to_string(high));
}

}  // namespace
}  // namespace cabledyn::model
