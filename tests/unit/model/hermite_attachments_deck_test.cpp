// ATTACHMENTS through the deck, deck_to_spec and the model: the rows reach the cable (a series
// expanded, the nodes reported), a run in waves restored from a checkpoint continues
// bit-identically, bad rows are refused naming the deck line and the value, and the original's
// lazy_wave_buoyancy_modules.dat (without its current) matches its smeared twin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cabledyn_core/base/message_sink.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_checkpoint.hpp"

namespace cabledyn::model {
namespace {

// The Gulf of Mexico lazy wave on a coarse mesh (0.625 m elements in the buoyant stretch) with
// ten modules at a 5 m pitch, in an Airy wave; `attachments` replaces the ATTACHMENTS rows.
std::string modules_deck(const std::string& attachments, const std::string& waves = "airy 2.0 8.0 0.0 waves") {
  return R"(--------------------- CableDyn Input File ------------------------------------
lazy wave with buoyancy modules (test)
--------------------- LINE TYPES ---------------------------------------------
TypeName  Diam   MassDenInAir  EA       BA   EI       Cd_n  Cd_t  Ca_n  Ca_t
(-)       (m)    (kg/m)        (N)      (-)  (N-m2)   (-)   (-)   (-)   (-)
bare      0.160  36.70         4.69e8   0.0  1.99e4   1.2   0.1   1.0   0.0
chain     0.100  20.0          1.0e8    0.0  0.0      1.2   0.1   1.0   0.0
--------------------- POINTS ------------------------------------------------
ID  Type     X       Y    Z
(-) (-)      (m)     (m)  (m)
1   Fixed    5.0     0.0  -14.0
2   Fixed    125.0   0.0  -80.0
--------------------- LINES -------------------------------------------------
ID  NodeA  NodeB  Outputs
(-) (-)    (-)    (-)
1   1      2      -
--------------------- SECTIONS ----------------------------------------------
LineID  LineType  Length   NumSegs
(-)     (-)       (m)      (-)
1       bare      68.114   112
1       bare      50.000   80
1       bare      52.101   64
--------------------- ATTACHMENTS -------------------------------------------
LineID  ArcLength               Mass     Volume   CdA    Ca    CdAx
(-)     (m)                     (kg)     (m^3)    (m^2)  (-)   (m^2)
)" + attachments +
         R"(--------------------- OPTIONS -----------------------------------------------
80.0     WtrDpth
0.1      dtM
4.0      TMax
)" + waves + R"(
--------------------- OUTPUTS -----------------------------------------------
FairTen1
--------------------- need this line ----------------------------------------
)";
}

const std::string kModules = "1       70.614:5.0:115.614      114.15   0.2297   0.78   1.0   0.2042\n";

TEST(HermiteAttachmentsDeck, TheSeriesReachesTheCableAndTheNoteNamesTheNodes) {
  const deck::Deck deck = deck::parse_deck(modules_deck(kModules), "modules.dat");
  const ModelSpec spec = deck_to_spec(deck);
  ASSERT_EQ(spec.hermite_lines.size(), 1u);
  const auto& attachments = spec.hermite_lines[0].attachments;
  ASSERT_EQ(attachments.size(), 10u);
  EXPECT_DOUBLE_EQ(attachments.front().arc_length, 70.614);
  EXPECT_NEAR(attachments.back().arc_length, 115.614, 1e-12);
  EXPECT_EQ(attachments[3].mass, 114.15);
  EXPECT_EQ(attachments[3].cdax, 0.2042);
  MessageSink messages;
  Model model(spec, &messages);
  model.solve_statics();
  // The note: the nodes and the largest attachment-to-node distance (every module on a node
  // here, to the round-off of the summed element lengths).
  const std::string note = "line 1: 10 attachments on 10 nodes; largest distance between an attachment and its node ";
  double distance = -1.0;
  for (const auto& message : messages.messages())
    if (message.text.rfind(note, 0) == 0) distance = std::stod(message.text.substr(note.size()));
  EXPECT_GE(distance, 0.0);
  EXPECT_LT(distance, 1e-9);
  EXPECT_EQ(model.hermite_lines()[0].line->attachments().nodes().size(), 10u);
}

TEST(HermiteAttachmentsDeck, ARunInWavesRestoredFromACheckpointContinuesBitIdentically) {
  ModelSpec spec = deck_to_spec(deck::parse_deck(modules_deck(kModules), "modules.dat"));
  // As the C ABI's checkpointed route runs: every step on its own factor (docs/capi.md).
  spec.hermite.reuse_factor_across_steps = false;
  Model model(spec);
  model.solve_statics();
  model.start_dynamics();
  const double static_tension = model.hermite_lines()[0].end_force.head<3>().norm();
  for (int n = 0; n < 10; ++n) model.advance(0.1);
  const std::vector<std::uint8_t> record = save_state(model);
  for (int n = 0; n < 10; ++n) model.advance(0.1);

  Model fresh(spec);
  fresh.solve_statics();
  fresh.start_dynamics();
  restore_state(fresh, record);
  for (int n = 0; n < 10; ++n) fresh.advance(0.1);
  const Eigen::VectorXd& a = model.hermite_lines()[0].state->q;
  const Eigen::VectorXd& b = fresh.hermite_lines()[0].state->q;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())), 0);
  EXPECT_EQ(model.hermite_lines()[0].end_force, fresh.hermite_lines()[0].end_force);
  // The wave moves the cable: the fairlead tension has left its static value.
  const double tension = model.hermite_lines()[0].end_force.head<3>().norm();
  EXPECT_TRUE(std::isfinite(tension));
  EXPECT_GT(std::abs(tension - static_tension), 1.0);
}

std::string first_error(const std::string& attachments) {
  const deck::CheckReport report = deck::check_deck_text(modules_deck(attachments), "bad.dat");
  return report.diagnostics.empty() ? std::string() : report.diagnostics.front().text();
}

TEST(HermiteAttachmentsDeck, BadRowsAreRefusedNamingTheDeckLineAndTheValue) {
  // The ATTACHMENTS data row is deck line 26.
  EXPECT_NE(first_error("1  80.0  -5.0  0.2  0.5  1.0\n").find("deck line 26: ATTACHMENTS Mass -5 must be >= 0"),
            std::string::npos);
  EXPECT_NE(first_error("1  200.0  50.0  0.2  0.5  1.0\n").find("deck line 26: ATTACHMENTS arc length \"200.0\" "
                                                                 "lies beyond LINE 1"),
            std::string::npos);
  EXPECT_NE(first_error("1  80.0  0.0  0.0  0.0  1.0  0.0\n").find("deck line 26: ATTACHMENTS row has zero Mass"),
            std::string::npos);
  EXPECT_NE(first_error("1  80.0:0.0:90.0  50.0  0.2  0.5  1.0\n").find("\"80.0:0.0:90.0\" needs a positive pitch"),
            std::string::npos);
  EXPECT_NE(first_error("1  90.0:5.0:80.0  50.0  0.2  0.5  1.0\n").find("\"90.0:5.0:80.0\" needs first <= last"),
            std::string::npos);
  EXPECT_NE(first_error("1  80.0  50.0  0.2  -0.5  1.0\n").find("ATTACHMENTS CdA -0.5 must be >= 0"),
            std::string::npos);
  EXPECT_NE(first_error("1  80.0  50.0  0.2  0.5  nan\n").find("deck line 26"), std::string::npos);
  EXPECT_TRUE(first_error(kModules).empty());
}

TEST(HermiteAttachmentsDeck, ARowOnAnEi0LineIsRefusedByName) {
  std::string text = modules_deck("1  80.0  50.0  0.2  0.5  1.0\n", "none waves");
  // The cable becomes a chain line (EI = 0) of the same length.
  for (const char* row : {"1       bare      68.114   112", "1       bare      50.000   80",
                          "1       bare      52.101   64"}) {
    const std::size_t at = text.find(row);
    ASSERT_NE(at, std::string::npos);
    text.replace(at + 8, 5, "chain");
  }
  const deck::CheckReport report = deck::check_deck_text(text, "chain.dat");
  bool named = false;
  for (const deck::Diagnostic& d : report.diagnostics)
    named = named || d.text().find("deck line 26: ATTACHMENTS require a finite-EI line (LINE 1)") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(HermiteAttachmentsDeck, TheOriginalsModulesDeckWithoutItsCurrentMatchesItsSmearedTwin) {
  const std::filesystem::path dir = std::filesystem::path(CABLEDYN_SHARED_DIR) / "cabledyn_decks/examples";
  if (!std::filesystem::exists(dir / "lazy_wave_buoyancy_modules.dat")) GTEST_SKIP() << "no shared decks";
  // Both decks' 0.5 m/s current is refused in a finite-EI static (a later issue): replaced by
  // `none current`, as the issue asks; the rest of each deck as the original wrote it.
  auto without_current = [&](const char* name) {
    const std::string text = [&] {
      std::ifstream in(dir / name);
      return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    std::string edited = text;
    const std::size_t at = edited.find("uniform 0.5 0.0 0.0  current");
    EXPECT_NE(at, std::string::npos);
    edited.replace(at, std::string("uniform 0.5 0.0 0.0  current").size(), "none current");
    return deck::parse_deck(edited, (dir / name).string());
  };
  Model modules(deck_to_spec(without_current("lazy_wave_buoyancy_modules.dat")));
  Model smeared(deck_to_spec(without_current("lazy_wave_buoyancy_smeared.dat")));
  modules.solve_statics();
  smeared.solve_statics();
  const HermiteLineResult& a = modules.hermite_lines()[0];
  const HermiteLineResult& b = smeared.hermite_lines()[0];
  ASSERT_EQ(a.static_positions.size(), b.static_positions.size());
  double shape = 0.0;
  for (Eigen::Index i = 0; i < a.static_positions.size() / 3; ++i)
    shape = std::max(shape, (a.static_positions.segment<3>(3 * i) - b.static_positions.segment<3>(3 * i)).norm());
  const double tension_a = a.end_force.head<3>().norm(), tension_b = b.end_force.head<3>().norm();
  // The verification test (hermite_attachments_test) measures this gap on the halved mesh:
  // within 0.25 m and 0.5 % at a 5 m pitch.
  EXPECT_LT(shape, 0.25);
  EXPECT_NEAR(tension_a, tension_b, 0.005 * tension_b);
  RecordProperty("shape_m", std::to_string(shape));
  RecordProperty("fairlead_modules_N", std::to_string(tension_a));
  RecordProperty("fairlead_smeared_N", std::to_string(tension_b));
}

}  // namespace
}  // namespace cabledyn::model
