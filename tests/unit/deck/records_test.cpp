// Unit: record and token rules (docs/deck_format.md, "Records, comments and tokens") and the
// Fortran number syntax.
#include <gtest/gtest.h>

#include "cabledyn_core/deck/numbers.hpp"
#include "cabledyn_core/deck/records.hpp"
#include "cabledyn_core/deck/sections.hpp"

namespace cabledyn::deck {
namespace {

std::vector<Record> records(std::string_view text) {
  Reporter reporter(Reporter::Mode::kThrowFirst, "t");
  return split_records(text, reporter);
}

TEST(DeckRecords, CommentsBlankLinesAndTheByteOrderMark) {
  const std::vector<Record> r = records(
      "\xEF\xBB\xBF" "first row # a comment\n"
      "\n   \t\n"
      "second ! bang comment\n"
      "-- a dash comment\n"
      "  -- an indented dash comment\n"
      "a--b keeps its dashes\n"
      "value -- trailing dash comment\n"
      "# only a comment\n"
      "last row without newline");
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].text, "first row");
  EXPECT_EQ(r[0].line, 1);
  EXPECT_EQ(r[1].text, "second");
  EXPECT_EQ(r[1].line, 4);
  EXPECT_EQ(r[2].text, "a--b keeps its dashes");
  EXPECT_EQ(r[3].text, "value");
  EXPECT_EQ(r[4].text, "last row without newline");
  EXPECT_EQ(r[4].line, 10);
}

TEST(DeckRecords, HashInsideQuotesStillStartsAComment) {
  const std::vector<Record> r = records("\"data/a#b.txt\" motionFile\n");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].text, "\"data/a");
}

TEST(DeckRecords, ThreeDashesMakeAHeaderAndDisableTheDashComment) {
  const std::vector<Record> r = records("---- LINE TYPES -- old ----\n-- not a header\nx --- y\n");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].header);
  EXPECT_EQ(header_name(r[0].text), "LINE TYPES OLD");
  EXPECT_TRUE(r[1].header);
}

TEST(DeckRecords, LongCommentsAreAcceptedButLongRecordsAreNot) {
  EXPECT_EQ(records("x " + std::string(600, '#')).size(), 1u);
  EXPECT_EQ(records(std::string(512, 'x')).size(), 1u);
  EXPECT_THROW(records(std::string(513, 'x')), DeckError);
}

TEST(DeckRecords, NonAsciiWhitespaceOutsideACommentIsRejected) {
  EXPECT_THROW(records("a\xE3\x80\x80" "b\n"), DeckError);           // U+3000
  EXPECT_THROW(records("a\xE2\x80\x8A" "b\n"), DeckError);           // U+200A
  EXPECT_EQ(records("a # \xC2\xA0 in a comment\n").size(), 1u);      // U+00A0 after '#'
  EXPECT_EQ(records("caf\xC3\xA9 \xE2\x82\xAC\n").size(), 1u);       // other UTF-8 is text
}

TEST(DeckRecords, TokensQuotesAndColumns) {
  Reporter reporter(Reporter::Mode::kThrowFirst, "t");
  const Record record{3, "a \"b c\" 'd'\t e", false};
  const auto tokens = tokenize(record, reporter);
  ASSERT_TRUE(tokens);
  ASSERT_EQ(tokens->size(), 4u);
  EXPECT_EQ((*tokens)[1].text, "b c");
  EXPECT_TRUE((*tokens)[1].quoted);
  EXPECT_EQ((*tokens)[2].text, "d");
  EXPECT_EQ((*tokens)[3].column, 4);
  for (const char* bad : {"\"\"", "\"a", "\"a\"b", "'a\""}) {
    Reporter collect(Reporter::Mode::kCollect, "t");
    EXPECT_FALSE(tokenize(Record{1, bad, false}, collect)) << bad;
    EXPECT_EQ(collect.diagnostics().size(), 1u) << bad;
  }
}

TEST(DeckRecords, SectionHeadersAliasesAndClosers) {
  struct Expect {
    const char* text;
    HeaderMatch::Result result;
    SectionKind kind;
  };
  using R = HeaderMatch::Result;
  const Expect cases[] = {
      {"---- line   types ----", R::kSection, SectionKind::kLineTypes},
      {"---LINETYPES---", R::kSection, SectionKind::kLineTypes},
      {"--- Line Dictionary ---", R::kSection, SectionKind::kLineTypes},
      {"--- BODY ---", R::kSection, SectionKind::kBodies},
      {"--- Rod Dictionary ---", R::kSection, SectionKind::kRodTypes},
      {"--- ROD LIST ---", R::kSection, SectionKind::kRods},
      {"--- ROD PROPERTIES ---", R::kSection, SectionKind::kRods},
      {"--- CONNECTION PROPERTIES ---", R::kSection, SectionKind::kPoints},
      {"--- Point Properties ---", R::kSection, SectionKind::kPoints},
      {"--- CONNECTS ---", R::kSection, SectionKind::kPoints},
      {"--- LINE PROPERTIES ---", R::kSection, SectionKind::kLines},
      {"--- SYROPE IC ---", R::kSection, SectionKind::kSyropeIc},
      {"--- END CONNECTION ---", R::kSection, SectionKind::kEndConnections},
      {"--- EQUIVALENT SECTIONS ---", R::kSection, SectionKind::kEquivalentBuoyancy},
      {"--- BUOYANCY SECTIONS ---", R::kSection, SectionKind::kEquivalentBuoyancy},
      {"--- LINE ATTACHMENTS ---", R::kSection, SectionKind::kAttachments},
      {"--- CLUMPS ---", R::kSection, SectionKind::kAttachments},
      {"--- FAILURES ---", R::kSection, SectionKind::kFailure},
      {"--- CONTROLS ---", R::kSection, SectionKind::kControl},
      {"--- TURBINE ---", R::kSection, SectionKind::kTurbines},
      {"--- EXTERNAL LOAD ---", R::kSection, SectionKind::kExternalLoads},
      {"-------------- SOLVER OPTIONS---------", R::kSection, SectionKind::kOptions},
      {"--- OUTPUT ---", R::kSection, SectionKind::kOutputs},
      {"------------------------", R::kCloser, SectionKind::kOptions},
      {"--- END ---", R::kCloser, SectionKind::kOptions},
      {"----- need this line -----", R::kCloser, SectionKind::kOptions},
      {"---- MoorDyn-C Input File ----", R::kCloser, SectionKind::kOptions},
      {"--- LINE TYPES Chain studless ---", R::kSection, SectionKind::kLineTypes},  // MoorDyn's description
      {"--- CHAIN TYPES ---", R::kUnknown, SectionKind::kOptions},
  };
  for (const Expect& e : cases) {
    const HeaderMatch match = match_header(e.text);
    EXPECT_EQ(match.result, e.result) << e.text;
    if (e.result == R::kSection) {
      EXPECT_EQ(match.kind, e.kind) << e.text;
    }
  }
}

TEST(DeckNumbers, FortranRealSyntax) {
  const std::pair<const char*, double> good[] = {
      {"1", 1.0},       {"-2.5", -2.5},     {"+.5", 0.5},    {"5.", 5.0},       {"1e3", 1e3},
      {"1.5E-3", 1.5e-3}, {"1.5-3", 1.5e-3}, {"3.0+6", 3e6}, {"2d2", 200.0},    {"-0", -0.0},
      {"0e999999999999", 0.0}, {"1.7976931348623157e308", 1.7976931348623157e308},
      {"2.2250738585072014e-308", 2.2250738585072014e-308}, {"000123.4500", 123.45}};
  for (const auto& [text, value] : good) {
    const RealResult result = parse_real(text);
    EXPECT_EQ(result.status, NumberStatus::kOk) << text;
    EXPECT_EQ(result.value, value) << text;
  }
  const std::pair<const char*, NumberStatus> bad[] = {
      {"", NumberStatus::kNotANumber},        {"1+2", NumberStatus::kNotANumber},
      {"1.0x", NumberStatus::kNotANumber},    {".", NumberStatus::kNotANumber},
      {"e5", NumberStatus::kNotANumber},      {"1e", NumberStatus::kNotANumber},
      {"1.5-", NumberStatus::kNotANumber},    {"1|2", NumberStatus::kNotANumber},
      {"500/2", NumberStatus::kSeparator},    {"4,0", NumberStatus::kSeparator},
      {"1;2", NumberStatus::kSeparator},      {"3*1.0", NumberStatus::kSeparator},
      {"NaN", NumberStatus::kNotFinite},      {"-inf", NumberStatus::kNotFinite},
      {"Infinity", NumberStatus::kNotFinite}, {"1.8e308", NumberStatus::kNotFinite},
      {"1e99999999999", NumberStatus::kNotFinite}, {"5e-324", NumberStatus::kSubnormal},
      {"1e-310", NumberStatus::kSubnormal},   {"1e-99999", NumberStatus::kSubnormal}};
  for (const auto& [text, status] : bad) EXPECT_EQ(parse_real(text).status, status) << text;
}

TEST(DeckNumbers, IntegersAndIntegralReals) {
  EXPECT_EQ(parse_integer("42").value, 42);
  EXPECT_EQ(parse_integer("-3").value, -3);
  EXPECT_EQ(parse_integer("+7").value, 7);
  EXPECT_EQ(parse_integer("1.0").status, NumberStatus::kNotIntegral);
  EXPECT_EQ(parse_integer("1x").status, NumberStatus::kNotANumber);
  EXPECT_EQ(parse_integer("99999999999").status, NumberStatus::kNotIntegral);
  EXPECT_EQ(parse_integer("1,2").status, NumberStatus::kSeparator);
  EXPECT_EQ(parse_integral_real("4.0").value, 4);
  EXPECT_EQ(parse_integral_real("1e3").value, 1000);
  EXPECT_EQ(parse_integral_real("2.5").status, NumberStatus::kNotIntegral);
  EXPECT_TRUE(looks_numeric("NaN"));
  EXPECT_TRUE(looks_numeric("-1.0"));
  EXPECT_FALSE(looks_numeric("(m)"));
  EXPECT_FALSE(looks_numeric("Cd_n"));
}

}  // namespace
}  // namespace cabledyn::deck
