// Seabed friction on finite-EI lines through decks, deck_to_spec and the model (unit tier: it
// reads the shared decks, CABLEDYN_SHARED_DIR). spec "Seabed contact".
//  * The original's IEA-15MW mixed deck (three chains and a touchdown power cable, frictionMu
//    0.35), refused for its friction before, runs: its statics, and a held run of 1 s in which
//    every fairlead and anchor tension keeps its static value (the springs start at rest on the
//    static nodes, so the static state is a rest state of the march).
//  * The Gulf of Mexico heave deck with frictionMu 0.5 slides its touchdown; a checkpoint taken
//    mid-slide and restored into a fresh model continues bit-identically (the anchors are in
//    the record).
//  * Friction with a deck current is refused by name (the statics would need the capped
//    springs from the laid shape), beside the refusal of the current itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/motion_file.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_checkpoint.hpp"
#include "support/motion_samples.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

std::filesystem::path examples() { return std::filesystem::path(CABLEDYN_SHARED_DIR) / "cabledyn_decks/examples"; }

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A copy of a shared deck with regex edits, written to a scratch directory.
std::filesystem::path variant(const std::string& name, const std::string& tag,
                              const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = read_text(examples() / name);
  for (const auto& [pattern, replacement] : edits) {
    const std::string edited = std::regex_replace(text, std::regex(pattern), replacement);
    EXPECT_NE(edited, text) << "the edit " << pattern << " matched nothing";
    text = edited;
  }
  const std::filesystem::path path = test::scratch_dir("hfriction_" + tag) / name;
  std::ofstream(path) << text;
  return path;
}

std::vector<MotionSample> motion_of(const deck::Deck& deck) { return test::motion_samples(deck); }

void march(Model& model, double t_end) {
  const double dt = *model.spec().clock.dt;
  while (model.time() < t_end - 0.5 * dt) model.advance(dt);
}

std::string refusal(const std::filesystem::path& path) {
  try {
    (void)deck_to_spec(deck::read_deck(path));
  } catch (const Error& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(HermiteFrictionDeck, MixedIeaDeckRunsAndAHeldRunKeepsItsStaticTensions) {
  if (!std::filesystem::exists(examples() / "iea15mw_umaine_mixed_cabledyn.dat")) GTEST_SKIP() << "no shared decks";
  EXPECT_EQ(refusal(examples() / "iea15mw_umaine_mixed_cabledyn.dat"), "(accepted)");
  const std::filesystem::path deck_path =
      variant("iea15mw_umaine_mixed_cabledyn.dat", "iea_held", {{R"(\n0\.0 +TMax)", "\n1.0 TMax"}});
  Model model(deck_to_spec(deck::read_deck(deck_path)));
  ASSERT_EQ(model.hermite_lines().size(), 1u);
  ASSERT_TRUE(model.hermite_lines()[0].line->has_friction());
  model.solve_statics();
  const Eigen::Matrix<double, 6, 1> cable_static = model.hermite_lines()[0].end_force;
  std::vector<Eigen::Matrix<double, 6, 1>> chain_static;
  for (const LineResult& line : model.lines()) chain_static.push_back(line.end_force);
  model.start_dynamics();
  march(model, 1.0);
  const HermiteLineResult& cable = model.hermite_lines()[0];
  // The cable's touchdown lies on the seabed with friction: its anchors are at rest on the
  // static nodes and stay there (nothing slides in a held run).
  const Model::HermiteMemory memory = model.hermite_memory(0);
  ASSERT_EQ(memory.state.friction_anchors.size(), 2 * cable.line->node_count());
  int grounded = 0;
  for (int i = 0; i < cable.line->node_count(); ++i)
    if (cable.static_positions[3 * i + 2] < -199.9) ++grounded;
  EXPECT_GT(grounded, 10) << "the cable has a laid part";
  double anchor_shift = 0.0;
  for (int i = 0; i < cable.line->node_count(); ++i)
    anchor_shift = std::max(anchor_shift, (memory.state.friction_anchors.segment<2>(2 * i) -
                                           Eigen::Vector2d(cable.static_positions[3 * i], cable.static_positions[3 * i + 1]))
                                              .norm());
  const double fairlead = cable_static.head<3>().norm(), anchor = cable_static.tail<3>().norm();
  const double fairlead_drift = std::abs(cable.end_force.head<3>().norm() - fairlead) / fairlead;
  const double anchor_drift = std::abs(cable.end_force.tail<3>().norm() - anchor) / fairlead;
  std::printf("IEA mixed held 1 s: cable fairlead %.4f N (drift %.2e), anchor %.4f N (drift %.2e of the fairlead), "
              "anchor shift %.2e m, %d grounded nodes\n",
              cable.end_force.head<3>().norm(), fairlead_drift, cable.end_force.tail<3>().norm(), anchor_drift,
              anchor_shift, grounded);
  // Tolerance: the march starts from the static solve, whose residual tolerance is 1e-6 of its
  // force scale; the held state may settle by that much and no more.
  EXPECT_LT(fairlead_drift, 1e-5);
  EXPECT_LT(anchor_drift, 1e-5);
  EXPECT_LT(anchor_shift, 1e-6);
  for (std::size_t k = 0; k < chain_static.size(); ++k)
    EXPECT_LT((model.lines()[k].end_force - chain_static[k]).norm(), 1e-5 * chain_static[k].head<3>().norm())
        << "chain " << k + 1;
}

TEST(HermiteFrictionDeck, CheckpointMidSlideContinuesBitIdentically) {
  if (!std::filesystem::exists(examples() / "lozon_gomex80_power_cable_motion.dat")) GTEST_SKIP() << "no shared decks";
  const std::string data = (examples() / "data/lozon/").string();
  const std::filesystem::path deck_path =
      variant("lozon_gomex80_power_cable_motion.dat", "restart",
              {{R"(\nnone +frictionMu)", "\n0.5 frictionMu"}, {R"(\ndata/lozon/)", "\n" + data}});
  const deck::Deck deck = deck::read_deck(deck_path);
  auto make = [&] {
    ModelSpec spec = deck_to_spec(deck, motion_of(deck));
    // As the C ABI's aggregate route: every step depends on the committed state alone.
    spec.hermite.reuse_factor_across_steps = false;
    return spec;
  };
  Model original(make());
  original.solve_statics();
  original.start_dynamics();
  const Eigen::VectorXd rest = original.hermite_memory(0).state.friction_anchors;
  march(original, 15.0);
  const Eigen::VectorXd before = original.hermite_memory(0).state.friction_anchors;
  original.advance(*original.spec().clock.dt);
  const Eigen::VectorXd after = original.hermite_memory(0).state.friction_anchors;
  // Mid-slide: the anchors left their rest and some moved in the last step.
  EXPECT_GT((before - rest).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_GT((after - before).cwiseAbs().maxCoeff(), 0.0) << "some node slides at the checkpoint";
  const std::vector<std::uint8_t> record = save_state(original);
  march(original, 16.0);
  Model restored(make());
  restored.solve_statics();
  restored.start_dynamics();
  restore_state(restored, record);
  EXPECT_EQ(restored.hermite_memory(0).state.friction_anchors, after);
  march(restored, 16.0);
  EXPECT_EQ(save_state(restored), save_state(original));
  EXPECT_EQ(restored.hermite_lines()[0].end_force, original.hermite_lines()[0].end_force);
}

TEST(HermiteFrictionDeck, FrictionInACurrentIsRefusedByName) {
  if (!std::filesystem::exists(examples() / "lozon_gomex80_power_cable.dat")) GTEST_SKIP() << "no shared decks";
  const std::filesystem::path path = variant("lozon_gomex80_power_cable.dat", "current",
                                             {{R"(\nnone +frictionMu)", "\n0.5 frictionMu"},
                                              {R"(\nnone +current)", "\nuniform 0.5 0 0 current"}});
  const deck::Deck deck = deck::read_deck(path);
  // deck_to_spec throws the first; `cabledyn check` lists every one with its deck line.
  bool named = false;
  for (const deck::Diagnostic& note : unsupported_features(deck))
    if (note.text().find("seabed friction on a finite-EI line in a current is not supported yet") != std::string::npos) {
      named = true;
      EXPECT_GT(note.line, 0) << note.text();
    }
  EXPECT_TRUE(named);
  EXPECT_NE(refusal(path), "(accepted)");
}

}  // namespace
}  // namespace cabledyn::model
