// The core ABI refuses a TURBINES deck by name (docs/capi.md, "CableDyn_InitDeck"): the
// standalone driver runs it, FAST.Farm coupling is not built yet. The refusal names the deck
// line of the section and says why.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "capi_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::capi_test {
namespace {

TEST(CapiTurbines, ATurbinesDeckIsRefusedByNameWithItsLine) {
  const std::string deck =
      "--------------------- CableDyn Input File ---------------------\n"  // 1
      "a farm deck\n"                                                      // 2
      "--------------------- LINE TYPES ---------------------\n"           // 3
      "chain 0.1 100.0 1.0e9 -1.0 0.0 1.2 0.5 1.0 0.0\n"                   // 4
      "--------------------- POINTS ---------------------\n"               // 5
      "1 Turbine1 10.0 0.0 -10.0\n"                                        // 6
      "2 Fixed 150.0 0.0 -50.0\n"                                          // 7
      "--------------------- TURBINES ---------------------\n"             // 8
      "1 0.0 0.0 0.0\n"                                                    // 9
      "--------------------- LINES ---------------------\n"
      "1 1 2 -\n"
      "--------------------- SECTIONS ---------------------\n"
      "1 chain 160.0 10\n"
      "--------------------- OPTIONS ---------------------\n"
      "50.0 WtrDpth\n";
  const std::string path = (test::scratch_dir("capi_turbines") / "farm.dat").string();
  std::ofstream(path) << deck;
  HandleGuard h;
  int status = -1;
  CableDyn_InitDeck(h.get(), path.c_str(), static_cast<int>(path.size()), &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  const std::string text = h.last_error();
  EXPECT_NE(text.find("deck line 9"), std::string::npos) << text;
  EXPECT_NE(text.find("TURBINES"), std::string::npos) << text;
  EXPECT_NE(text.find("FAST.Farm coupling is not built yet"), std::string::npos) << text;
}

}  // namespace
}  // namespace cabledyn::capi_test
