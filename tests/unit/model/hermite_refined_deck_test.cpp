// A finite-EI deck whose static solve leaves the deck mesh, through deck_to_spec and the model:
// the refined mesh is the line's mesh for the outputs and the dynamics (its node count in the
// channel catalog, the channels, the node and element tables, a march from it), and the
// original's Lozon decks give the same equilibrium with `sequenced cable_statics` as with the
// default route (the spec: positions within 2e-5 m, curvature within 1e-6 1/m).
// Verification, in the unit tier because it reads the shared decks (CABLEDYN_SHARED_DIR).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/io/channels.hpp"
#include "cabledyn_core/line/hermite_element_extrema.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_outputs.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

std::filesystem::path shared_deck(const std::string& name) {
  return std::filesystem::path(CABLEDYN_SHARED_DIR) / "cabledyn_decks/examples" / name;
}

// The shared deck with text edits, written to this test's scratch folder.
std::filesystem::path variant(const std::string& deck, const std::string& name,
                              const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(shared_deck(deck));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const std::filesystem::path path = test::scratch_dir("hermite_refined") / (name + ".dat");
  std::ofstream(path) << text;
  return path;
}

std::vector<io::ChannelSpec> channels_of(const deck::Deck& deck, const Model& model) {
  std::vector<io::ChannelToken> tokens;
  for (const deck::OutputChannel& channel : deck.outputs) tokens.push_back({channel.name, channel.line});
  return io::parse_channels(tokens, output_catalog(model));
}

std::vector<std::pair<std::string, std::string>> gomex80_mesh(int bare_a, int buoy, int bare_b, int node) {
  std::string channel = "N";
  channel += std::to_string(node);
  channel += '"';
  return {{"1       bare      68.114   448", "1       bare      68.114   " + std::to_string(bare_a)},
          {"1       buoy      50.000   320", "1       buoy      50.000   " + std::to_string(buoy)},
          {"1       bare      52.101   256", "1       bare      52.101   " + std::to_string(bare_b)},
          {"N383\"", channel},
          {"N383\"", channel}};
}

TEST(HermiteRefinedDeck, RefinedMeshIsTheLinesMeshForOutputsAndDynamics) {
  if (!std::filesystem::exists(shared_deck("lozon_gomex80_power_cable.dat"))) GTEST_SKIP() << "no shared decks";
  // 4 / 3 / 3 elements (17 m against a 5 m bending length): the statics refine 8 times.
  const deck::Deck coarse_deck =
      deck::read_deck(variant("lozon_gomex80_power_cable.dat", "coarse", gomex80_mesh(4, 3, 3, 6)));
  MessageSink messages;
  Model model(deck_to_spec(coarse_deck), &messages);
  // The deck's channels are checked against the deck mesh (11 nodes) before the statics.
  const std::vector<io::ChannelSpec> channels = channels_of(coarse_deck, model);
  model.solve_statics();
  const HermiteLineResult& cable = model.hermite_lines().front();
  ASSERT_EQ(cable.line->element_count(), 80);
  EXPECT_EQ(cable.positions.size(), 3 * 81);
  EXPECT_EQ(cable.node_curvature.size(), 81u);
  EXPECT_EQ(node_tensions(cable).size(), 81u);
  EXPECT_EQ(line::hermite_element_extrema(*cable.line, cable.state->q).size(), 80u);
  const io::OutputCatalog catalog = output_catalog(model);
  ASSERT_EQ(catalog.lines.size(), 1u);
  EXPECT_EQ(catalog.lines.front().node_count, 81);
  bool reported = false;
  for (const Message& message : messages.messages())
    reported |= message.text.find("line 1: finite-EI statics on a remeshed line of 80 elements") != std::string::npos;
  EXPECT_TRUE(reported);

  // The same deck given the refined mesh directly: the same equilibrium, node for node, and
  // the channel Curv1N6 names the node of that number on the refined mesh.
  const deck::Deck fine_deck =
      deck::read_deck(variant("lozon_gomex80_power_cable.dat", "fine", gomex80_mesh(32, 24, 24, 6)));
  Model fine(deck_to_spec(fine_deck));
  fine.solve_statics();
  const std::vector<io::ChannelSpec> fine_channels = channels_of(fine_deck, fine);
  const HermiteLineResult& direct = fine.hermite_lines().front();
  ASSERT_EQ(direct.positions.size(), cable.positions.size());
  EXPECT_LT((direct.positions - cable.positions).cwiseAbs().maxCoeff(), 2e-5);
  for (std::size_t c = 0; c < channels.size(); ++c)
    EXPECT_NEAR(channel_value(model, channels[c]), channel_value(fine, fine_channels[c]),
                1e-6 * std::max(1.0, std::abs(channel_value(fine, fine_channels[c]))))
        << channels[c].token;

  // The march runs on the refined mesh and stays at rest (held ends, still water).
  model.start_dynamics();
  const double start_tension = cable.end_force.head<3>().norm();
  for (int step = 0; step < 4; ++step) model.advance(0.05);
  EXPECT_EQ(model.hermite_lines().front().line->element_count(), 80);
  EXPECT_NEAR(model.hermite_lines().front().end_force.head<3>().norm(), start_tension, 1e-5 * start_tension);
}

TEST(HermiteRefinedDeck, LozonDecksGiveTheSameEquilibriumSequencedOrByContinuation) {
  for (const char* name : {"lozon_gomex80_power_cable.dat", "lozon_gomaine200_power_cable.dat",
                           "lozon_humboldt800_power_cable.dat"}) {
    if (!std::filesystem::exists(shared_deck(name))) GTEST_SKIP() << "no shared decks";
    std::ifstream in(shared_deck(name));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t header = text.find("OPTIONS ---");
    ASSERT_NE(header, std::string::npos);
    const std::string header_line = text.substr(header, text.find('\n', header) + 1 - header);
    const std::filesystem::path sequenced_path =
        variant(name, std::string("sequenced_") + name, {{header_line, header_line + "sequenced cable_statics\n"}});
    Model continuation(deck_to_spec(deck::read_deck(shared_deck(name))));
    continuation.solve_statics();
    Model sequenced(deck_to_spec(deck::read_deck(sequenced_path)));
    sequenced.solve_statics();
    const HermiteLineResult& a = continuation.hermite_lines().front();
    const HermiteLineResult& b = sequenced.hermite_lines().front();
    ASSERT_EQ(a.positions.size(), b.positions.size()) << name;
    double position_gap = 0.0, curvature_gap = 0.0;
    for (Eigen::Index i = 0; i < a.positions.size() / 3; ++i)
      position_gap = std::max(position_gap, (a.positions.segment<3>(3 * i) - b.positions.segment<3>(3 * i)).norm());
    for (std::size_t i = 0; i < a.node_curvature.size(); ++i)
      curvature_gap = std::max(curvature_gap, std::abs(a.node_curvature[i] - b.node_curvature[i]));
    std::cout << name << ": sequenced vs continuation: positions " << position_gap << " m, curvature "
              << curvature_gap << " 1/m, FairTen " << a.end_force.head<3>().norm() << " / "
              << b.end_force.head<3>().norm() << " N\n";
    EXPECT_LT(position_gap, 2e-5) << name;
    EXPECT_LT(curvature_gap, 1e-6) << name;
  }
}

}  // namespace
}  // namespace cabledyn::model
