// Unit: which scheme advances a deck's free points (docs/points.md "Which scheme runs"):
// bodyScheme chooses (monolithic by default), and the original's Connect-point deck holds its
// static balance on the staggered scheme.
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

TEST(PointSchemeDeck, BodySchemeChoosesTheScheme) {
  const std::string plain = connect_deck("");
  if (plain.empty()) GTEST_SKIP() << "shared decks not found";
  EXPECT_EQ(deck_to_spec(deck::parse_deck(plain, "connect.dat")).point_scheme, PointScheme::kMonolithic);
  EXPECT_EQ(deck_to_spec(deck::parse_deck(connect_deck("staggered bodyScheme"), "connect.dat")).point_scheme,
            PointScheme::kStaggered);
  EXPECT_EQ(deck_to_spec(deck::parse_deck(connect_deck("monolithic bodyScheme"), "connect.dat")).point_scheme,
            PointScheme::kMonolithic);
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
