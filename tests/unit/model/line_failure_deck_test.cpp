// Unit: FAILURE rows through deck_to_spec and the model (docs/line_failure.md): the spec rows,
// the reserve point ids and channels, bodyScheme staggered, the refusals by name (a vessel), the
// original's Rigid6 line-break decks converting with their free body, and the model's own errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/io/channels.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_outputs.hpp"

namespace cabledyn::model {
namespace {

std::string deck_text(const std::string& failure_rows, const std::string& extra_options = "") {
  return R"(--------------------- CableDyn Input File ------------------------------------
a buoy on three lines, line 1 failing
--------------------- LINE TYPES ---------------------------------------
TypeName   Diam     MassDenInAir   EA         BA/-zeta   EI       Cd_n  Cd_t  Ca_n  Ca_t
(-)        (m)      (kg/m)         (N)        (N-s/-)    (N-m^2)  (-)   (-)   (-)   (-)
wire       0.08     30.0           5.0e8      -0.8       0.0      1.2   0.2   1.0   0.0
--------------------- POINTS -------------------------------------------
ID    Type      X        Y         Z         Mass    Vol    CdA    Ca
(-)   (-)       (m)      (m)       (m)       (kg)    (m^3)  (m^2)  (-)
1     Fixed     60.0     0.0       -100.0    0       0      0      0
2     Fixed     -30.0    51.9615   -100.0    0       0      0      0
3     Fixed     -30.0    -51.9615  -100.0    0       0      0      0
4     Free      0.0      0.0       -42.0     5000    20     30     1
--------------------- LINES --------------------------------------------
ID    NodeA   NodeB   Outputs
(-)   (-)     (-)     (-)
1     4       1       -
2     4       2       -
3     4       3       -
--------------------- SECTIONS -----------------------------------------
LineID   LineType   Length   NumSegs
(-)      (-)        (m)      (-)
1        wire       84.0     12
2        wire       84.0     12
3        wire       84.0     12
--------------------- FAILURE ------------------------------------------
FailID  Point  Line(s)  FailTime  FailTen
(-)     (-)    (-)      (s)       (N)
)" + failure_rows +
         R"(--------------------- OPTIONS ------------------------------------------
100.0        WtrDpth   - Water depth (m)
0.1          dtM       - time step (s)
2.0          TMax      - duration (s)
)" + extra_options +
         R"(--------------------- OUTPUTS ------------------------------------------
"FairTen1"
"Point6pz"
--------------------- need this line -----------------------------------
)";
}

TEST(LineFailureDeck, RowsReachTheSpecAndTheReservePointsGetTheirIds) {
  const deck::Deck deck = deck::parse_deck(deck_text("1       P4     1        1.0       0\n"
                                                     "2       4      2,3      0         1.0e9\n"),
                                           "failure.dat");
  const ModelSpec spec = deck_to_spec(deck);
  ASSERT_EQ(spec.failures.size(), 2u);
  EXPECT_EQ(spec.failures[0].point, 4);
  EXPECT_EQ(spec.failures[0].lines, std::vector<int>{1});
  EXPECT_EQ(spec.failures[0].time, 1.0);
  EXPECT_EQ(spec.failures[1].lines, (std::vector<int>{2, 3}));
  EXPECT_EQ(spec.failures[1].tension, 1.0e9);
  Model model(spec);
  ASSERT_EQ(model.points().size(), 6u);
  EXPECT_EQ(model.points()[4].id, 5);  // largest point id 4 + row number
  EXPECT_EQ(model.points()[5].id, 6);
  // Point<reserve> channels name the reserve points (Point6pz in the deck's OUTPUTS).
  std::vector<io::ChannelToken> tokens;
  for (const deck::OutputChannel& channel : deck.outputs) tokens.push_back({channel.name, channel.line});
  EXPECT_NO_THROW(require_evaluable(io::parse_channels(tokens, output_catalog(model))));
  model.solve_statics();
  model.start_dynamics();
  // Unused, a reserve point sits on its failing point.
  EXPECT_EQ(model.points()[5].motion.position, model.points()[3].motion.position);
  for (int k = 0; k < 10; ++k) model.advance(0.1);
  ASSERT_EQ(model.failure_events().size(), 1u);
  EXPECT_NEAR(model.failure_events()[0].time, 1.0, 1e-12);
  const std::string text = failure_event_text(model.failure_events()[0]);
  EXPECT_EQ(text.rfind("CableDyn: FAILURE 1 triggered at t = 1.0000 s, detaching line end(s) onto reserve point 5: "
                       "line 1 End A from point 4 at tension ",
                       0),
            0u)
      << text;
  EXPECT_NE(text.find("(FailTime reached)"), std::string::npos) << text;
}

// bodyScheme staggered runs FAILURE decks on the staggered scheme (docs/points.md); the default
// stays monolithic.
TEST(LineFailureDeck, BodySchemeStaggeredRunsFailureDecks) {
  const std::string row = "1       P4     1        1.0       0\n";
  EXPECT_EQ(deck_to_spec(deck::parse_deck(deck_text(row), "failure.dat")).point_scheme, PointScheme::kMonolithic);
  EXPECT_EQ(deck_to_spec(deck::parse_deck(deck_text(row, "staggered bodyScheme\n"), "failure.dat")).point_scheme,
            PointScheme::kStaggered);
  // Without deck Free points the reserve points alone make it a free-point deck; it runs.
  std::string held = deck_text(row, "staggered bodyScheme\n");
  const std::string free_row = "4     Free      0.0      0.0       -42.0     5000    20     30     1";
  held.replace(held.find(free_row), free_row.size(),
               "4     Fixed     0.0      0.0       -42.0     0       0      0      0");
  Model model(deck_to_spec(deck::parse_deck(held, "failure.dat")));
  model.solve_statics();
  model.start_dynamics();
  for (int k = 0; k < 15; ++k) model.advance(0.1);
  ASSERT_EQ(model.failure_events().size(), 1u);
  EXPECT_TRUE(model.points()[4].motion.position.allFinite());
}

TEST(LineFailureDeck, OriginalRigid6LineBreakDecksConvertWithTheirFreeBody) {
  // They run since free Rigid6 bodies landed (tests/unit/model/rigid_body_deck_test.cpp).
  for (const char* name : {"als_volturnus_line_break_time.dat", "als_volturnus_line_break_tension.dat"}) {
    const std::filesystem::path path = std::filesystem::path(CABLEDYN_SHARED_DIR) / "cabledyn_decks/examples" / name;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared decks not found: " << path;
    const ModelSpec spec = deck_to_spec(deck::read_deck(path));
    ASSERT_EQ(spec.bodies.size(), 1u) << name;
    EXPECT_TRUE(spec.bodies[0].free.has_value()) << name;
    EXPECT_EQ(spec.failures.size(), 1u) << name;
  }
}

TEST(LineFailureDeck, TheModelNamesABadRow) {
  const ModelSpec good = deck_to_spec(deck::parse_deck(deck_text("1       P4     1        1.0       0\n"), "f.dat"));
  const auto message = [](ModelSpec spec) {
    try {
      Model model(std::move(spec));
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  ModelSpec not_attached = good;
  not_attached.failures[0].point = 1;
  not_attached.failures[0].lines = {2};
  EXPECT_NE(message(not_attached).find("FAILURE 1: Line(s) lists line 2, which is not attached to point 1"),
            std::string::npos)
      << message(not_attached);
  ModelSpec no_trigger = good;
  no_trigger.failures[0].time = 0.0;
  EXPECT_NE(message(no_trigger).find("FAILURE 1: triggers need FailTime > 0 or FailTen > 0"), std::string::npos)
      << message(no_trigger);
  // A massless Free point whose every line can fail would have nothing to move it.
  ModelSpec stripped = good;
  stripped.points[3].params.mass = 0.0;
  stripped.failures[0].lines = {1, 2, 3};
  EXPECT_NE(message(stripped).find("point 4: Mass must be positive"), std::string::npos) << message(stripped);
  // The same point keeping a line is fine.
  stripped.failures[0].lines = {1, 2};
  EXPECT_EQ(message(stripped), "(no error)");
}

}  // namespace
}  // namespace cabledyn::model
