// Unit: check mode (every error of a deck at once), reading decks from files, auxiliary-file
// checks, the error type, and the rules of one consumer (standalone driver, coupled host).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "cabledyn_core/deck/validate.hpp"
#include "deck_test_support.hpp"

namespace cabledyn::deck {
namespace {

namespace fs = std::filesystem;
using test::all_errors;
using test::base_deck;
using test::first_error;
using test::insert_after;
using test::replace_line;

// A fresh directory per test, removed at the end.
class DeckFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cabledyn_deck_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "data");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  fs::path dir_;
};

TEST(DeckCheck, CollectsEveryErrorAndDropsOnlyTheBadRows) {
  std::string text = replace_line(9, "1 Fixed 400.0 abc -50.0 0 0 0 0");  // point 1 dropped
  text = replace_line(16, "1 chain 410.0 0", text);                     // NumSegs out of range
  text = replace_line(19, "50.0 WtrDpth\n-1 g\nfoo bar", text);
  const std::vector<std::string> errors = all_errors(text);
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0], "deck line 9: column 4 value \"abc\" is not a number [row: 1 Fixed 400.0 abc -50.0 0 0 0 0]");
  EXPECT_EQ(errors[1], "deck line 20: OPTION g value \"-1\" must be >= 0 and at most 1e3 m/s^2 [row: -1 g]");
  EXPECT_EQ(errors[2], "deck line 21: unknown OPTION keyword \"bar\" [row: foo bar]");
  // LINE 1 names the dropped point 1: no second message for it.
  EXPECT_EQ(errors[3], "deck line 16: LINE 1 section 1 NumSegs 0 must be from 1 to 1000000");
}

TEST(DeckCheck, RowsRejectedBeforeTokenizingDoNotCascadeEither) {
  const std::string long_row = "1 Fixed 400.0 0.0 -50.0 0 0 0 0 " + std::string(520, 'x');
  EXPECT_EQ(all_errors(replace_line(9, long_row)),
            (std::vector<std::string>{"deck line 9: record is longer than 512 characters of non-comment text"}));
  EXPECT_EQ(all_errors(replace_line(9, "1 \"Fixed 400.0 0.0 -50.0")),
            (std::vector<std::string>{"deck line 9: column 2 value \"Fixed must hold non-empty text inside one pair of "
                                      "matching quotes [row: 1 \"Fixed 400.0 0.0 -50.0]"}));
  EXPECT_EQ(all_errors(replace_line(6, "\"chain\xC2\xA0" "0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0")).size(), 1u);
}

TEST(DeckCheck, TheFirstCollectedErrorIsTheOneParseThrows) {
  std::string text = replace_line(6, "chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0");
  text = replace_line(13, "1 2 9 -", text);
  const std::vector<std::string> errors = all_errors(text);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(first_error(text), errors[0]);
  // The dropped line type is not reported again as undefined.
  EXPECT_EQ(errors[1], "deck line 13: LINE 1 references undefined POINT id 9");
  const CheckReport report = check_deck_text(text, "x.dat");
  ASSERT_TRUE(report.deck);
  EXPECT_FALSE(report.ok());
  EXPECT_TRUE(check_deck_text(base_deck(), "x.dat").ok());
}

TEST(DeckCheck, AnUnknownSectionDoesNotCascadeIntoUndefinedNames) {
  const std::vector<std::string> errors = all_errors(replace_line(3, "--- CHAIN TYPES studless ---"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "deck line 3: unknown deck section \"CHAIN TYPES STUDLESS\" [row: --- CHAIN TYPES "
                       "studless ---]");
}

TEST(DeckCheck, DeckErrorIsAnInputErrorWithFileAndLine) {
  try {
    parse_deck(replace_line(16, "1 chain 500/2 41"), "cases/a.dat");
    FAIL() << "no error";
  } catch (const InputError& error) {
    const auto* deck_error = dynamic_cast<const DeckError*>(&error);
    ASSERT_NE(deck_error, nullptr);
    EXPECT_EQ(deck_error->file(), "cases/a.dat");
    EXPECT_EQ(deck_error->line(), 16);
    EXPECT_EQ(deck_error->diagnostic().row, "1 chain 500/2 41");
    EXPECT_EQ(error.kind(), ErrorKind::kInput);
    EXPECT_EQ(std::string(error.what()).rfind("deck line 16: column 3 value \"500/2\"", 0), 0u);
  }
}

TEST(DeckCheck, DiagnosticTextForms) {
  EXPECT_EQ((Diagnostic{7, "bad", "a\tb", "deck"}).text(), "deck line 7: bad [row: a?b]");
  EXPECT_EQ((Diagnostic{7, "bad", "", "deck"}).text(), "deck line 7: bad");
  EXPECT_EQ((Diagnostic{0, "bad", "", "deck"}).text(), "deck: bad");
  EXPECT_EQ((Diagnostic{3, "bad", "x", "motionFile"}).text(), "motionFile line 3: bad [row: x]");
}

TEST_F(DeckFiles, ReadDeckResolvesAndChecksAuxiliaryFiles) {
  write("data/motion.txt", "0 2 0 0 0 0 0 0 0 0 0\n");
  const fs::path deck = write("case.dat", insert_after(19, "data/motion.txt motionFile"));
  const Deck read = read_deck(deck);
  EXPECT_EQ(read.options.motion_file.value->resolved, (dir_ / "data/motion.txt").string());
  const fs::path missing = write("missing.dat", insert_after(19, "data/none.txt motionFile\nnope.bty bathymetryFile"));
  try {
    read_deck(missing);
    FAIL() << "no error";
  } catch (const DeckError& error) {
    // WtrDpth beside a bathymetry file is read (MoorDyn's SeafloorFile); the files are checked.
    EXPECT_EQ(std::string(error.what()),
              "deck line 20: cannot open motionFile: " + (dir_ / "data/none.txt").string());
  }
  {
    const CheckReport report = check_deck(missing);
    ASSERT_EQ(report.diagnostics.size(), 2u);
    EXPECT_EQ(report.diagnostics[1].text(), "deck line 21: cannot open bathymetry file: " + (dir_ / "nope.bty").string());
  }
  ParseSettings no_files;
  no_files.check_files = false;
  const fs::path only_motion = write("only.dat", insert_after(19, "data/none.txt motionFile"));
  EXPECT_NO_THROW(read_deck(only_motion, no_files));
  const CheckReport report = check_deck(only_motion);
  ASSERT_EQ(report.diagnostics.size(), 1u);
  EXPECT_EQ(report.diagnostics[0].text(), "deck line 20: cannot open motionFile: " + (dir_ / "data/none.txt").string());
}

TEST_F(DeckFiles, EveryAuxiliaryFileIsCheckedOnItsRow) {
  std::string text = replace_line(6, "chain 0.14 22.4 SYROPE:data/s.dat|1.5e8|23 5e10|1e5 0.0 1.0 0.0 1.0 0.0");
  text = replace_line(19, "a.txt vesselMotion\n7 WaterKin\n1 Currents", text);
  const CheckReport report = check_deck(write("aux.dat", text));
  const std::string d = dir_.string() + "/";
  std::vector<std::string> texts;
  for (const Diagnostic& diagnostic : report.diagnostics) texts.push_back(diagnostic.text());
  EXPECT_EQ(texts, (std::vector<std::string>{
                       "deck line 19: cannot open vesselMotion file: " + d + "a.txt",
                       "deck line 20: cannot open wave_frequencies.txt (WaterKin 7): " + d + "wave_frequencies.txt",
                       "deck line 21: cannot open current_profile.txt (Currents 1): " + d + "current_profile.txt",
                       "deck line 6: cannot open Syrope settings file: " + d + "data/s.dat"}));
}

TEST_F(DeckFiles, AnUnreadableDeckIsReportedWithoutALine) {
  try {
    read_deck(dir_ / "absent.dat");
    FAIL() << "no error";
  } catch (const DeckError& error) {
    EXPECT_EQ(error.line(), 0);
    EXPECT_EQ(std::string(error.what()),
              "deck: cannot read deck \"" + (dir_ / "absent.dat").string() + "\": No such file or directory");
  }
  const CheckReport report = check_deck(dir_ / "data");
  EXPECT_FALSE(report.deck);
  ASSERT_EQ(report.diagnostics.size(), 1u);
  EXPECT_EQ(report.diagnostics[0].text(), "deck: cannot read deck \"" + (dir_ / "data").string() + "\": it is a directory");
}

std::string with_free_point() { return replace_line(10, "2 Free 0.0 0.0 -10.0 100 0 0 0"); }

TEST(DeckUseRules, StandaloneDriverRules) {
  const DeckUse s = DeckUse::kStandalone;
  EXPECT_EQ(first_error(insert_after(19, "10 RangeStart"), s),
            "deck line 20: OPTION RangeStart needs TMax");
  EXPECT_EQ(first_error(insert_after(19, "0.1 dtM\n10 TMax\n5 RangeStart"), s),
            "deck line 22: OPTION RangeStart needs a line with the LINES Outputs flag r");
  EXPECT_EQ(first_error(replace_line(13, "1 2 1 r", insert_after(19, "0.1 dtM\n10 TMax\n5 RangeStart")), s), "");
  EXPECT_EQ(first_error(with_free_point(), s), "deck line 10: standalone Connect/Free points require dtM and TMax");
  EXPECT_EQ(first_error(insert_after(19, "0.1 dtM\n10 TMax\nm.txt motionFile", with_free_point()), s),
            "deck line 22: Connect/Free dynamic-point deck does not support motionFile coupling");
  EXPECT_EQ(first_error(insert_after(19, "--- FAILURE ---\n1 P2 1 5 0"), s),
            "deck line 21: FAILURE requires a dynamic deck with dtM and TMax");
  EXPECT_EQ(first_error(insert_after(19, "0.1 dtM\n0 TMax"), s), "");  // TMax 0: initialisation only
}

TEST(DeckUseRules, MixedDecksMayBeStaticButRejectModesAndMotion) {
  // Line 1 EI = 0 and line 2 finite-EI, both between Coupled and Fixed points.
  std::string text = replace_line(6, "chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0\n"
                                     "cable 0.2 200.0 1.0e9 -1.0 1.0e4 1.2 0.4 1.0 0.0");
  text = replace_line(14, "1 2 1 -\n2 2 1 -", text);
  text = replace_line(18, "1 chain 410.0 41\n2 cable 410.0 41", text);
  EXPECT_EQ(first_error(text, DeckUse::kStandalone), "");
  EXPECT_EQ(first_error(insert_after(22, "4 nModes", text), DeckUse::kStandalone),
            "deck line 23: OPTION nModes is not supported for mixed EI=0/finite-EI decks; remove it or set it to 0");
  EXPECT_EQ(first_error(insert_after(22, "0.1 dtM\n1 TMax\nm.txt motionFile", text), DeckUse::kStandalone),
            "deck line 25: mixed-deck motionFile is not supported");
}

TEST(DeckUseRules, CoupledHostRules) {
  const DeckUse c = DeckUse::kCoupled;
  EXPECT_EQ(first_error(insert_after(19, "m.txt motionFile"), c),
            "deck line 20: OPTION motionFile is forbidden in a coupled deck: the host owns the coupled motion");
  EXPECT_EQ(first_error(replace_line(13, "1 2 1 r"), c),
            "deck line 13: LINES Outputs flag r is not available in a coupled deck (LINE 1)");
  EXPECT_EQ(first_error(insert_after(19, "0.025 dtM"), c), "");   // dtM without TMax is fine coupled
  EXPECT_EQ(first_error(replace_line(19, "SEASTATE WaterKin"), c), "");
  EXPECT_EQ(first_error(insert_after(19, "7 WaterKin"), c),
            "deck line 20: OPTION WaterKin 3/7 (MoorDyn-C file kinematics) is standalone only");
}

TEST(DeckUseRules, CoupledRodsNeedAMotionFileStandalone) {
  const std::string text = insert_after(
      19, "0.1 dtM\n1 TMax\n--- ROD TYPES ---\nr 1 100 1 1 0 0\n--- RODS ---\n1 r Coupled 0 0 -5 0 0 5 2");
  EXPECT_EQ(first_error(text, DeckUse::kStandalone),
            "deck line 25: Coupled/Vessel ROD requires a motionFile (or a coupled host) (ROD 1)");
  EXPECT_EQ(first_error(text, DeckUse::kCoupled), "");
}

}  // namespace
}  // namespace cabledyn::deck
