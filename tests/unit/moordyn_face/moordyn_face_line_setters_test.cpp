// The MoorDyn face's line setters and MoorDyn_BreakLine (docs/capi.md "The MoorDyn face",
// moordyn_line_setters.cpp): MoorDyn's own lifting test driven through the face (its length
// and clump-depth checks, TOL 0.5 m), the length law to round-off, a Serialize/Deserialize
// round trip mid pay-out, SetLineConstantEA, and BreakLine's results and errors.
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../../support/scratch_dir.hpp"
#include "moordyn_face_fixture.hpp"

namespace cabledyn::moordyn_test {
namespace {

// MoorDyn's lifting deck (a 1 t Free point on a 100.5 m line from a Fixed pivot) with the
// fixture's pendulum changes: the line's mass per metre raised from neutral buoyancy (7.85398
// kg/m) to 11.78097 kg/m, dtM 1e-4 s -> 0.01 s, TMax added, the mass at its static depth.
std::string lifting_deck() {
  std::ifstream in(kDecks + "/lifting.txt");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t mass = text.find("7.85398");
  const std::size_t dt = text.find("1E-4          dtM");
  const std::size_t option = text.find("1       disableOutTime");
  if (mass == std::string::npos || dt == std::string::npos || option == std::string::npos) return {};
  text.insert(option, "10.0          TMax          duration (s)\n");
  text.replace(dt, 4, "0.01");
  text.replace(mass, 7, "11.78097");
  // The pivot and the mass 100 m apart on a 100.5 m line: a slack vertical line has no static
  // shape for an EI = 0 line, and the core's free-point statics finds no step for a line
  // hanging straight down; so the mass starts at its closed-form static depth, L + (W L +
  // w L^2 / 2) / EA below the pivot, released there at rest (MoorDyn_Init_NoIC).
  const double g = 9.80665, length = 100.5, ea = 1.0e9;
  const double w = (11.78097 - 1000.0 * 0.25 * M_PI * 0.1 * 0.1) * g;
  const double depth = length + (1000.0 * g * length + 0.5 * w * length * length) / ea;
  const std::size_t free = text.find("2     Free      0       0       -100 ");
  if (free == std::string::npos) return {};
  char row[64];
  std::snprintf(row, sizeof row, "2     Free      0       0       %.9f", -depth);
  text.replace(free, 36, row);
  const std::string path = (test::scratch_dir("md_setters") / "lifting_heavy_line.txt").string();
  std::ofstream(path) << text;
  return path;
}

double unstretched(MoorDynLine line) {
  double value = 0.0;
  EXPECT_EQ(MoorDyn_GetLineUnstretchedLength(line, &value), MOORDYN_SUCCESS);
  return value;
}

TEST(MoorDynFaceLineSetters, MoorDynsLiftingTestPassesThroughTheFace) {
  SystemGuard system(lifting_deck());
  ASSERT_NE(system.get(), nullptr);
  ASSERT_EQ(MoorDyn_Init_NoIC(system.get(), nullptr, nullptr), MOORDYN_SUCCESS);
  MoorDynLine line = MoorDyn_GetLine(system.get(), 1);
  MoorDynPoint point = MoorDyn_GetPoint(system.get(), 2);
  const double lift_vel = 1.0;
  ASSERT_EQ(MoorDyn_SetLineUnstretchedLengthVel(line, -lift_vel), MOORDYN_SUCCESS);
  const double len0 = unstretched(line);
  double t = 0.0, dt = 1.0;
  while (t < 10.0) {
    ASSERT_EQ(MoorDyn_Step(system.get(), nullptr, nullptr, nullptr, &t, &dt), MOORDYN_SUCCESS);
    const double len = unstretched(line);
    // MoorDyn's checks (tests/lifting.cpp, TOL 0.5 m), and ours to round-off: L = L0 - v t.
    EXPECT_LE(std::abs(len - (len0 - lift_vel * t)), 0.5);
    EXPECT_NEAR(len, len0 - lift_vel * t, 1e-12 * len0) << t;
    double pos[3];
    ASSERT_EQ(MoorDyn_GetPointPos(point, pos), MOORDYN_SUCCESS);
    EXPECT_LE(std::abs(len + pos[2]), 0.5) << "t = " << t << ": line " << len << " m, mass at z = " << pos[2];
  }
}

TEST(MoorDynFaceLineSetters, ASetLengthActsAtOnceAndSerializeRoundTripsMidPayOut) {
  const std::string deck = lifting_deck();
  SystemGuard system(deck);
  ASSERT_EQ(MoorDyn_Init_NoIC(system.get(), nullptr, nullptr), MOORDYN_SUCCESS);
  MoorDynLine line = MoorDyn_GetLine(system.get(), 1);
  ASSERT_EQ(MoorDyn_SetLineUnstretchedLength(line, 101.0), MOORDYN_SUCCESS);
  EXPECT_EQ(unstretched(line), 101.0);  // at once, as MoorDyn's l[i] = ul / N
  ASSERT_EQ(MoorDyn_SetLineUnstretchedLengthVel(line, 0.25), MOORDYN_SUCCESS);
  double t = 0.0, dt = 0.5;
  ASSERT_EQ(MoorDyn_Step(system.get(), nullptr, nullptr, nullptr, &t, &dt), MOORDYN_SUCCESS);
  EXPECT_NEAR(unstretched(line), 101.0 + 0.25 * 0.5, 1e-12);
  // A later set length keeps the rate (MoorDyn keeps UnstrLend).
  ASSERT_EQ(MoorDyn_SetLineUnstretchedLength(line, 101.5), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Step(system.get(), nullptr, nullptr, nullptr, &t, &dt), MOORDYN_SUCCESS);
  EXPECT_NEAR(unstretched(line), 101.5 + 0.25 * 0.5, 1e-12);

  std::size_t size = 0;
  ASSERT_EQ(MoorDyn_Serialize(system.get(), &size, nullptr), MOORDYN_SUCCESS);
  std::vector<uint64_t> words(size / sizeof(uint64_t));
  ASSERT_EQ(MoorDyn_Serialize(system.get(), nullptr, words.data()), MOORDYN_SUCCESS);
  const auto run = [&](MoorDyn s, double& time) {
    std::vector<double> out;
    for (int k = 0; k < 4; ++k) {
      double step = 0.5;
      EXPECT_EQ(MoorDyn_Step(s, nullptr, nullptr, nullptr, &time, &step), MOORDYN_SUCCESS);
      double pos[3];
      MoorDyn_GetPointPos(MoorDyn_GetPoint(s, 2), pos);
      out.insert(out.end(), pos, pos + 3);
      out.push_back(unstretched(MoorDyn_GetLine(s, 1)));
    }
    return out;
  };
  double t_first = t;
  const std::vector<double> uninterrupted = run(system.get(), t_first);

  SystemGuard fresh(deck);
  ASSERT_EQ(MoorDyn_Init_NoIC(fresh.get(), nullptr, nullptr), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Deserialize(fresh.get(), words.data()), MOORDYN_SUCCESS);
  double t_second = t;
  const std::vector<double> restored = run(fresh.get(), t_second);
  ASSERT_EQ(uninterrupted.size(), restored.size());
  EXPECT_EQ(std::memcmp(uninterrupted.data(), restored.data(), uninterrupted.size() * sizeof(double)), 0);
  EXPECT_EQ(t_first, t_second);
}

TEST(MoorDynFaceLineSetters, BadLengthsAndRatesAreRefusedAndChangeNothing) {
  SystemGuard system(lifting_deck());
  MoorDynLine line = MoorDyn_GetLine(system.get(), 1);
  EXPECT_EQ(MoorDyn_SetLineUnstretchedLength(line, 90.0), MOORDYN_INVALID_VALUE);  // before Init
  ASSERT_EQ(MoorDyn_Init_NoIC(system.get(), nullptr, nullptr), MOORDYN_SUCCESS);
  const double meshed = unstretched(line);
  EXPECT_EQ(MoorDyn_SetLineUnstretchedLength(line, 0.0), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_SetLineUnstretchedLength(line, -3.0), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_SetLineUnstretchedLength(line, NAN), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_SetLineUnstretchedLengthVel(line, INFINITY), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(unstretched(line), meshed);
  EXPECT_NEAR(meshed, 100.5, 1e-12);
}

TEST(MoorDynFaceLineSetters, SetLineConstantEAChangesTheTensionLaw) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  init_lines(system.get());
  MoorDynLine line = MoorDyn_GetLine(system.get(), 1);
  double ea = 0.0, before = 0.0, after = 0.0;
  ASSERT_EQ(MoorDyn_GetLineConstantEA(line, &ea), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_GetLineFairTen(line, &before), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_SetLineConstantEA(line, 2.0 * ea), MOORDYN_SUCCESS);
  double changed = 0.0;
  ASSERT_EQ(MoorDyn_GetLineConstantEA(line, &changed), MOORDYN_SUCCESS);
  EXPECT_EQ(changed, 2.0 * ea);
  // At the static state (at rest) the tension is EA eps: twice EA, twice the tension.
  ASSERT_EQ(MoorDyn_GetLineFairTen(line, &after), MOORDYN_SUCCESS);
  EXPECT_NEAR(after, 2.0 * before, 1e-9 * before);
  EXPECT_EQ(MoorDyn_SetLineConstantEA(line, 0.0), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_SetLineConstantEA(line, NAN), MOORDYN_INVALID_VALUE);
  ASSERT_EQ(MoorDyn_GetLineConstantEA(line, &changed), MOORDYN_SUCCESS);
  EXPECT_EQ(changed, 2.0 * ea);
  // Pressure bending stays refused (MoorDyn's pressure force acts on EI = 0 lines too).
  double p[64] = {0.0};
  EXPECT_EQ(MoorDyn_SetLinePressBend(line, 1), MOORDYN_NON_IMPLEMENTED);
  EXPECT_EQ(MoorDyn_SetLinePressInt(line, p), MOORDYN_NON_IMPLEMENTED);
}

TEST(MoorDynFaceLineSetters, BreakLineFreesTheLineEndOntoANewPoint) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  const std::vector<double> x0 = init_lines(system.get());
  // Line 1 runs from the Fixed anchor, point 1, to the Vessel fairlead, point 4.
  MoorDynLine line1 = MoorDyn_GetLine(system.get(), 1);
  MoorDynPoint anchor2 = MoorDyn_GetPoint(system.get(), 2);
  MoorDynPoint fairlead = MoorDyn_GetPoint(system.get(), 4);
  EXPECT_EQ(MoorDyn_BreakLine(system.get(), anchor2, line1), MOORDYN_INVALID_VALUE);  // not attached there
  EXPECT_EQ(MoorDyn_BreakLine(system.get(), nullptr, line1), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_BreakLine(system.get(), fairlead, nullptr), MOORDYN_INVALID_VALUE);
  double force[3];
  ASSERT_EQ(MoorDyn_GetPointForce(fairlead, force), MOORDYN_SUCCESS);
  const double before = std::hypot(force[0], force[1], force[2]);
  ASSERT_GT(before, 1.0e5);
  double t = 0.0;
  run_surge(system.get(), x0, t, 0.05, 2);
  ASSERT_EQ(MoorDyn_BreakLine(system.get(), fairlead, line1), MOORDYN_SUCCESS);
  // The fairlead held line 1 alone: nothing pulls on it any more, at once and after steps.
  ASSERT_EQ(MoorDyn_GetPointForce(fairlead, force), MOORDYN_SUCCESS);
  EXPECT_EQ(std::hypot(force[0], force[1], force[2]), 0.0);
  const std::vector<double> loads = run_surge(system.get(), x0, t, 0.05, 10);
  ASSERT_EQ(MoorDyn_GetPointForce(fairlead, force), MOORDYN_SUCCESS);
  EXPECT_EQ(std::hypot(force[0], force[1], force[2]), 0.0);
  // The host's coupled force of that fairlead (first three of the nine) is zero too.
  const std::size_t last = loads.size() - 9;
  EXPECT_EQ(std::hypot(loads[last], loads[last + 1], loads[last + 2]), 0.0);
  EXPECT_GT(std::hypot(loads[last + 3], loads[last + 4], loads[last + 5]), 1.0e5);
  // Breaking it again at the same point: the line is no longer attached there, and the
  // fairlead lists no attachment (the freed end sits on the new point, which has no handle).
  EXPECT_EQ(MoorDyn_BreakLine(system.get(), fairlead, line1), MOORDYN_INVALID_VALUE);
  unsigned attached = 99;
  EXPECT_EQ(MoorDyn_GetPointNAttached(fairlead, &attached), MOORDYN_SUCCESS);
  EXPECT_EQ(attached, 0u);
  unsigned anchor_attached = 0;
  EXPECT_EQ(MoorDyn_GetPointNAttached(MoorDyn_GetPoint(system.get(), 1), &anchor_attached), MOORDYN_SUCCESS);
  EXPECT_EQ(anchor_attached, 1u);  // End A stays on its anchor
  // The state with the detachment saved to a file restores into a fresh system (the record
  // replays the detachment), which continues bit-identically. Deserialize, which has no length
  // argument, takes only a record of this system's size: a fresh system refuses it by name.
  std::size_t size = 0;
  ASSERT_EQ(MoorDyn_Serialize(system.get(), &size, nullptr), MOORDYN_SUCCESS);
  std::vector<uint64_t> words(size / sizeof(uint64_t));
  ASSERT_EQ(MoorDyn_Serialize(system.get(), nullptr, words.data()), MOORDYN_SUCCESS);
  const std::string file = (test::scratch_dir("md_break") / "broken.state").string();
  ASSERT_EQ(MoorDyn_SaveState(system.get(), file.c_str()), MOORDYN_SUCCESS);
  double t_first = t;
  const std::vector<double> uninterrupted = run_surge(system.get(), x0, t_first, 0.05, 4);
  SystemGuard fresh(kLinesDeck);
  init_lines(fresh.get());
  EXPECT_EQ(MoorDyn_Deserialize(fresh.get(), words.data()), MOORDYN_INVALID_VALUE);
  ASSERT_EQ(MoorDyn_LoadState(fresh.get(), file.c_str()), MOORDYN_SUCCESS);
  double t_second = t;
  const std::vector<double> restored = run_surge(fresh.get(), x0, t_second, 0.05, 4);
  ASSERT_EQ(uninterrupted.size(), restored.size());
  EXPECT_EQ(std::memcmp(uninterrupted.data(), restored.data(), uninterrupted.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace cabledyn::moordyn_test
