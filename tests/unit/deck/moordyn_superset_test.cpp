// Unit: the MoorDyn v2 constructs our deck accepts beyond the original (docs/deck_format.md,
// "Superset of the original"), each read to the values MoorDyn v2 gives it (MoorDyn2.cpp,
// ReadInFile / readLineProps / readOptionsLine), on small edits of the base deck.
#include <gtest/gtest.h>

#include "cabledyn_core/deck/sections.hpp"
#include "deck_test_support.hpp"

namespace cabledyn::deck {
namespace {

using test::base_deck;
using test::insert_after;
using test::replace_line;

Deck parse(const std::string& text, DeckUse use = DeckUse::kAny) {
  ParseSettings settings;
  settings.use = use;
  return parse_deck(text, "x.dat", settings);
}

TEST(DeckMoorDynSuperset, AHeaderWithTrailingTextOpensTheLongestKnownSection) {
  const HeaderMatch types = match_header("----- LINE TYPES Chain studless 0.018m -----");
  EXPECT_EQ(types.result, HeaderMatch::Result::kSection);
  EXPECT_EQ(types.kind, SectionKind::kLineTypes);
  EXPECT_EQ(types.description, "CHAIN STUDLESS 0.018M");
  const HeaderMatch options = match_header("--- SOLVER OPTIONS for the MHK rotor ---");
  EXPECT_EQ(options.kind, SectionKind::kOptions);
  EXPECT_EQ(options.description, "FOR THE MHK ROTOR");
  EXPECT_EQ(match_header("--- END CONNECTIONS of the cable ---").kind, SectionKind::kEndConnections);
  EXPECT_EQ(match_header("--- POINT LIST ---").kind, SectionKind::kPoints);
  EXPECT_EQ(match_header("--- LINE LIST ---").kind, SectionKind::kLines);
  EXPECT_EQ(match_header("--- BODY PROPERTIES ---").kind, SectionKind::kBodies);
  // A name must be followed by a space: LINESX is no section, and END alone still closes.
  EXPECT_EQ(match_header("--- LINESX ---").result, HeaderMatch::Result::kUnknown);
  EXPECT_EQ(match_header("--- END ---").result, HeaderMatch::Result::kCloser);
  const Deck deck = parse(replace_line(3, "------- LINE TYPES Chain studless 0.018m -------"));
  ASSERT_EQ(deck.line_types.size(), 1u);
  EXPECT_EQ(deck.line_types[0].diameter, 0.2);
}

TEST(DeckMoorDynSuperset, TheStaleCanCatCdnCdtHeaderReadsByPositionAsMoorDynDoes) {
  const std::string values = "chain 0.2 200.0 1.0e9 -1.0 0.0 1.1 0.2 1.3 0.4";
  const Deck v1 = parse(replace_line(6, values, replace_line(4, "LineType Diam Mass EA BA EI Can Cat Cdn Cdt")));
  const LineType& moordyn = v1.line_types[0];
  EXPECT_EQ(moordyn.column_order, HydroColumnOrder::kMoorDyn);
  EXPECT_EQ(moordyn.cd_normal, 1.1);      // Cd
  EXPECT_EQ(moordyn.ca_normal, 0.2);      // Ca
  EXPECT_EQ(moordyn.cd_tangential, 1.3);  // CdAx
  EXPECT_EQ(moordyn.ca_tangential, 0.4);  // CaAx
  // Cdn first is a CableDyn-order header read by its names.
  const Deck named = parse(replace_line(6, values, replace_line(4, "Name Diam Mass EA BA EI Cdn Cdt Can Cat")));
  EXPECT_EQ(named.line_types[0].column_order, HydroColumnOrder::kCableDyn);
  EXPECT_EQ(named.line_types[0].cd_tangential, 0.2);
  EXPECT_EQ(named.line_types[0].ca_normal, 1.3);
}

TEST(DeckMoorDynSuperset, ElevenAndThirteenColumnRowsCarryTheVivColumnsInMoorDynOrder) {
  const Deck eleven = parse(replace_line(6, "chain 0.2 200.0 1.0e9 -1.0 0.0 1.1 0.2 1.3 0.4 0.9"));
  const LineType& a = eleven.line_types[0];
  EXPECT_EQ(a.column_order, HydroColumnOrder::kMoorDyn);  // even under a Cd_t header
  EXPECT_EQ(a.cd_normal, 1.1);
  EXPECT_EQ(a.ca_normal, 0.2);
  EXPECT_EQ(a.cd_tangential, 1.3);
  EXPECT_EQ(a.ca_tangential, 0.4);
  ASSERT_TRUE(a.viv);
  EXPECT_EQ(a.viv->lift_coefficient, 0.9);
  EXPECT_EQ(a.viv->frequency_range, 0.08);  // MoorDyn's Thorsen defaults
  EXPECT_EQ(a.viv->frequency_centre, 0.18);
  const Deck thirteen = parse(replace_line(6, "chain 0.2 200.0 1.0e9 -1.0 0.0 1.1 0.2 1.3 0.4 0.9 0.1 0.2"));
  ASSERT_TRUE(thirteen.line_types[0].viv);
  EXPECT_EQ(thirteen.line_types[0].viv->frequency_range, 0.1);
  EXPECT_EQ(thirteen.line_types[0].viv->frequency_centre, 0.2);
  EXPECT_FALSE(parse(base_deck()).line_types[0].viv);
}

TEST(DeckMoorDynSuperset, MoorDynPointWordsNameTheSameKinds) {
  for (const auto& [word, kind] : {std::pair{"Anchor", PointKind::kFixed}, std::pair{"FIX", PointKind::kFixed}}) {
    const Deck deck = parse(replace_line(9, std::string("1 ") + word + " 400.0 0.0 -50.0 0 0 0 0"));
    EXPECT_EQ(find_point(deck, 1)->kind, kind) << word;
    EXPECT_EQ(find_point(deck, 1)->type_as_written, word);
  }
  for (const char* word : {"Cpld", "Fairlead", "ves"}) {
    const Deck deck = parse(replace_line(10, std::string("2 ") + word + " 0.0 0.0 0.0 0 0 0 0"));
    EXPECT_EQ(find_point(deck, 2)->kind, PointKind::kCoupled) << word;
  }
  for (const char* word : {"Point", "Con"}) {
    const Deck deck = parse(insert_after(10, std::string("3 ") + word + " 0.0 0.0 -10.0 0 0 0 0"));
    EXPECT_EQ(find_point(deck, 3)->kind, PointKind::kConnect) << word;
  }
}

TEST(DeckMoorDynSuperset, MoorDynLineOutputLettersAreKeptApartFromOurs) {
  const Deck deck = parse(replace_line(13, "1 2 1 pUvDUr"));
  const LineOutputs& outputs = deck.lines[0].outputs;
  EXPECT_TRUE(outputs.positions);
  EXPECT_FALSE(outputs.tensions);
  EXPECT_TRUE(outputs.range_graph);
  EXPECT_EQ(outputs.moordyn_flags, "UvD");  // once each, in the order written
  EXPECT_EQ(outputs.as_written, "pUvDUr");
  EXPECT_TRUE(parse(base_deck()).lines[0].outputs.moordyn_flags.empty());
}

TEST(DeckMoorDynSuperset, MoorDynOptionSpellingsSetTheSameKeys) {
  const Deck deck = parse(insert_after(19, "3.0 ICDfac\n0.5 ICdt\n20 ICTmax\n0.01 ICthresh\n1 GenDynamicIC\n"
                                           "state.ic ICfile\n0 outswitch"));
  const Options& o = deck.options;
  EXPECT_EQ(*o.cd_scale_ic.value, 3.0);
  EXPECT_EQ(o.cd_scale_ic.line, 20);
  EXPECT_EQ(*o.dt_ic.value, 0.5);
  EXPECT_EQ(*o.t_max_ic.value, 20.0);
  EXPECT_EQ(*o.thresh_ic.value, 0.01);
  EXPECT_EQ(*o.ic_gen_dynamic.value, 1.0);
  EXPECT_EQ(o.file_ic.value->as_written, "state.ic");
  EXPECT_EQ(*o.out_switch.value, 0.0);
  EXPECT_EQ(o.out_switch.line, 26);
  EXPECT_EQ(o.records.back().keyword, std::string("OutSwitch"));
  EXPECT_EQ(o.records.back().keyword_as_written, "outswitch");
}

TEST(DeckMoorDynSuperset, WeightlessAndVacuumDecksAreRead) {
  const Deck deck = parse(insert_after(19, "0 g\n0.0 WtrDnsty"));
  EXPECT_EQ(deck.options.gravity.value, 0.0);
  EXPECT_EQ(deck.options.gravity.line, 20);
  EXPECT_EQ(deck.options.water_density.value, 0.0);
  // In vacuum nothing floats: the base chain (200 kg/m) is not net-buoyant at any rhoW below
  // 200 / (pi 0.2^2 / 4) = 6366 kg/m^3, and is above it.
  EXPECT_FALSE(is_net_buoyant(deck, deck.line_types[0]));
  const Deck dense = parse(insert_after(19, "6400 rhoW"));
  EXPECT_TRUE(is_net_buoyant(dense, dense.line_types[0]));
  const Deck light = parse(insert_after(19, "6300 rhoW"));
  EXPECT_FALSE(is_net_buoyant(light, light.line_types[0]));
}

TEST(DeckMoorDynSuperset, ANetBuoyantEiZeroSectionIsReadAndNamedByIsNetBuoyant) {
  const Deck deck = parse(replace_line(6, "chain 0.2 20.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0"));
  EXPECT_TRUE(is_net_buoyant(deck, deck.line_types[0]));  // 20 < 1025 pi 0.04 / 4 = 32.2 kg/m
  // A finite-EI type is never "net-buoyant" in this sense (the lazy-wave section floats).
  const Deck cable = parse(replace_line(6, "chain 0.2 20.0 1.0e9 -1.0 1.0e4 1.2 0.4 1.0 0.0"));
  EXPECT_FALSE(is_net_buoyant(cable, cable.line_types[0]));
}

TEST(DeckMoorDynSuperset, WaveKinOneIsAHostDeckAndDepthBesideABathymetryFileIsRead) {
  const Deck host = parse(replace_line(19, "1 WaveKin"), DeckUse::kCoupled);
  EXPECT_EQ(host.options.water_kin.value.kind, WaterKinSpec::Kind::kMoorDynC1);
  EXPECT_EQ(host.options.water_kin.line, 19);
  const Deck both = parse(insert_after(19, "floor.txt SeafloorFile"));
  EXPECT_EQ(*both.options.water_depth.value, 50.0);
  EXPECT_EQ(both.options.bathymetry_file.value->resolved, "floor.txt");
}

TEST(DeckMoorDynSuperset, CoupledPinnedBodiesAreRead) {
  const Deck deck = parse(insert_after(21, "--- BODIES ---\n1 CoupledPinned 0 0 -5 0 0 0 100 0 0 0 0 0"));
  ASSERT_EQ(deck.bodies.size(), 1u);
  EXPECT_EQ(deck.bodies[0].kind, BodyKind::kCoupledPinned);
  EXPECT_EQ(deck.bodies[0].mass, 100.0);
  EXPECT_EQ(deck.bodies[0].form, BodyRowForm::kMoorDyn);
}

}  // namespace
}  // namespace cabledyn::deck

namespace cabledyn::deck {
namespace {

TEST(DeckMoorDynSuperset, AMoorDynDeckWithoutTMaxRunsItsStaticsButACableDynDeckDoesNot) {
  const std::string banner = "--------------------- MoorDyn Input File ---------------------";
  const std::string dt_only = test::insert_after(19, "0.001 dtM");
  // MoorDyn's own decks give dtM and leave the duration to the host: statics only.
  const std::string moordyn = test::replace_line(1, banner, dt_only);
  EXPECT_EQ(test::first_error(moordyn, DeckUse::kStandalone), "");
  const Deck deck = parse(moordyn, DeckUse::kStandalone);
  EXPECT_TRUE(deck.moordyn_banner);
  EXPECT_TRUE(deck.options.dt_m.value.has_value());
  EXPECT_FALSE(deck.options.t_max.value.has_value());
  // The original's rule for its own decks: both or neither.
  EXPECT_NE(test::first_error(dt_only, DeckUse::kStandalone).find("dynamic run requires both dtM and TMax"),
            std::string::npos);
  EXPECT_FALSE(parse(dt_only).moordyn_banner);
  // TMax without dtM stays an error even in a MoorDyn deck.
  EXPECT_NE(test::first_error(test::replace_line(1, banner, test::insert_after(19, "60 TMax")), DeckUse::kStandalone)
                .find("dynamic run requires both dtM and TMax"),
            std::string::npos);
  // A statics-only MoorDyn deck still refuses what only a time-domain run can use.
  EXPECT_NE(test::first_error(test::insert_after(20, "uniform 0.5 0 0 current", moordyn), DeckUse::kStandalone)
                .find("standalone OPTION current requires dtM and TMax"),
            std::string::npos);
}

TEST(DeckMoorDynSuperset, AStaticsOnlyMoorDynDeckKeepsItsFrictionCoefficient) {
  const std::string friction = test::insert_after(19, "0.5 FrictionCoefficient");
  // MoorDyn's WD00x0_Chain decks: no dtM, no TMax, a friction coefficient for the host's run.
  const std::string moordyn = test::replace_line(1, "MoorDyn v2 input file", friction);
  EXPECT_EQ(test::first_error(moordyn, DeckUse::kStandalone), "");
  EXPECT_EQ(parse(moordyn).options.friction_mu.value, 0.5);
  EXPECT_NE(test::first_error(friction, DeckUse::kStandalone).find("standalone OPTION frictionMu requires dtM and TMax"),
            std::string::npos);
}

}  // namespace
}  // namespace cabledyn::deck
