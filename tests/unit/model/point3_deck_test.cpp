// Unit: Point3 BODIES (docs/points.md "Point3 buoys"). A Point3 body's one attachment point is a
// free point with the body's Mass/Vol/CdA/Ca, at the body's reference plus the point's offset.
//  * Verification: a Point3 buoy on a vertical line from its anchor rises to the closed-form
//    height z_a + L + (B L - w L^2 / 2) / EA (B the buoy's net buoyancy, w the line's submerged
//    weight per length) and pulls the line with B.
//  * Equivalence (structural, not a verification): the same buoy written as a Free point gives the
//    same statics and the same march, bit for bit.
//  * Refusals by name: a Point3 with C33, a Body<N> channel of a Point3, a Point3 attachment point with its own properties (the validator's), a
//    finite-EI line on a Point3 buoy.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665;
constexpr double kBuoyMass = 200.0, kBuoyVolume = 1.5;
constexpr double kLineMass = 20.0, kLineDiameter = 0.05, kEA = 2.0e7, kLength = 40.0;

std::string types(double ei) {
  return "CableDyn test deck\n"
         "--------------------- LINE TYPES ---------------------\n"
         "TypeName Diam MassDenInAir EA BA EI Cd_n Cd_t Ca_n Ca_t\n"
         "(-) (m) (kg/m) (N) (N-s) (N-m^2) (-) (-) (-) (-)\n"
         "rope 0.05 20.0 2.0e7 -1.0 " + std::to_string(ei) + " 1.2 0.5 1.0 0.0\n";
}

constexpr const char* kTail =
    "--------------------- LINES ---------------------\n"
    "ID NodeA NodeB Outputs\n(-) (-) (-) (-)\n"
    "1 1 2 -\n"
    "--------------------- SECTIONS ---------------------\n"
    "LineID LineType Length NumSegs\n(-) (-) (m) (-)\n"
    "1 rope 40.0 20\n"
    "--------------------- OPTIONS ---------------------\n"
    "100.0 WtrDpth\n0.05 dtM\n2.0 TMax\n";

// A Point3 BODY at (3, 0, -62) whose point sits 2 m below it, so the point starts at (3, 0, -64),
// off the anchor's vertical; the statics bring it above the anchor at (0, 0, -100).
std::string point3_deck(const std::string& body_extra = "0.0", const std::string& point_props = "",
                        double ei = 0.0, const std::string& options = "") {
  return types(ei) +
         "--------------------- BODIES ---------------------\n"
         "ID Type X Y Z Roll Pitch Yaw Mass Vol C33 C44 C55 CdA Ca\n"
         "(-) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m3) (N/m) (Nm/rad) (Nm/rad) (m2) (-)\n"
         "1 Point3 3.0 0.0 -62.0 0 0 0 200.0 1.5 " + body_extra + " 0 0 0.8 0.5\n"
         "--------------------- POINTS ---------------------\n"
         "ID Type X Y Z Mass Vol CdA Ca\n(-) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
         "1 Body1 0.0 0.0 -2.0 " + (point_props.empty() ? "0 0 0 0" : point_props) + "\n"
         "2 Fixed 0.0 0.0 -100.0 0 0 0 0\n" + kTail + options;
}

std::string free_point_deck(const std::string& options) {
  return types(0.0) +
         "--------------------- POINTS ---------------------\n"
         "ID Type X Y Z Mass Vol CdA Ca\n(-) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
         "1 Free 3.0 0.0 -64.0 200.0 1.5 0.8 0.5\n"
         "2 Fixed 0.0 0.0 -100.0 0 0 0 0\n" + kTail + options;
}

std::filesystem::path write_deck(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = test::scratch_dir("point3_" + name);
  std::ofstream(dir / "deck.dat") << text;
  return dir / "deck.dat";
}

std::string refusal(const std::string& name, const std::string& text) {
  try {
    deck_to_spec(deck::read_deck(write_deck(name, text)));
  } catch (const deck::DeckError& error) {
    return error.what();
  }
  return "";
}

TEST(Point3Deck, BuoyOnAVerticalLineRisesToTheClosedFormHeight) {
  Model model(deck_to_spec(deck::read_deck(write_deck("vertical", point3_deck()))));
  model.solve_statics();
  const PointResult& buoy = model.points()[model.point_index(1)];
  ASSERT_EQ(buoy.kind, PointKind::kFree);
  const double net_buoyancy = (kRho * kBuoyVolume - kBuoyMass) * kG;
  const double area = 0.25 * 3.141592653589793 * kLineDiameter * kLineDiameter;
  const double w = (kLineMass - kRho * area) * kG;
  const double height = kLength + (net_buoyancy * kLength - 0.5 * w * kLength * kLength) / kEA;
  EXPECT_NEAR(buoy.motion.position.x(), 0.0, 1e-6);
  EXPECT_NEAR(buoy.motion.position.y(), 0.0, 1e-6);
  EXPECT_NEAR(buoy.motion.position.z(), -100.0 + height, 1e-6);
  // The line pulls the buoy down with its net buoyancy.
  EXPECT_NEAR(buoy.force.z(), -net_buoyancy, 1e-9 * net_buoyancy);
}

TEST(Point3Deck, IsTheSameFreePointAsTheEquivalentFreeRow) {
  // Structural: both decks must build the same free point, so every number agrees bit for bit.
  // bodyIC deck: released at rest from (3, 0, -64), off the anchor's vertical, so it swings.
  const std::string release = "deck bodyIC\n";
  Model buoy(deck_to_spec(deck::read_deck(write_deck("as_point3", point3_deck("0.0", "", 0.0, release)))));
  Model free(deck_to_spec(deck::read_deck(write_deck("as_free", free_point_deck(release)))));
  for (Model* model : {&buoy, &free}) {
    model->solve_statics();
    model->start_dynamics();
  }
  for (int step = 0; step < 40; ++step) {
    buoy.advance(0.05);
    free.advance(0.05);
  }
  const PointResult& a = buoy.points()[buoy.point_index(1)];
  const PointResult& b = free.points()[free.point_index(1)];
  EXPECT_EQ(a.motion.position, b.motion.position);
  EXPECT_EQ(a.motion.velocity, b.motion.velocity);
  EXPECT_EQ(a.force, b.force);
  EXPECT_GT(a.motion.velocity.norm(), 1e-3);  // it did move
}

TEST(Point3Deck, WhatAPoint3CannotCarryIsRefusedByName) {
  const std::string c33 = refusal("c33", point3_deck("5000.0"));
  EXPECT_NE(c33.find("Point3 BODY 1 has C33 = 5000"), std::string::npos) << c33;
  EXPECT_NE(c33.find("deck line"), std::string::npos) << c33;
  const std::string own = refusal("own", point3_deck("0.0", "10 0 0 0"));
  EXPECT_NE(own.find("POINT 1 of type Body1 must have zero Mass, Vol, CdA and Ca"), std::string::npos) << own;
  const std::string channel = refusal("channel", point3_deck() + "--------------------- OUTPUTS ---------------------\n"
                                                                   "\"Point1pz\"\n\"Body1Pz\"\nEND\n");
  EXPECT_NE(channel.find("\"Body1Pz\": BODY 1 is a Point3 buoy"), std::string::npos) << channel;
  const std::string bending = refusal("bending", point3_deck("0.0", "", 1.0e3));
  EXPECT_NE(bending.find("End A on POINT 1, a Free/Connect point or a Point3 buoy, cannot be run"), std::string::npos)
      << bending;
}

}  // namespace
}  // namespace cabledyn::model
