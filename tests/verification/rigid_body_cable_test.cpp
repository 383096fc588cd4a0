// Verification: a finite-EI cable pinned at End A to a free Rigid6 body on the staggered body
// scheme (spec "Mixed topologies": the cable's End A driven with its attachment's predicted
// motion, End B held, its end force a point load on the body; pinned, so no moment; "Rigid-body
// initial condition": it enters the body statics with its axial stiffness and weight only).
//  * As EI falls the buoy's motion in waves tends to that with the same line at EI = 0 (the EI = 0
//    line path, verified on its own): the largest difference in surge, heave and pitch is a small
//    fraction of the motion's range and shrinks from EI = 1e4 to 1e3 N m^2.
//  * At rest the buoy holds its static pose: the cable's bending end force differs from its
//    EI = 0 surrogate of the statics by about 1e-3 of its tension, and the pose drifts by a
//    correspondingly small amount.
//  * What the staggered scheme cannot carry is refused by name: End B on the body, a clamped End A.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

// The original's rigid6_buoy.dat (a 20 t, 40 m^3 buoy 20 m down on three taut polyester legs)
// without its current, plus a 110 m cable from the buoy's keel point to an anchor 60 m away.
std::string buoy_deck(const std::string& cable_ei, const std::string& waves, const std::string& extra = {}) {
  return "buoy with a cable\n"
         "--------------------- LINE TYPES ---------------------\n"
         "TypeName Diam MassDenInAir EA BA EI Cd_n Cd_t Ca_n Ca_t\n"
         "(-) (m) (kg/m) (N) (N-s) (N-m^2) (-) (-) (-) (-)\n"
         "poly 0.12 15.0 5.0e7 -1.0 0.0 1.2 0.2 1.0 0.0\n"
         "cable 0.10 20.0 5.0e8 -1.0 " + cable_ei + " 1.2 0.1 1.0 0.0\n"
         "--------------------- BODIES ---------------------\n"
         "ID Type X Y Z Roll Pitch Yaw Mass Vol C33 C44 C55 CdA Ca Ixx Iyy Izz\n"
         "(-) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m3) (N/m) (Nm/rad) (Nm/rad) (m2) (-) (kgm2) (kgm2) (kgm2)\n"
         "1 Rigid6 0.0 0.0 -20.0 0.0 0.0 0.0 2.0e4 40.0 0.0 0.0 0.0 8.0 0.5 3.5e4 3.5e4 3.5e4\n"
         "--------------------- POINTS ---------------------\n"
         "ID Type X Y Z Mass Vol CdA Ca\n(-) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
         "1 Body1 1.5 0.0 -2.0 0 0 0 0\n"
         "2 Body1 -0.75 1.299 -2.0 0 0 0 0\n"
         "3 Body1 -0.75 -1.299 -2.0 0 0 0 0\n"
         "4 Fixed 40.0 0.0 -100.0 0 0 0 0\n"
         "5 Fixed -20.0 34.641 -100.0 0 0 0 0\n"
         "6 Fixed -20.0 -34.641 -100.0 0 0 0 0\n"
         "7 Body1 0.0 0.0 -2.0 0 0 0 0\n"
         "8 Fixed -60.0 0.0 -100.0 0 0 0 0\n"
         "--------------------- LINES ---------------------\n"
         "ID NodeA NodeB Outputs\n(-) (-) (-) (-)\n"
         "1 1 4 -\n2 2 5 -\n3 3 6 -\n4 7 8 -\n"
         "--------------------- SECTIONS ---------------------\n"
         "LineID LineType Length NumSegs\n(-) (-) (m) (-)\n"
         "1 poly 86.85 20\n2 poly 86.85 20\n3 poly 86.85 20\n4 cable 110.0 55\n" + extra +
         "--------------------- OPTIONS ---------------------\n"
         "100.0 WtrDpth\n0.05 dtM\n10.0 TMax\n" + waves + "\n";
}

std::filesystem::path write_deck(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = test::scratch_dir("body_cable_" + name);
  std::ofstream(dir / "deck.dat") << text;
  return dir / "deck.dat";
}

struct Track {
  std::vector<Eigen::Vector3d> position;
  std::vector<double> pitch;  // about y, rad (R(2,0) = -sin(pitch) for small roll and yaw)
};

Track march(Model& model, double t_max, double dt) {
  Track track;
  model.solve_statics();
  model.start_dynamics();
  for (int step = 0; step <= static_cast<int>(std::lround(t_max / dt)); ++step) {
    if (step > 0) model.advance(dt);
    const object::RigidMotion& m = model.bodies().front().motion;
    track.position.push_back(m.position);
    track.pitch.push_back(-std::asin(m.rotation(2, 0)));
  }
  return track;
}

TEST(RigidBodyCable, BuoyMotionTendsToTheEi0LineAsTheCableEiFalls) {
  const std::string waves = "airy 2.0 8.0 0.0 waves";
  Model reference(deck_to_spec(deck::read_deck(write_deck("ei0", buoy_deck("0.0", waves)))));
  ASSERT_TRUE(reference.hermite_lines().empty());
  const Track ei0 = march(reference, 10.0, 0.05);
  double range[3] = {0.0, 0.0, 0.0};
  const auto span = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end()); };
  std::vector<double> x, z;
  for (const Eigen::Vector3d& p : ei0.position) {
    x.push_back(p.x());
    z.push_back(p.z());
  }
  range[0] = span(x);
  range[1] = span(z);
  range[2] = span(ei0.pitch);
  double previous[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
  for (const char* ei : {"1.0e4", "1.0e3"}) {
    Model model(deck_to_spec(deck::read_deck(write_deck(std::string("ei") + ei, buoy_deck(ei, waves)))));
    ASSERT_EQ(model.hermite_lines().size(), 1u);
    const Track bent = march(model, 10.0, 0.05);
    double gap[3] = {0.0, 0.0, 0.0};
    for (std::size_t k = 0; k < bent.position.size(); ++k) {
      gap[0] = std::max(gap[0], std::abs(bent.position[k].x() - ei0.position[k].x()));
      gap[1] = std::max(gap[1], std::abs(bent.position[k].z() - ei0.position[k].z()));
      gap[2] = std::max(gap[2], std::abs(bent.pitch[k] - ei0.pitch[k]));
    }
    std::printf("[ figures  ] EI %s N m^2: largest difference to the EI = 0 line: surge %.3e m (range %.3e), heave "
                "%.3e m (range %.3e), pitch %.3e rad (range %.3e)\n",
                ei, gap[0], range[0], gap[1], range[1], gap[2], range[2]);
    for (int c = 0; c < 3; ++c) {
      EXPECT_LT(gap[c], 1e-2 * range[c]) << ei << " component " << c;
      EXPECT_LT(gap[c], previous[c]) << ei << " component " << c;
      previous[c] = gap[c];
    }
  }
}

TEST(RigidBodyCable, AtRestTheBuoyHoldsItsStaticPose) {
  Model model(deck_to_spec(deck::read_deck(write_deck("rest", buoy_deck("1.0e4", "none waves")))));
  model.solve_statics();
  model.start_dynamics();
  // The body's net load at t = 0: zero but for the cable's bending end force against the EI = 0
  // surrogate the statics balanced.
  const double cable = model.hermite_lines().front().end_force.head<3>().norm();
  const double imbalance = model.bodies().front().force.norm();
  const Eigen::Vector3d start = model.bodies().front().motion.position;
  for (int step = 0; step < 100; ++step) model.advance(0.05);
  const double drift = (model.bodies().front().motion.position - start).norm();
  std::printf("[ figures  ] net load at rest %.3f N against the cable's %.1f N (%.2e); drift over 5 s %.3e m\n",
              imbalance, cable, imbalance / cable, drift);
  EXPECT_LT(imbalance, 5e-3 * cable);
  EXPECT_LT(drift, 1e-3);
}

std::string refusal(const std::string& name, const std::string& text) {
  try {
    deck_to_spec(deck::read_deck(write_deck(name, text)));
  } catch (const deck::DeckError& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(RigidBodyCable, WhatTheStaggeredSchemeCannotCarryIsRefusedByName) {
  // A deck written anchor first is swapped by the parser, so a host-built spec puts End B there.
  ModelSpec spec = deck_to_spec(deck::read_deck(write_deck("end_b", buoy_deck("1.0e4", "none waves"))));
  std::swap(spec.hermite_lines.front().end_a_point, spec.hermite_lines.front().end_b_point);
  try {
    Model model(spec);
    FAIL() << "a cable with End B on a free body was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("only its End A may be on a free body"), std::string::npos) << error.what();
  }
  const std::string clamp = refusal("clamp", buoy_deck("1.0e4", "none waves",
                                                       "--------------------- END CONNECTIONS ---------------------\n"
                                                       "LineID End Stiffness EzX EzY EzZ\n(-) (-) (N-m/rad) (-) (-) (-)\n"
                                                       "4 A Rigid -0.5 0.0 -0.86603\n"));
  EXPECT_NE(clamp.find("clamped or rotational-spring END CONNECTION"), std::string::npos) << clamp;
  EXPECT_NE(clamp.find("deck line"), std::string::npos) << clamp;
}

}  // namespace
}  // namespace cabledyn::model
