// Unit: the controlFile OPTION and its reader (docs/options.md "controlFile", a CableDyn-C++
// extension): rows `time channel DeltaL DeltaLdot`, the standalone CONTROL rule that names
// controlFile, and every error naming the file line and the value.
#include <gtest/gtest.h>

#include "cabledyn_core/deck/control_file.hpp"
#include "deck_test_support.hpp"

namespace cabledyn::deck {
namespace {

using test::base_deck;
using test::first_error;
using test::insert_after;

// The base deck made dynamic (dtM 0.5, TMax 2) with CONTROL channel 3 on line 1: the CONTROL
// header on line 17, the controlFile row on line 24.
std::string control_deck(const std::string& option_rows = "pay.txt controlFile") {
  const std::string with_control = insert_after(16, "--------------------- CONTROL ---------------------\n3 1");
  return insert_after(21, "0.5 dtM\n2.0 TMax\n" + option_rows, with_control);
}

Deck control_parsed() {
  ParseSettings settings;
  settings.use = DeckUse::kStandalone;
  settings.check_files = false;
  return parse_deck(control_deck(), "decks/test.dat", settings);
}

std::string control_error(const std::string& text) {
  try {
    parse_control_text(text, control_parsed());
  } catch (const DeckError& error) {
    return error.what();
  }
  return {};
}

TEST(ControlFile, TheOptionResolvesAgainstTheDeckDirectory) {
  const Deck deck = control_parsed();
  ASSERT_TRUE(deck.options.control_file.value.has_value());
  EXPECT_EQ(deck.options.control_file.value->resolved, "decks/pay.txt");
  ASSERT_EQ(deck.controls.size(), 1u);
  EXPECT_EQ(deck.controls.front().channel, 3);
}

TEST(ControlFile, RowsAreReadSortedByTime) {
  const std::vector<ControlRow> rows =
      parse_control_text("# time channel DeltaL DeltaLdot\ntime ch dl dldot\n2.0 3 0.4 0.0\n0 3 0 0.2\n1 3 0.2 0.2\n",
                         control_parsed());
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].time, 0.0);
  EXPECT_EQ(rows[1].delta_length, 0.2);
  EXPECT_EQ(rows[1].delta_rate, 0.2);
  EXPECT_EQ(rows[2].line, 3);
  EXPECT_EQ(rows[2].channel, 3);
}

TEST(ControlFile, BadRowsNameTheFileLineAndTheValue) {
  EXPECT_EQ(control_error("0 3 0\n"),
            "controlFile line 1: expected 4 numbers (time channel DeltaL DeltaLdot), found 3 [row: 0 3 0]");
  EXPECT_EQ(control_error("0 3 0 0\n2 4 0 0\n"),
            "controlFile line 2: names channel 4, which no CONTROL row assigns [row: 2 4 0 0]");
  EXPECT_NE(control_error("0 3 0 0\n1 3 x 0\n").find("controlFile line 2: column 3"), std::string::npos);
  EXPECT_EQ(control_error("0 3 0 0\n0 3 0.1 0\n2 3 0 0\n").rfind("controlFile line 2: channel 3 has two rows at time 0", 0), 0u);
  EXPECT_EQ(control_error("0 3 0 0\n1 3 0 0\n"),
            "controlFile: controlFile must cover every CONTROL channel from t = 0 to TMax = 2 s (channel 3 has rows "
            "from 0 to 1 s)");
  EXPECT_EQ(control_error("-1 3 0 0\n2 3 0 0\n"), "controlFile line 1: time must be >= 0 [row: -1 3 0 0]");
  EXPECT_EQ(control_error("0 3 2e6 0\n2 3 0 0\n"), "controlFile line 1: DeltaL 2000000 m is beyond 1e6 [row: 0 3 2e6 0]");
}

TEST(ControlFile, StandaloneControlDeckNamesControlFileWhenItHasNone) {
  const std::string without = control_deck("0 controlFile");
  EXPECT_EQ(first_error(without, DeckUse::kStandalone),
            "deck line 17: this entry point does not support the CONTROL section without OPTION controlFile (the "
            "Delta L time series of its channels: <path> controlFile, docs/options.md)");
  // A host that sets the channels (the C ABI) needs no file, and may not name one.
  ParseSettings host;
  host.use = DeckUse::kStandalone;
  host.host_sets_controls = true;
  EXPECT_NO_THROW(parse_deck(without, "test.dat", host));
  host.check_files = false;
  try {
    parse_deck(control_deck(), "test.dat", host);
    FAIL() << "a controlFile was accepted where the host sets the channels";
  } catch (const DeckError& error) {
    EXPECT_NE(std::string(error.what()).find("OPTION controlFile is not read through the C ABI"), std::string::npos);
  }
}

TEST(ControlFile, OptionRulesAreChecked) {
  ParseSettings settings;
  settings.use = DeckUse::kStandalone;
  settings.check_files = false;
  const auto error_of = [&](const std::string& text, DeckUse use) {
    settings.use = use;
    try {
      parse_deck(text, "test.dat", settings);
    } catch (const DeckError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of(insert_after(19, "0.5 dtM\n2.0 TMax\npay.txt controlFile"), DeckUse::kStandalone),
            "deck line 22: OPTION controlFile needs a CONTROL section assigning its channels to lines");
  const std::string static_deck =
      insert_after(21, "pay.txt controlFile", insert_after(16, "--------------------- CONTROL ---------------------\n3 1"));
  EXPECT_EQ(error_of(static_deck, DeckUse::kStandalone), "deck line 22: standalone OPTION controlFile requires dtM and TMax");
  EXPECT_EQ(error_of(control_deck(), DeckUse::kCoupled),
            "deck line 24: OPTION controlFile is forbidden in a coupled deck: the host sets the CONTROL channels");
}

}  // namespace
}  // namespace cabledyn::deck
