// Unit: malformed decks. Each case edits the base deck (deck_test_support.hpp) in one place and
// asserts the exact message parse_deck throws: "deck line N: <message> [row: <text>]" for an
// error found while reading row N, "deck line N: <message>" for one found after reading.
#include <gtest/gtest.h>

#include <set>

#include "deck_test_support.hpp"

namespace cabledyn::deck {
namespace {

using test::base_deck;
using test::first_error;
using test::insert_after;
using test::replace_line;

struct Case {
  const char* name;
  std::string deck;
  std::string message;
  DeckUse use{DeckUse::kAny};
};

// A section inserted before the OUTPUTS header (line 20 of the base deck): its header takes
// that line and its rows follow.
std::string with_section(const std::string& header, const std::string& rows, const std::string& deck = base_deck()) {
  const std::vector<std::string> lines = test::split_lines(deck);
  int outputs = 0;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].find("OUTPUTS") != std::string::npos) outputs = static_cast<int>(i);
  return insert_after(outputs, "--------------------- " + header + " ---------------------\n" + rows, deck);
}

// The base deck with a finite-EI cable type "cable" on line 7 and line 1 made of it.
std::string finite_ei_deck() {
  return replace_line(17, "1 cable 410.0 41", insert_after(6, "cable 0.2 200.0 1.0e9 -1.0 1.0e4 1.2 0.4 1.0 0.0"));
}

const std::string kSeparator = "contains \"/\", \",\", \";\" or a repeat count \"n*\"; write one plain number";

std::vector<Case> cases() {
  std::vector<Case> c;
  // Records and tokens.
  c.push_back({"SlashInNumber", replace_line(16, "1 chain 500/2 41"),
               "deck line 16: column 3 value \"500/2\" " + kSeparator + " [row: 1 chain 500/2 41]"});
  c.push_back({"RepeatCount", replace_line(9, "1 Fixed 2*200 0.0 -50.0 0 0 0 0"),
               "deck line 9: column 3 value \"2*200\" " + kSeparator + " [row: 1 Fixed 2*200 0.0 -50.0 0 0 0 0]"});
  c.push_back({"CommaInNumber", replace_line(9, "1 Fixed 400,0 0.0 -50.0 0 0 0 0"),
               "deck line 9: column 3 value \"400,0\" " + kSeparator + " [row: 1 Fixed 400,0 0.0 -50.0 0 0 0 0]"});
  c.push_back({"QuotedNumber", replace_line(16, "1 chain \"410.0\" 41"),
               "deck line 16: column 3 value \"410.0\" must be an unquoted number [row: 1 chain \"410.0\" 41]"});
  c.push_back({"NaN", replace_line(6, "chain 0.2 NaN 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0"),
               "deck line 6: column 3 value \"NaN\" is not a finite number [row: chain 0.2 NaN 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0]"});
  c.push_back({"Overflow", replace_line(9, "1 Fixed 1e400 0.0 -50.0 0 0 0 0"),
               "deck line 9: column 3 value \"1e400\" is not a finite number [row: 1 Fixed 1e400 0.0 -50.0 0 0 0 0]"});
  c.push_back({"Subnormal", replace_line(9, "1 Fixed 400.0 5e-324 -50.0 0 0 0 0"),
               "deck line 9: column 4 value \"5e-324\" is subnormal [row: 1 Fixed 400.0 5e-324 -50.0 0 0 0 0]"});
  c.push_back({"SignInsideMantissa", replace_line(9, "1 Fixed 1+2 0.0 -50.0 0 0 0 0"),
               "deck line 9: column 3 value \"1+2\" is not a number [row: 1 Fixed 1+2 0.0 -50.0 0 0 0 0]"});
  c.push_back({"UnknownSection", insert_after(19, "------ FOO BAR ------"),
               "deck line 20: unknown deck section \"FOO BAR\" [row: ------ FOO BAR ------]"});
  c.push_back({"LongRecord", replace_line(21, std::string(513, 'x')),
               "deck line 21: record is longer than 512 characters of non-comment text"});
  c.push_back({"NulCharacter", replace_line(9, std::string("1 Fixed 400.0 0.0 -50.0 0 0 0") + '\0' + " 0"),
               "deck line 9: contains a NUL character [row: 1 Fixed 400.0 0.0 -50.0 0 0 0? 0]"});
  c.push_back({"NoBreakSpace", replace_line(9, "1 Fixed\xC2\xA0" "400.0 0.0 -50.0 0 0 0 0"),
               "deck line 9: contains the non-ASCII whitespace character U+00A0, which looks like a separator but "
               "would become part of a token [row: 1 Fixed\xC2\xA0" "400.0 0.0 -50.0 0 0 0 0]"});
  c.push_back({"UnterminatedQuote", replace_line(6, "\"chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0"),
               "deck line 6: column 1 value \"chain must hold non-empty text inside one pair of matching quotes "
               "[row: \"chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0]"});
  c.push_back({"IdentifierTooLong", replace_line(6, std::string(65, 'c') + " 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0"),
               "deck line 6: column 1 text \"" + std::string(65, 'c') + "\" is longer than 64 characters [row: " +
                   std::string(65, 'c') + " 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0]"});
  // LINE TYPES.
  c.push_back({"LineTypeColumns", replace_line(6, "chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0"),
               "deck line 6: LINE TYPES row needs 10 cols (TypeName Diam MassDenInAir EA BA/-zeta EI Cd_n Cd_t Ca_n "
               "Ca_t), 14 cols (with GAs GJ Irt Irn after EI), or MoorDyn's 11 or 13 cols (Cd Ca CdAx CaAx then Cl "
               "[dF cF]) (found 9) [row: chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0]"});
  c.push_back({"NegativeDrag", replace_line(6, "chain 0.2 200.0 1.0e9 -1.0 0.0 -1.2 0.4 1.0 0.0"),
               "deck line 6: column 7 value \"-1.2\" is a negative drag or added-mass coefficient [row: chain 0.2 200.0 "
               "1.0e9 -1.0 0.0 -1.2 0.4 1.0 0.0]"});
  c.push_back({"DuplicateLineType", insert_after(6, "CHAIN 0.1 20.0 1.0e8 -1.0 0.0 1.2 0.4 1.0 0.0"),
               "deck line 7: duplicate LINE TYPES name \"CHAIN\" (first defined on deck line 6)"});
  c.push_back({"ViscoelasticEdBelowEs", replace_line(6, "chain 0.2 200.0 1.0e9|1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0"),
               "deck line 6: the viscoelastic dynamic stiffness Ed (EA = Es|Ed) must be finite and exceed the static "
               "Es (LINE TYPES \"chain\": Es 1e+09, Ed 1e+09)"});
  c.push_back({"BaMorePartsThanEa", replace_line(6, "chain 0.2 200.0 1.0e9 1.0e6|1.0e3 0.0 1.2 0.4 1.0 0.0"),
               "deck line 6: a LINE TYPES BA entry cannot have more bar-separated values than its EA entry (LINE "
               "TYPES \"chain\": EA \"1.0e9\", BA \"1.0e6|1.0e3\")"});
  c.push_back({"EaFourParts", replace_line(6, "chain 0.2 200.0 1|2|3|4 -1.0 0.0 1.2 0.4 1.0 0.0"),
               "deck line 6: EA \"1|2|3|4\" has 4 bar-separated parts; at most 3 (Es|alphaMBL|vbeta) are allowed "
               "[row: chain 0.2 200.0 1|2|3|4 -1.0 0.0 1.2 0.4 1.0 0.0]"});
  c.push_back({"ViscoelasticWithBending", replace_line(6, "chain 0.2 200.0 1.0e9|2.0e9 -1.0 1.0e4 1.2 0.4 1.0 0.0"),
               "deck line 6: LINE TYPES \"chain\" is viscoelastic and requires EI = 0 (EI 10000)"});
  c.push_back({"SyropeBaOnePart", replace_line(6, "chain 0.2 200.0 SYROPE:set.dat|1.5e8|20 1.0e5 0.0 1.2 0.4 1.0 0.0"),
               "deck line 6: the Syrope BA column needs two parts BA_s|BA_d (LINE TYPES \"chain\": BA \"1.0e5\")"});
  c.push_back({"SyropeNegativeAlpha", replace_line(6, "chain 0.2 200.0 SYROPE:set.dat|-1.5e8|20 1e5|1e3 0.0 1.2 0.4 1.0 0.0"),
               "deck line 6: Syrope alpha and beta must be positive (LINE TYPES \"chain\": alpha -1.5e+08, beta 20)"});
  c.push_back({"SectionColumnsMixed", replace_line(6, "chain 0.2 200.0 1.0e9 -1.0 1.0e4 1e7 0 0.1 0.2 1.2 0.4 1.0 0.0"),
               "deck line 6: LINE TYPES \"chain\" GAs GJ Irt Irn must be all 0 or all > 0 (1e+07 0 0.1 0.2)"});
  c.push_back({"LineTypeTwelveColumns", replace_line(6, "chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0 0.1 0.2"),
               "deck line 6: LINE TYPES row needs 10 cols (TypeName Diam MassDenInAir EA BA/-zeta EI Cd_n Cd_t Ca_n "
               "Ca_t), 14 cols (with GAs GJ Irt Irn after EI), or MoorDyn's 11 or 13 cols (Cd Ca CdAx CaAx then Cl "
               "[dF cF]) (found 12) [row: chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0 0.1 0.2]"});
  c.push_back({"NegativeLiftCoefficient", replace_line(6, "chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0 -0.3"),
               "deck line 6: column 11 value \"-0.3\" is a negative drag or added-mass coefficient [row: chain 0.2 "
               "200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0 -0.3]"});
  c.push_back({"DiameterOutOfRange", replace_line(6, "chain 2000 2e8 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0"),
               "deck line 6: LINE TYPES \"chain\" Diam 2000 must be at least 1e-6 m and at most 1e3 m"});
  // POINTS.
  c.push_back({"PointColumns", replace_line(9, "1 Fixed 400.0 0.0"),
               "deck line 9: POINTS row needs 5 cols (ID Type X Y Z) or 9 cols (ID Type X Y Z Mass Vol CdA Ca) (found "
               "4) [row: 1 Fixed 400.0 0.0]"});
  c.push_back({"PointType", replace_line(9, "1 Buoy 400.0 0.0 -50.0"),
               "deck line 9: POINTS type \"Buoy\" is not supported (Fixed, Coupled, Vessel, Connect, Free, Body<N>, "
               "Rod<N>A, Rod<N>B, Turbine<J>, T<J>; MoorDyn's Anchor, Fix, Fairlead, Ves, Cpld, Point, Con) [row: 1 "
               "Buoy 400.0 0.0 -50.0]"});
  c.push_back({"DuplicatePoint", replace_line(10, "1 Coupled 0.0 0.0 0.0 0 0 0 0"),
               "deck line 10: duplicate POINT id 1 (first defined on deck line 9)"});
  c.push_back({"MassOnFixedPoint", replace_line(9, "1 Fixed 400.0 0.0 -50.0 100 0 0 0"),
               "deck line 9: POINT 1 of type Fixed must have zero Mass, Vol, CdA and Ca (only Connect and Free points "
               "carry them)"});
  c.push_back({"CoordinateBeyondRange", replace_line(9, "1 Fixed 2e6 0.0 -50.0"),
               "deck line 9: POINT 1 coordinate X 2e+06 is beyond 1e6 m in magnitude"});
  c.push_back({"PointOnUndefinedBody", replace_line(10, "2 Body3 0.0 0.0 0.0"),
               "deck line 10: POINT 2 references undefined BODY id 3"});
  // LINES and SECTIONS.
  c.push_back({"QuotedAttachment", replace_line(13, "1 \"2\" 1 -"),
               "deck line 13: malformed LINES row: attachment \"2\" must be an unquoted point id or rod end (R<N>A, "
               "R<N>B) [row: 1 \"2\" 1 -]"});
  c.push_back({"AttachmentWithSuffix", replace_line(13, "1 2x 1 -"),
               "deck line 13: malformed LINES row: attachment 2x must be an unquoted point id or rod end (R<N>A, "
               "R<N>B) [row: 1 2x 1 -]"});
  c.push_back({"LineColumns", replace_line(13, "1 2 1 - extra"),
               "deck line 13: LINES row needs 3 cols (ID NodeA NodeB), 4 cols (ID NodeA NodeB Outputs), or the stock "
               "7 cols (ID LineType AttachA AttachB UnstrLen NumSegs Outputs) (found 5) [row: 1 2 1 - extra]"});
  c.push_back({"OutputsFlag", replace_line(13, "1 2 1 pX"),
               "deck line 13: LINES Outputs flag \"X\" in \"pX\" is not supported (use p, t, r or -, or MoorDyn's v, "
               "U, D, V, K, c, s, d, b) [row: 1 2 1 pX]"});
  c.push_back({"OutputsFlagCaseMatters", replace_line(13, "1 2 1 pu"),
               "deck line 13: LINES Outputs flag \"u\" in \"pu\" is not supported (use p, t, r or -, or MoorDyn's v, "
               "U, D, V, K, c, s, d, b) [row: 1 2 1 pu]"});
  c.push_back({"UndefinedPoint", replace_line(13, "1 2 9 -"), "deck line 13: LINE 1 references undefined POINT id 9"});
  c.push_back({"SameEnds", replace_line(13, "1 2 2 -"),
               "deck line 13: LINE 1 End A and End B are the same attachment (2)"});
  c.push_back({"UndefinedRod", replace_line(13, "1 2 R4A -"),
               "deck line 13: LINE 1 references undefined ROD id 4 (R4A)"});
  c.push_back({"SectionUndefinedLine", replace_line(16, "5 chain 410.0 41"),
               "deck line 16: SECTIONS row references undefined LINE id 5"});
  c.push_back({"LineWithoutSections", replace_line(16, "LineID LineType Length NumSegs"),
               "deck line 13: LINE 1 has no SECTIONS rows (a 3- or 4-column LINES row needs at least one)"});
  c.push_back({"SectionUndefinedType", replace_line(16, "1 wire 410.0 41"),
               "deck line 16: LINE 1 section 1 references undefined LINE TYPES name \"wire\""});
  c.push_back({"SectionZeroSegments", replace_line(16, "1 chain 410.0 0"),
               "deck line 16: LINE 1 section 1 NumSegs 0 must be from 1 to 1000000"});
  c.push_back({"SectionNegativeLength", replace_line(16, "1 chain -5 41"),
               "deck line 16: LINE 1 section 1 Length -5 must be > 0 and at most 1e6 m"});
  c.push_back({"SectionElementTooShort", replace_line(16, "1 chain 0.5 1000000"),
               "deck line 16: LINE 1 section 1 element length Length/NumSegs = 5e-07 m must be at least 1e-6 m"});
  c.push_back({"SectionNumSegsNotInteger", replace_line(16, "1 chain 410.0 41.5"),
               "deck line 16: column 4 value \"41.5\" is not an integer [row: 1 chain 410.0 41.5]"});
  c.push_back({"MoorDynRowWithSections", replace_line(13, "1 chain 2 1 410.0 41 -"),
               "deck line 16: LINE 1 is a 7-column MoorDyn row and cannot also have SECTIONS rows"});
  c.push_back({"FairleadBelowAnchor", replace_line(10, "2 Coupled 0.0 0.0 -60.0"),
               "deck line 13: LINE End A fairlead (NodeA) must not be below End B anchor (NodeB) (LINE 1: End A z = "
               "-60 m, End B z = -50 m)"});
  c.push_back({"EndBNotFixed", replace_line(9, "1 Coupled 400.0 0.0 -50.0"),
               "deck line 13: LINE End B (NodeB) must be a Fixed (anchor) point in a deck without dynamic points (LINE "
               "1 End B is POINT 1, Coupled)"});
  // OPTIONS.
  c.push_back({"UnknownOption", replace_line(19, "0.5 staticRelTol"),
               "deck line 19: unknown OPTION keyword \"staticRelTol\" [row: 0.5 staticRelTol]"});
  c.push_back({"PositionalWithTrailingText", replace_line(19, "airy 2.0 8.0 0.0 waves extra"),
               "deck line 19: unknown OPTION keyword \"2.0\" [row: airy 2.0 8.0 0.0 waves extra]"});
  c.push_back({"MalformedNumericOption", replace_line(19, "1/20 dtM"),
               "deck line 19: malformed numeric OPTION value \"1/20\" for dtM (write one plain number with a \".\" "
               "decimal point) [row: 1/20 dtM]"});
  c.push_back({"MalformedLogical", replace_line(19, "maybe modified_newton"),
               "deck line 19: malformed logical OPTION value \"maybe\" for modified_newton (True/T/yes/y/on/1 or "
               "False/F/no/n/off/0) [row: maybe modified_newton]"});
  c.push_back({"MalformedTensileSafety", replace_line(19, "loud tensile_safety"),
               "deck line 19: malformed tensile_safety value \"loud\" (False/F/no/n/off/0, warn/warning/monitor, or "
               "True/T/yes/y/on/1/error) [row: loud tensile_safety]"});
  c.push_back({"GravityNegative", replace_line(18, "-9.8 g"),
               "deck line 18: OPTION g value \"-9.8\" must be >= 0 and at most 1e3 m/s^2 [row: -9.8 g]"});
  c.push_back({"WaterDensityNegative", replace_line(18, "-1 rhoW"),
               "deck line 18: OPTION rhoW value \"-1\" must be >= 0 and at most 1e5 kg/m^3 [row: -1 rhoW]"});
  c.push_back({"TemplatePlaceholder", replace_line(19, "@DT@ dtM"),
               "deck line 19: OPTION dtM value \"@DT@\" is a template placeholder; substitute a value before reading "
               "the deck [row: @DT@ dtM]"});
  c.push_back({"RhoInfAboveOne", replace_line(19, "1.5 rhoInf"),
               "deck line 19: OPTION rhoInf value \"1.5\" must be in [0, 1] [row: 1.5 rhoInf]"});
  c.push_back({"IntegerOptionFraction", replace_line(19, "2.5 nModes"),
               "deck line 19: OPTION nModes value \"2.5\" must be an integer [row: 2.5 nModes]"});
  c.push_back({"RecoveryOutOfRange", replace_line(19, "2 recovery_max_substeps"),
               "deck line 19: OPTION recovery_max_substeps value \"2\" must be an integer from 4 to 65536 [row: 2 "
               "recovery_max_substeps]"});
  c.push_back({"EarlierRowStillChecked", insert_after(18, "-1 rhoInf\n0.4 rhoInf"),
               "deck line 19: OPTION rhoInf value \"-1\" must be in [0, 1] [row: -1 rhoInf]"});
  c.push_back({"IcMode", replace_line(19, "1 ICmode"),
               "deck line 19: ICmode is not an option: CableDyn always solves the static equilibrium directly; "
               "delete the row [row: 1 ICmode]"});
  c.push_back({"MuKt", replace_line(19, "0.5 mu_kT"),
               "deck line 19: OPTION mu_kT is not supported: the MoorDyn-F transverse friction maps to frictionMu "
               "with frictionMuLateral [row: 0.5 mu_kT]"});
  c.push_back({"FricDamp", replace_line(19, "200 FricDamp"),
               "deck line 19: OPTION FricDamp is not supported: CableDyn applies one seabed friction law (a stick-slip spring) set "
               "by frictionMu, frictionMuLateral and frictionMuAxial; remove the row [row: 200 FricDamp]"});
  c.push_back({"WaveKin1Standalone", replace_line(19, "1 WaveKin\n0.1 dtM\n1.0 TMax"),
               "deck line 19: OPTION WaterKin 1 (MoorDyn-C WaveKin 1) needs a host that sets the wave kinematics node "
               "by node through its API; a standalone run has no source for them", DeckUse::kStandalone});
  c.push_back({"Currents2", replace_line(19, "2 Currents"),
               "deck line 19: OPTION Currents 2 is not supported: the time-varying MoorDyn-C profile "
               "current_profile_dynamic.txt [row: 2 Currents]"});
  c.push_back({"WavesWithoutGravity", insert_after(19, "0 g\nairy 2.0 8.0 0.0 waves"),
               "deck line 21: OPTION waves requires g > 0 (the dispersion relation)"});
  c.push_back({"WavesWithoutDepth", replace_line(19, "airy 2.0 8.0 0.0 waves"),
               "deck line 19: OPTION waves requires WtrDpth"});
  c.push_back({"DynamicSolverCount", replace_line(19, "dynamic_solver 1e-8 1e-14 30"),
               "deck line 19: dynamic_solver needs 4 or 5 values: dynamic_solver rel abs max_iter backtracks "
               "[rhoInf] (found 3) [row: dynamic_solver 1e-8 1e-14 30]"});
  c.push_back({"DynamicSolverTolerance", replace_line(19, "dynamic_solver 0 1e-14 30 12"),
               "deck line 19: OPTION dynamic_solver value \"0\" must be > 0 (rel) [row: dynamic_solver 0 1e-14 30 12]"});
  c.push_back({"CurrentModel", replace_line(19, "linear 1 0 0 current"),
               "deck line 19: OPTION current model \"linear\" is not supported (none, uniform, profile) [row: linear "
               "1 0 0 current]"});
  c.push_back({"CurrentCount", replace_line(19, "uniform 1 0 current"),
               "deck line 19: OPTION current uniform (uniform vx vy vz current) needs 3 value(s), found 2 [row: "
               "uniform 1 0 current]"});
  c.push_back({"CurrentProfileLevels", replace_line(19, "profile -10 1 0 0 -10 0.5 0 0 current"),
               "deck line 19: OPTION current profile levels must differ (z1 = z2 = -10) [row: profile -10 1 0 0 -10 "
               "0.5 0 0 current]"});
  c.push_back({"WavePeriodTooShort", insert_after(19, "airy 2.0 0.01 0.0 waves"),
               "deck line 20: OPTION waves value \"0.01\" must be a wave period from 0.1 s to 1e5 s [row: airy 2.0 "
               "0.01 0.0 waves]"});
  c.push_back({"JonswapGamma", insert_after(19, "jonswap 3.0 10.0 0.5 0.0 waves"),
               "deck line 20: OPTION waves value \"0.5\" must be a JONSWAP gamma from 1 to 1e3 [row: jonswap 3.0 10.0 "
               "0.5 0.0 waves]"});
  {
    std::string trains;
    for (int i = 0; i < 17; ++i) trains += "airy 1.0 8.0 0.0 wavetrain\n";
    trains.pop_back();
    c.push_back({"TooManyWaveTrains", insert_after(19, trains),
                 "deck line 36: at most 16 wavetrain rows are allowed [row: airy 1.0 8.0 0.0 wavetrain]"});
  }
  c.push_back({"MotionAlternatives", insert_after(19, "motion.txt motionFile\nvessel.txt vesselMotion"),
               "deck line 21: OPTIONS motionFile, vesselMotion and vesselRAO are alternatives: a deck may activate "
               "only one"});
  c.push_back({"PathWithSpaces", insert_after(19, "\"my motion.txt\" motionFile"),
               "deck line 20: OPTION motionFile path \"my motion.txt\" must not contain spaces [row: \"my motion.txt\" "
               "motionFile]"});
  c.push_back({"FrictionWithoutSeabed", replace_line(19, "0.5 frictionMu"),
               "deck line 19: OPTION frictionMu needs a seabed (WtrDpth or bathymetryFile)"});
  c.push_back({"FrictionPair", insert_after(19, "0.3 frictionMuAxial"),
               "deck line 20: OPTIONS frictionMuAxial and frictionMuLateral must be both positive or both zero (axial "
               "0.3, lateral 0)"});
  c.push_back({"SeabedStiffnessZero", insert_after(19, "0 kBot"),
               "deck line 20: OPTION kBot 0 must be > 0 when the deck has a seabed"});
  c.push_back({"RangeStartAfterTMax", insert_after(19, "0.1 dtM\n10 TMax\n20 RangeStart"),
               "deck line 22: OPTION RangeStart 20 must be <= TMax 10"});
  // Standalone driver rules.
  c.push_back({"DtMWithoutTMax", insert_after(19, "0.05 dtM"), "deck line 20: dynamic run requires both dtM and TMax options",
               DeckUse::kStandalone});
  c.push_back({"TMaxNotMultiple", insert_after(19, "0.3 dtM\n1.0 TMax"),
               "deck line 21: OPTIONS TMax must be an integer multiple of dtM (TMax 1, dtM 0.3)", DeckUse::kStandalone});
  c.push_back({"CurrentNeedsClock", insert_after(19, "uniform 0.5 0 0 current"),
               "deck line 20: standalone OPTION current requires dtM and TMax", DeckUse::kStandalone});
  c.push_back({"FiniteEiNeedsClock", finite_ei_deck(),
               "deck line 17: finite-EI section (EI>0) requires a dynamic deck with dtM and TMax", DeckUse::kStandalone});
  c.push_back({"SeaStateStandalone", replace_line(19, "SEASTATE WaterKin"),
               "deck line 19: WaterKin WaveKinMod 2/SEASTATE is coupled-only", DeckUse::kStandalone});
  c.push_back({"ControlStandalone", with_section("CONTROL", "1 1"),
               "deck line 20: this entry point does not support the CONTROL section without OPTION controlFile (the "
               "Delta L time series of its channels: <path> controlFile, docs/options.md)",
               DeckUse::kStandalone});
  c.push_back({"TurbineWithoutTurbines", replace_line(10, "2 Turbine1 0.0 0.0 0.0"),
               "deck line 10: POINT 2 type Turbine1 needs turbine 1 in a TURBINES section (FAST.Farm Turbine<J> decks "
               "are consumed by the CompMooring=5 aggregate path otherwise)",
               DeckUse::kStandalone});
  c.push_back({"WavesInCoupledDeck", insert_after(19, "airy 2.0 8.0 0.0 waves"),
               "deck line 20: OPTION waves and wavetrain rows are rejected in a coupled deck: the host SeaState "
               "supplies the waves",
               DeckUse::kCoupled});
  // Optional line sections.
  c.push_back({"EndConnectionOnEi0Line", with_section("END CONNECTIONS", "1 A Rigid 0 0 -1"),
               "deck line 21: END CONNECTIONS requires a finite-EI line (LINE 1 has an EI = 0 section)"});
  c.push_back({"EndConnectionEnd", with_section("END CONNECTIONS", "1 C Rigid 0 0 -1"),
               "deck line 21: END CONNECTIONS End \"C\" must be A, EndA, End_A, B, EndB or End_B [row: 1 C Rigid 0 0 -1]"});
  c.push_back({"EndConnectionZeroDirection", with_section("END CONNECTIONS", "1 A Rigid 0 0 0", finite_ei_deck()),
               "deck line 22: END CONNECTIONS direction (EzX EzY EzZ) must be non-zero (LINE 1 End A)"});
  c.push_back({"EndConnectionDuplicate",
               with_section("END CONNECTIONS", "1 A Rigid 0 0 -1\n1 EndA 1e4 0 0 -1", finite_ei_deck()),
               "deck line 23: duplicate END CONNECTIONS row for LINE 1 End A (first on deck line 22)"});
  c.push_back({"EndConnectionColumns", with_section("END CONNECTIONS", "1 A Rigid 0 0 -1 Free 1 0"),
               "deck line 21: END CONNECTIONS row needs 6 columns (LineID End Stiffness EzX EzY EzZ), or 10 or 11 with "
               "the torsion columns (TorsStiffness NxX NxY NxZ [Pretwist]) (found 9) [row: 1 A Rigid 0 0 -1 Free 1 0]"});
  c.push_back({"EquivalentBuoyancyUnknownType", with_section("EQUIVALENT BUOYANCY", "buoy 0.3 -80"),
               "deck line 21: EQUIVALENT BUOYANCY references undefined LINE TYPES name \"buoy\""});
  c.push_back({"EquivalentBuoyancyNegativeMass", with_section("EQUIVALENT BUOYANCY", "chain 0.1 -1000"),
               "deck line 21: EQUIVALENT BUOYANCY for line type \"chain\" would need a negative dry mass "
               "(-93.9213 kg/m): the uplift exceeds the weight of the displaced water"});
  c.push_back({"AttachmentOnEi0Line", with_section("ATTACHMENTS", "1 20.0 100 0 0 0"),
               "deck line 21: ATTACHMENTS require a finite-EI line (LINE 1)"});
  c.push_back({"AttachmentPitch", with_section("ATTACHMENTS", "1 10:0:50 100 0 0 0", finite_ei_deck()),
               "deck line 22: ATTACHMENTS series \"10:0:50\" needs a positive pitch"});
  c.push_back({"AttachmentBeyondLine", with_section("ATTACHMENTS", "1 500 100 0 0 0", finite_ei_deck()),
               "deck line 22: ATTACHMENTS arc length \"500\" lies beyond LINE 1 (unstretched length 410 m)"});
  c.push_back({"AttachmentEmpty", with_section("ATTACHMENTS", "1 20 0 0 0 1.0", finite_ei_deck()),
               "deck line 22: ATTACHMENTS row has zero Mass, Volume, CdA and CdAx: it would add nothing"});
  c.push_back({"FailureSequence", with_section("FAILURE", "2 P2 1 10 0"),
               "deck line 21: FAILURE FailIDs must be sequential from 1 (this row has FailID 2, expected 1)"});
  c.push_back({"FailureRodEnd", with_section("FAILURE", "1 R1A 1 10 0"),
               "deck line 21: FAILURE at a rod end (R<n>A/R<n>B) is not supported (\"R1A\") [row: 1 R1A 1 10 0]"});
  c.push_back({"FailureTrailing", with_section("FAILURE", "1 P2 1, 2 10 0"),
               "deck line 21: FAILURE row has trailing content (write the line list comma-separated without spaces, "
               "as 1,2) [row: 1 P2 1, 2 10 0]"});
  c.push_back({"FailureNoTrigger", with_section("FAILURE", "1 P2 1 0 0"),
               "deck line 21: FAILURE needs FailTime > 0 or FailTen > 0"});
  c.push_back({"FailureLineNotAttached",
               with_section("FAILURE", "1 P9 1 10 0", replace_line(10, "2 Coupled 0.0 0.0 0.0\n9 Fixed 5 0 -50")),
               "deck line 22: FAILURE 1 lists line 1, which is not attached to point 9"});
  c.push_back({"ControlTwice", with_section("CONTROL", "1 1\n2 1"),
               "deck line 22: line 1 is assigned to more than one CONTROL channel"});
  c.push_back({"SyropeIcBeforeLines", insert_after(10, "------ SYROPE IC ------\n1 2e6 1e6"),
               "deck line 12: SYROPE IC must come after the LINES section that defines its lines [row: 1 2e6 1e6]"});
  c.push_back({"SyropeIcSpaces", with_section("SYROPE IC", "1 2 2e6 1e6"),
               "deck line 21: SYROPE IC line list \"1 2\" must separate line ids with commas, not spaces [row: 1 2 2e6 "
               "1e6]"});
  c.push_back({"SyropeIcTensions", with_section("SYROPE IC", "1 1e6 2e6"),
               "deck line 21: SYROPE IC needs Tmax0 >= Tmean0 >= 0 and Tmax0 > 0 (Tmax0 1e+06, Tmean0 2e+06)"});
  c.push_back({"AttachmentTwoMovingEnds",
               with_section("ATTACHMENTS", "1 20 100 0 0 0", replace_line(10, "1 Free 400.0 0.0 -50.0", finite_ei_deck())),
               "deck line 22: ATTACHMENTS need a finite-EI line with Fixed End B (LINE 1; the two-moving-end route "
               "rejects them)"});
  c.push_back({"ClampedEndOnFreePoint",
               with_section("END CONNECTIONS", "1 A Rigid 0 0 -1", replace_line(11, "2 Free 0.0 0.0 -10.0", finite_ei_deck())),
               "deck line 22: a clamped or elastic END CONNECTION needs its end on a Fixed, Coupled/Vessel or Rigid6 "
               "Body<N> point or a rod end (LINE 1 End A is on POINT 2, Free)"});
  c.push_back({"TorsionWithAttachments",
               with_section("END CONNECTIONS",
                            "1 A Rigid 0 0 -1 Rigid 0 1 0\n1 B Rigid 1 0 0 Rigid 0 1 0\n--- ATTACHMENTS ---\n1 20 100 0 0 0",
                            replace_line(16, "1 tors 410.0 41",
                                         replace_line(6, "tors 0.2 200.0 1.0e9 -1.0 1.0e4 1e8 5e4 0.1 0.2 1.2 0.4 1.0 0.0"))),
               "deck line 24: torsion is not combined with ATTACHMENTS in this build (LINE 1)"});
  c.push_back({"TorsionNeedsExplicitGj",
               with_section("END CONNECTIONS", "1 A Rigid 0 0 -1 Rigid 0 1 0\n1 B Rigid 1 0 0 1e3 0 1 0", finite_ei_deck()),
               "deck line 17: line 1 is torsionally restrained at both ends: its LINE TYPES row \"cable\" must give an "
               "explicit GJ > 0 (the 14-column row)"});
  c.push_back({"FrictionWithFreePoint", insert_after(19, "0.5 frictionMu", replace_line(10, "2 Free 0.0 0.0 -10.0")),
               "deck line 20: seabed friction is not supported on decks with Connect/Free points, bodies or rods on "
               "this route (coupled Rigid6/ROD decks, point decks and the staggered body scheme)"});
  c.push_back({"StreamWaveTooHigh", insert_after(19, "stream 45 10 0 waves"),
               "deck line 20: OPTION waves stream height 45 m exceeds 0.8 WtrDpth (40 m)"});
  c.push_back({"ModesNeedAFlatSeabed", replace_line(19, "3 nModes"),
               "deck line 19: OPTION nModes needs a deck of lines between Fixed and Coupled/Vessel points on a flat "
               "WtrDpth seabed",
               DeckUse::kStandalone});
  c.push_back({"SyropeNeedsClock", replace_line(6, "chain 0.14 22.4 SYROPE:s.dat|1.5e8|23 5e10|1e5 0.0 1.0 0.0 1.0 0.0"),
               "deck line 13: a Syrope line needs a dynamic deck with dtM and TMax; it has no static output (LINE 1)",
               DeckUse::kStandalone});
  c.push_back({"VesselMotionWithRods",
               with_section("ROD TYPES", "r 1 100 1 1 0 0\n--- RODS ---\n1 r Free 0 0 -5 0 0 5 2",
                            insert_after(19, "v.txt vesselMotion")),
               "deck line 20: OPTIONS vesselMotion and vesselRAO are not supported on decks with RODS or Rigid6 "
               "BODIES"});
  // Objects.
  c.push_back({"BodyColumns", with_section("BODIES", "1 Rigid6 0 0 0 0 0 0 1e4 10 0 0 0 1 1 1e4"),
               "deck line 21: BODIES row needs 15 cols (ID Type X Y Z Roll Pitch Yaw Mass Vol C33 C44 C55 CdA Ca) plus "
               "optional Ixx Iyy Izz, or the 14 cols of a MoorDyn v2 row (ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG I "
               "Volume CdA Ca) (found 16) [row: 1 Rigid6 0 0 0 0 0 0 1e4 10 0 0 0 1 1 1e4]"});
  c.push_back({"BodyAttachment", with_section("BODIES", "1 Pinned 0 0 -5 0 0 0 0 0 0 0 0 0"),
               "deck line 21: BODIES attachment \"Pinned\" is not supported in a MoorDyn v2 row (Free, Fixed, "
               "Coupled, Vessel, CoupledPinned) [row: 1 Pinned 0 0 -5 0 0 0 0 0 0 0 0 0]"});
  c.push_back({"BodyCoupledPinnedNegativeVolume", with_section("BODIES", "1 CoupledPinned 0 0 -5 0 0 0 0 0 0 -1 0 0"),
               "deck line 21: Coupled BODY 1 requires Mass, Ixx, Iyy, Izz, Vol, CdA, Ca >= 0"});
  c.push_back({"Rigid6WithoutInertia", with_section("BODIES", "1 Rigid6 0 0 0 0 0 0 1e4 10 0 0 0 1 1"),
               "deck line 21: Rigid6 BODY 1 requires Mass/Ixx/Iyy/Izz > 0 (a Rigid6 row needs the trailing Ixx Iyy "
               "Izz: 18 columns)"});
  c.push_back({"BodyAnisotropicDrag", with_section("BODIES", "1 Free 0 0 0 0 0 0 1e4 0 1e5 10 1|2|1 0"),
               "deck line 21: BODIES CdA \"1|2|1\" is anisotropic, which is not supported (the body drag is isotropic) "
               "[row: 1 Free 0 0 0 0 0 0 1e4 0 1e5 10 1|2|1 0]"});
  c.push_back({"Point3TwoAttachments",
               with_section("BODIES", "1 Point3 0 0 0 0 0 0 1e4 10 0 0 0 1 1",
                            replace_line(10, "2 Body1 0.0 0.0 0.0\n3 Body1 1.0 0.0 0.0")),
               "deck line 22: Point3 BODY 1 currently supports exactly one Body<N> attachment point (found 2)"});
  c.push_back({"ExternalLoadOnPoint3",
               with_section("BODIES", "1 Point3 0 0 0 0 0 0 1e4 10 0 0 0 1 1\n--- EXTERNAL LOADS ---\n1 Body1 0 0 0 G",
                            replace_line(10, "2 Body1 0.0 0.0 0.0")),
               "deck line 23: EXTERNAL LOADS apply to Rigid6 bodies only (BODY 1 is Point3)"});
  c.push_back({"ExternalLoadOnRod", with_section("EXTERNAL LOADS", "1 Rod1 0 0 0 G"),
               "deck line 21: EXTERNAL LOADS on rod and point objects are not supported (\"Rod1\"); they apply to "
               "Rigid6 bodies only [row: 1 Rod1 0 0 0 G]"});
  c.push_back({"RodTypesMigration", with_section("ROD TYPES", "Name Diam Mass Cd Ca CdAx CaAx\ncan 2 1500 0.8 1 0 0"),
               "deck line 21: ROD TYPES columns 6-7 are the MoorDyn CdEnd CaEnd, but this header names \"CdAx\" there "
               "(the column order of earlier CableDyn decks): move the axial coefficients to columns 8-9 (CdAx CaAx) "
               "and set CdEnd CaEnd (0 keeps the earlier model) [row: Name Diam Mass Cd Ca CdAx CaAx]"});
  c.push_back({"RodCoupledPinned", with_section("ROD TYPES", "can 2 1500 0.8 1 0 0\n--- RODS ---\n1 can CoupledPinned 0 0 0 0 0 5 4"),
               "deck line 23: RODS type \"CoupledPinned\" is not supported (CoupledPinned and VesselPinned rods are "
               "rejected by name) [row: 1 can CoupledPinned 0 0 0 0 0 5 4]"});
  c.push_back({"RodUndefinedType", with_section("RODS", "1 can Free 0 0 0 0 0 5 4"),
               "deck line 21: ROD 1 references undefined ROD TYPES name \"can\""});
  c.push_back({"RodZeroLength", with_section("ROD TYPES", "can 2 1500 0.8 1 0 0\n--- RODS ---\n1 can Free 0 0 0 0 0 0 4"),
               "deck line 23: ROD endpoints must define a positive length (ROD 1)"});
  c.push_back({"RodEndPointTwice",
               with_section("ROD TYPES", "can 2 1500 0.8 1 0 0\n--- RODS ---\n1 can Free 0 0 -5 0 0 5 4",
                            replace_line(10, "2 Rod1A 0.0 0.0 0.0\n3 Rod1A 0.0 0.0 0.0")),
               "deck line 11: a ROD may have at most one Rod<N>A point and one Rod<N>B point (ROD 1 End A: POINTS 2 "
               "and 3)"});
  // OUTPUTS.
  c.push_back({"ChannelTooLong", replace_line(21, "FairTen1 " + std::string(65, 'x')),
               "deck line 21: OUTPUTS channel name \"" + std::string(65, 'x') + "\" is longer than 64 characters [row: "
               "FairTen1 " + std::string(65, 'x') + "]"});
  return c;
}

class DeckMalformed : public ::testing::TestWithParam<Case> {};

TEST_P(DeckMalformed, ThrowsTheExactMessageOnTheRightLine) {
  const Case& c = GetParam();
  EXPECT_EQ(first_error(c.deck, c.use), c.message);
}

INSTANTIATE_TEST_SUITE_P(Decks, DeckMalformed, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) { return std::string(param_info.param.name); });

TEST(DeckMalformedCases, AtLeastFortyAndAllDistinct) {
  const std::vector<Case> all = cases();
  EXPECT_GE(all.size(), 40u);
  std::set<std::string> names;
  for (const Case& c : all) EXPECT_TRUE(names.insert(c.name).second) << c.name;
}

TEST(DeckMalformedBase, TheBaseDeckIsValidForEveryUse) {
  EXPECT_EQ(first_error(base_deck(), DeckUse::kAny), "");
  EXPECT_EQ(first_error(base_deck(), DeckUse::kStandalone), "");
  EXPECT_EQ(first_error(base_deck(), DeckUse::kCoupled), "");
}

}  // namespace
}  // namespace cabledyn::deck
