// Unit: which scheme advances a deck's free points (docs/points.md "Which scheme runs"):
// bodyScheme chooses on a standalone deck (monolithic by default), the coupled routes run the
// staggered scheme and note an explicit bodyScheme monolithic they override by its deck line;
// the original's Connect-point deck holds its static balance on the staggered scheme.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"

namespace cabledyn::model {
namespace {

// The original's connect_weighted_point.dat with `option` added as the first OPTIONS row.
std::string connect_deck(const std::string& option) {
  const std::filesystem::path path =
      std::filesystem::path(CABLEDYN_SHARED_DIR) / "cabledyn_decks/examples/connect_weighted_point.dat";
  std::ifstream in(path);
  if (!in) return {};
  std::stringstream text;
  text << in.rdbuf();
  std::string deck = text.str();
  const std::size_t options = deck.find('\n', deck.find("--- OPTIONS ---"));
  if (!option.empty()) deck.insert(options + 1, option + "\n");
  return deck;
}

TEST(PointSchemeDeck, BodySchemeChoosesStandaloneAndCoupledRoutesRunStaggered) {
  const std::string plain = connect_deck("");
  if (plain.empty()) GTEST_SKIP() << "shared decks not found";
  const deck::Deck by_default = deck::parse_deck(plain, "connect.dat");
  EXPECT_EQ(deck_to_spec(by_default).point_scheme.scheme, PointScheme::kMonolithic);
  EXPECT_EQ(point_scheme_for(by_default, true).scheme, PointScheme::kStaggered);
  EXPECT_TRUE(point_scheme_for(by_default, true).note.empty());  // nothing asked, nothing overridden

  const deck::Deck staggered = deck::parse_deck(connect_deck("staggered bodyScheme"), "connect.dat");
  EXPECT_EQ(deck_to_spec(staggered).point_scheme.scheme, PointScheme::kStaggered);
  EXPECT_TRUE(deck_to_spec(staggered).point_scheme.note.empty());

  const deck::Deck monolithic = deck::parse_deck(connect_deck("monolithic bodyScheme"), "connect.dat");
  EXPECT_EQ(deck_to_spec(monolithic).point_scheme.scheme, PointScheme::kMonolithic);
  EXPECT_TRUE(deck_to_spec(monolithic).point_scheme.note.empty());
  const PointSchemeChoice coupled = point_scheme_for(monolithic, true);
  EXPECT_EQ(coupled.scheme, PointScheme::kStaggered);
  const std::string expected = "deck line " + std::to_string(monolithic.options.body_scheme.line) +
                               ": bodyScheme monolithic is overridden: a coupled route";
  EXPECT_EQ(coupled.note.rfind(expected, 0), 0u) << coupled.note;
}

TEST(PointSchemeDeck, WeightedConnectPointHoldsItsBalanceOnTheStaggeredScheme) {
  const std::string text = connect_deck("staggered bodyScheme");
  if (text.empty()) GTEST_SKIP() << "shared decks not found";
  Model model(deck_to_spec(deck::parse_deck(text, "connect.dat")));
  model.solve_statics();
  model.start_dynamics();
  const int connect = model.point_index(2);
  const Eigen::Vector3d start = model.points()[connect].motion.position;
  for (int step = 0; step < 200; ++step) model.advance(0.01);  // the deck's 2 s at its dtM
  const double drift = (model.points()[connect].motion.position - start).norm();
  std::printf("staggered connect deck: drift over 2 s %.3e m\n", drift);
  EXPECT_LT(drift, 1e-6);
}

}  // namespace
}  // namespace cabledyn::model
