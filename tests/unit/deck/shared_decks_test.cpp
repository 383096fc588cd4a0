// Unit: every deck of the shared data copy (CableDyn's examples and MoorDyn v2's decks, found
// through CABLEDYN_SHARED_DIR) is read in check mode. Decks the deck reference itself rejects
// are listed with their exact messages; every other deck must check clean. Skips with a
// message when the shared copy is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/deck/sections.hpp"
#include "shared_decks.hpp"

namespace cabledyn::deck {
namespace {

namespace fs = std::filesystem;
using test::shared_decks;
using test::shared_root;

std::string shared_name(const fs::path& path) { return fs::relative(path, shared_root()).generic_string(); }

// The diagnostics of a check, with the shared directory written as <shared>.
std::vector<std::string> texts(const CheckReport& report) {
  std::vector<std::string> result;
  const std::string root = shared_root().string();
  for (const Diagnostic& d : report.diagnostics) {
    std::string text = d.text();
    for (std::size_t at = text.find(root); at != std::string::npos; at = text.find(root))
      text.replace(at, root.size(), "<shared>");
    result.push_back(text);
  }
  return result;
}

CheckReport check(const fs::path& path, DeckUse use) {
  ParseSettings settings;
  settings.use = use;
  return check_deck(path, settings);
}

// MoorDyn's test decks name their auxiliary files relative to the directory its test program
// runs in (moordyn_decks/tests); the decks are checked from there, as MoorDyn reads them.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const fs::path& path) : previous_(fs::current_path()) { fs::current_path(path); }
  ~WorkingDirectory() { fs::current_path(previous_); }
  WorkingDirectory(const WorkingDirectory&) = delete;
  WorkingDirectory& operator=(const WorkingDirectory&) = delete;

 private:
  fs::path previous_;
};

const char* const kTemplate = "moordyn_decks/tests/Mooring/time_schemes.txt";

TEST(DeckSharedDecks, EveryDeckChecksClean) {
  if (!fs::exists(shared_root() / "cabledyn_decks") || !fs::exists(shared_root() / "moordyn_decks"))
    GTEST_SKIP() << "shared decks not found under " << shared_root();
  const WorkingDirectory moordyn_tests(shared_root() / "moordyn_decks/tests");
  const std::vector<fs::path> decks = shared_decks();
  std::size_t cabledyn = 0;
  for (const fs::path& path : decks) {
    const std::string name = shared_name(path);
    const CheckReport report = check(path, DeckUse::kAny);
    if (name == kTemplate) {
      // Not a deck but MoorDyn's template: its placeholders are named (the next test fills them).
      EXPECT_EQ(texts(report),
                (std::vector<std::string>{"deck line 19: OPTION dtM value \"@DT@\" is a template placeholder; "
                                          "substitute a value before reading the deck [row: @DT@          dtM"
                                          "           time step to use in mooring integration (s)]"}));
    } else {
      EXPECT_TRUE(report.ok()) << name << ":\n" << ::testing::PrintToString(texts(report));
    }
    cabledyn += name.rfind("cabledyn_decks/", 0) == 0 ? 1 : 0;
  }
  EXPECT_GE(cabledyn, 58u);
  EXPECT_GE(decks.size() - cabledyn, 22u);  // the QuasiStatic ZZP1 files are data, not decks
}

TEST(DeckSharedDecks, TheTimeSchemesTemplateChecksCleanWithItsPlaceholdersFilled) {
  const fs::path path = shared_root() / kTemplate;
  if (!fs::exists(path)) GTEST_SKIP() << "shared decks not found under " << shared_root();
  // MoorDyn's tests/time_schemes.cpp fills @DT@ and @TSCHEME@ per scheme; its RK4 pair.
  std::string text = test::read_text(path);
  for (const auto& [placeholder, value] : {std::pair{"@DT@", "4.9E-4"}, std::pair{"@TSCHEME@", "RK4"}}) {
    const std::size_t at = text.find(placeholder);
    ASSERT_NE(at, std::string::npos) << placeholder;
    text.replace(at, std::string(placeholder).size(), value);
  }
  const CheckReport report = check_deck_text(text, path.string());
  EXPECT_TRUE(report.ok()) << ::testing::PrintToString(texts(report));
  ASSERT_TRUE(report.deck);
  EXPECT_EQ(*report.deck->options.dt_m.value, 4.9e-4);
  EXPECT_EQ(*report.deck->options.t_scheme.value, "RK4");
}

// Each MoorDyn construct the original refuses reads the way MoorDyn v2 reads it
// (docs/deck_format.md, "Superset of the original").
TEST(DeckSharedDecks, MoorDynConstructsReadAsMoorDynReadsThem) {
  const fs::path mooring = shared_root() / "moordyn_decks/tests/Mooring";
  if (!fs::exists(mooring)) GTEST_SKIP() << "shared decks not found under " << shared_root();
  const WorkingDirectory moordyn_tests(shared_root() / "moordyn_decks/tests");

  const Deck mhk = read_deck(shared_root() / "moordyn_decks/example/MHK_RM1_Floating/MHK_RM1_Floating_MoorDyn.dat");
  ASSERT_EQ(mhk.line_types.size(), 1u);  // under "LINE TYPES Chain studless 0.018m"
  EXPECT_EQ(mhk.line_types[0].line, 7);
  EXPECT_EQ(mhk.line_types[0].column_order, HydroColumnOrder::kMoorDyn);
  EXPECT_EQ(mhk.line_types[0].ca_normal, 1.0);
  EXPECT_EQ(*mhk.options.out_switch.value, 0.0);
  EXPECT_EQ(mhk.lines.size(), 6u);

  // The stale "EI Can Cat Cdn Cdt" header: MoorDyn v2 reads Cd Ca CdAx CaAx by position.
  const Deck bodies = read_deck(mooring / "BodiesAndRods.dat");
  const LineType& nylon = bodies.line_types.at(0);
  EXPECT_EQ(nylon.column_order, HydroColumnOrder::kMoorDyn);
  EXPECT_EQ(nylon.cd_normal, 1.0);
  EXPECT_EQ(nylon.ca_normal, 0.0);
  EXPECT_EQ(nylon.cd_tangential, 1.6);
  EXPECT_EQ(nylon.ca_tangential, 0.05);
  EXPECT_EQ(*bodies.options.cd_scale_ic.value, 3.0);  // ICDfac
  const LineType* buoyancy = find_line_type(bodies, "buoyancy");
  ASSERT_TRUE(buoyancy);
  EXPECT_TRUE(is_net_buoyant(bodies, *buoyancy));  // 40 kg/m against 1025 pi 0.26^2/4 = 54.4 kg/m
  EXPECT_FALSE(is_net_buoyant(bodies, nylon));

  // 11 columns: Cd Ca CdAx CaAx Cl; point type CPLD; g 0.
  const Deck rotating = read_deck(mooring / "body_tests/rotatingBody.txt");
  const LineType& eleven = rotating.line_types.at(0);
  EXPECT_EQ(eleven.cd_normal, 0.0);
  EXPECT_EQ(eleven.ca_normal, 1.0);
  EXPECT_EQ(eleven.cd_tangential, 0.0);
  EXPECT_EQ(eleven.ca_tangential, 1.6);
  ASSERT_TRUE(eleven.viv);
  EXPECT_EQ(eleven.viv->lift_coefficient, 0.05);
  EXPECT_EQ(eleven.viv->frequency_range, 0.08);
  EXPECT_EQ(eleven.viv->frequency_centre, 0.18);
  EXPECT_EQ(find_point(rotating, 9)->kind, PointKind::kCoupled);
  EXPECT_EQ(find_point(rotating, 9)->type_as_written, "CPLD");
  EXPECT_EQ(rotating.options.gravity.value, 0.0);
  const Line* seven = find_line(rotating, 7);
  ASSERT_TRUE(seven);
  EXPECT_TRUE(seven->outputs.positions);  // "pT": our flags are case-insensitive
  EXPECT_TRUE(seven->outputs.tensions);

  const Deck pinned = read_deck(mooring / "body_tests/pinnedBody.txt");
  EXPECT_EQ(pinned.bodies.at(0).kind, BodyKind::kCoupledPinned);
  EXPECT_EQ(pinned.options.water_density.value, 0.0);

  const Deck visco = read_deck(mooring / "polyester/visco.txt");
  EXPECT_EQ(visco.options.gravity.value, 0.0);
  EXPECT_EQ(visco.options.water_density.value, 0.0);

  const Deck lowe = read_deck(mooring / "lowe_and_langley_2006/line.txt");
  EXPECT_EQ(lowe.options.water_kin.value.kind, WaterKinSpec::Kind::kMoorDynC1);

  const Deck wavekin = read_deck(mooring / "wavekin_7/wavekin_7.txt");
  EXPECT_TRUE(wavekin.lines.at(0).outputs.positions);
  EXPECT_EQ(wavekin.lines.at(0).outputs.moordyn_flags, "U");

  for (const char* name : {"pendulum.txt", "lifting.txt"}) {
    const Deck deck = read_deck(mooring / name);
    EXPECT_TRUE(is_net_buoyant(deck, deck.line_types.at(0))) << name;  // 7.85398 <= 1000 pi 0.1^2/4
  }

  // SeafloorFile beside WtrDpth; its path is relative to the working directory.
  const Deck seafloor = read_deck(mooring / "seafloor.txt");
  ASSERT_TRUE(seafloor.options.bathymetry_file.value);
  EXPECT_EQ(seafloor.options.bathymetry_file.value->resolved, "Mooring/3D_seafloor/seafloor_profile_3d.txt");
  EXPECT_EQ(*seafloor.options.water_depth.value, 500.0);
}

TEST(DeckSharedDecks, StandaloneDriverAcceptsEveryStandaloneExample) {
  if (!fs::exists(shared_root() / "cabledyn_decks")) GTEST_SKIP() << "shared decks not found under " << shared_root();
  // The OpenFAST MooringFiles carry a host-rounded dtM and no TMax (the host owns the clock).
  const std::map<std::string, std::vector<std::string>> openfast_only = {
      {"cabledyn_decks/examples/openfast/CableDyn_UMaine.dat",
       {"deck line 47: dynamic run requires both dtM and TMax options"}},
      {"cabledyn_decks/examples/openfast/CableDyn_UMaine_line_failure.dat",
       {"deck line 49: dynamic run requires both dtM and TMax options"}},
      {"cabledyn_decks/examples/openfast/CableDyn_UMaine_rod.dat",
       {"deck line 52: dynamic run requires both dtM and TMax options",
        "deck line 19: Coupled/Vessel ROD requires a motionFile (or a coupled host) (ROD 1)"}},
      // The MoorDyn-format twins may give dtM alone (statics only, the MoorDyn superset), but
      // their SEASTATE kinematics and coupled rods still need the host.
      {"cabledyn_decks/examples/openfast/MoorDyn_UMaine.dat",
       {"deck line 31: WaterKin WaveKinMod 2/SEASTATE is coupled-only"}},
      {"cabledyn_decks/examples/openfast/MoorDyn_UMaine_rod.dat",
       {"deck line 15: standalone RODS require dtM and TMax",
        "deck line 37: WaterKin WaveKinMod 2/SEASTATE is coupled-only",
        "deck line 15: Coupled/Vessel ROD requires a motionFile (or a coupled host) (ROD 1)"}},
  };
  for (const fs::path& path : shared_decks()) {
    const std::string name = shared_name(path);
    if (name.rfind("cabledyn_decks/", 0) != 0) continue;
    const CheckReport report = check(path, DeckUse::kStandalone);
    const auto expected = openfast_only.find(name);
    if (expected == openfast_only.end()) EXPECT_TRUE(report.ok()) << name << ":\n" << ::testing::PrintToString(texts(report));
    else EXPECT_EQ(texts(report), expected->second) << name;
  }
}

TEST(DeckSharedDecks, CoupledHostAcceptsTheOpenFastMooringFiles) {
  if (!fs::exists(shared_root() / "cabledyn_decks")) GTEST_SKIP() << "shared decks not found under " << shared_root();
  for (const char* name : {"CableDyn_UMaine.dat", "CableDyn_UMaine_line_failure.dat", "CableDyn_UMaine_rod.dat",
                           "MoorDyn_UMaine.dat", "MoorDyn_UMaine_rod.dat"}) {
    const CheckReport report = check(shared_root() / "cabledyn_decks/examples/openfast" / name, DeckUse::kCoupled);
    EXPECT_TRUE(report.ok()) << name << ":\n" << ::testing::PrintToString(texts(report));
  }
}

TEST(DeckSharedDecks, TheStockMoorDynTwinReadsLikeItsCableDynTwin) {
  const fs::path folder = shared_root() / "cabledyn_decks/examples/openfast";
  if (!fs::exists(folder)) GTEST_SKIP() << "shared decks not found under " << shared_root();
  const Deck stock = read_deck(folder / "MoorDyn_UMaine.dat");
  const Deck native = read_deck(folder / "CableDyn_UMaine.dat");
  ASSERT_EQ(stock.line_types.size(), 1u);
  EXPECT_EQ(stock.line_types[0].column_order, HydroColumnOrder::kMoorDyn);
  EXPECT_EQ(native.line_types[0].column_order, HydroColumnOrder::kCableDyn);
  for (const Deck* deck : {&stock, &native}) {
    const LineType& main = deck->line_types[0];
    EXPECT_EQ(main.cd_normal, 2.0);
    EXPECT_EQ(main.cd_tangential, 0.4);
    EXPECT_EQ(main.ca_normal, 0.82);
    EXPECT_EQ(main.ca_tangential, 0.27);
  }
  ASSERT_EQ(stock.lines.size(), 3u);
  for (const Line& line : stock.lines) {
    EXPECT_TRUE(line.swapped);  // written anchor first
    EXPECT_EQ(find_point(stock, line.end_a.id)->kind, PointKind::kCoupled);
    EXPECT_EQ(find_point(stock, line.end_b.id)->kind, PointKind::kFixed);
    ASSERT_EQ(line.sections.size(), 1u);
    EXPECT_EQ(line.sections[0].length, 850.0);
  }
  EXPECT_EQ(stock.options.water_kin.value.kind, WaterKinSpec::Kind::kSeaState);
  EXPECT_EQ(*stock.options.dt_ic.value, 2.0);
  EXPECT_EQ(stock.outputs.size(), 6u);
}

}  // namespace
}  // namespace cabledyn::deck
