// libFuzzer target over the deck parser (docs/building.md, "Fuzzing"): any byte string is a
// deck. The parser must not crash, hang, leak or touch undefined behaviour (the target is built
// with AddressSanitizer and UndefinedBehaviorSanitizer), must throw nothing but DeckError, and
// a check of the same text must report, first, exactly the error parse_deck throws. Each
// consumer's rules (any, standalone, coupled) are exercised in turn.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "cabledyn_core/deck/parser.hpp"

namespace {

void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "deck fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

void run(std::string_view text, cabledyn::deck::DeckUse use) {
  using namespace cabledyn::deck;
  ParseSettings settings;
  settings.use = use;
  settings.check_files = false;  // text only: the fuzzer never opens files a deck names
  std::string thrown;
  try {
    (void)parse_deck(text, "fuzz.dat", settings);
  } catch (const DeckError& error) {
    thrown = error.diagnostic().text();
  } catch (const std::exception& error) {
    fail("parse_deck threw something other than DeckError", error.what());
  }
  CheckReport report;
  try {
    report = check_deck_text(text, "fuzz.dat", settings);
  } catch (const std::exception& error) {
    fail("check_deck_text threw", error.what());
  }
  if (thrown.empty() != report.diagnostics.empty())
    fail("parse_deck and check_deck_text disagree on whether the deck is valid",
         thrown.empty() ? report.diagnostics.front().text() : thrown);
  if (!thrown.empty() && thrown != report.diagnostics.front().text())
    fail("the first error of a check is not the one parse_deck throws",
         thrown + "\n" + report.diagnostics.front().text());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const auto use : {cabledyn::deck::DeckUse::kAny, cabledyn::deck::DeckUse::kStandalone,
                         cabledyn::deck::DeckUse::kCoupled})
    run(text, use);
  return 0;
}
