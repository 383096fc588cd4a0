// Verification: the standalone vessel (vesselMotion, vesselRAO) beside Free/Connect points and
// FAILURE rows (docs/bodies_vessels.md, "The vessel beside free points and FAILURE rows").
//  * A clump weight hung between a vessel fairlead and an anchor: with the vessel held still (a
//    vesselMotion record at rest) the statics put the clump where the same deck without a
//    vessel puts it, and the march keeps it there, at rest.
//  * The same system under a regular-wave vesselRAO runs: the fairlead heaves as the closed
//    form A (H/2) cos(omega t - k x_r - P), the clump moves, every force stays finite.
//  * A line between a moving vessel fairlead and an anchor whose two ends fail at t = 1 s falls
//    free: its momentum changes by its submerged weight, dP/dt = -W (no drag, no added mass).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/env/dispersion.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

std::filesystem::path write_files(const std::string& tag, const std::string& deck, const std::string& aux_name = {},
                                  const std::string& aux = {}) {
  const std::filesystem::path dir = test::scratch_dir("vessel_systems_" + tag);
  std::ofstream(dir / "deck.dat") << deck;
  if (!aux_name.empty()) std::ofstream(dir / aux_name) << aux;
  return dir / "deck.dat";
}

// A 2 t clump (point 2) between the fairlead (point 1) and an anchor in 60 m of water.
std::string clump_deck(const std::string& options) {
  return "--------------------- CableDyn Input File ---------------------\n"
         "a clump weight between a vessel fairlead and an anchor\n"
         "--------------------- LINE TYPES ---------------------\n"
         "TypeName Diam MassDenInAir EA BA EI Cd_n Cd_t Ca_n Ca_t\n"
         "(-) (m) (kg/m) (N) (N-s) (N-m^2) (-) (-) (-) (-)\n"
         "wire 0.08 30.0 5.0e8 -0.8 0.0 1.2 0.2 1.0 0.0\n"
         "--------------------- POINTS ---------------------\n"
         "ID Type X Y Z Mass Vol CdA Ca\n(-) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
         "1 Vessel 0.0 0.0 -5.0 0 0 0 0\n"
         "2 Connect 45.0 0.0 -40.0 2000 0.1 1.0 1.0\n"
         "3 Fixed 120.0 0.0 -60.0 0 0 0 0\n"
         "--------------------- LINES ---------------------\n"
         "ID NodeA NodeB Outputs\n(-) (-) (-) (-)\n"
         "1 1 2 -\n"
         "2 2 3 -\n"
         "--------------------- SECTIONS ---------------------\n"
         "LineID LineType Length NumSegs\n(-) (-) (m) (-)\n"
         "1 wire 60.0 12\n"
         "2 wire 85.0 16\n"
         "--------------------- OPTIONS ---------------------\n"
         "60.0 WtrDpth\n0.1 dtM\n" +
         options;
}

constexpr const char* kStillRecord =
    "# time x y z roll pitch yaw vx vy vz wx wy wz ax ay az alx aly alz: at rest\n"
    "0.0  0 0 0  0 0 0  0 0 0  0 0 0  0 0 0  0 0 0\n"
    "5.0  0 0 0  0 0 0  0 0 0  0 0 0  0 0 0  0 0 0\n";

TEST(VesselLineSystems, AVesselHeldStillKeepsTheClumpAtItsStaticEquilibrium) {
  Model plain(deck_to_spec(deck::read_deck(write_files("plain", clump_deck("5.0 TMax\n")))));
  plain.solve_statics();
  const Eigen::Vector3d reference = plain.points()[plain.point_index(2)].motion.position;

  Model model(deck_to_spec(deck::read_deck(
      write_files("still", clump_deck("5.0 TMax\nvessel.txt vesselMotion\n0|0|-5 vesselRef\n"), "vessel.txt",
                  kStillRecord))));
  model.solve_statics();
  const Eigen::Vector3d start = model.points()[model.point_index(2)].motion.position;
  model.start_dynamics();
  double drift = 0.0, speed = 0.0;
  for (int k = 0; k < 50; ++k) {
    model.advance(0.1);
    const PointResult& clump = model.points()[model.point_index(2)];
    drift = std::max(drift, (clump.motion.position - start).norm());
    speed = std::max(speed, clump.motion.velocity.norm());
  }
  std::printf("still vessel: clump statics at %.6f %.6f %.6f, %.2e m from the vessel-less deck's; over 5 s "
              "the clump drifts %.2e m, speed at most %.2e m/s\n",
              start.x(), start.y(), start.z(), (start - reference).norm(), drift, speed);
  EXPECT_LT((start - reference).norm(), 1e-9);
  EXPECT_GT((start - Eigen::Vector3d(45.0, 0.0, -40.0)).norm(), 0.1);  // the statics moved it off its seed
  EXPECT_LT(drift, 1e-6);
  EXPECT_LT(speed, 1e-6);
}

constexpr const char* kHeaveRao =
    "# heave 0.5 m/m lagging 30 deg at every period; the other DOFs at rest\n"
    "HEADING 0\n"
    "5.0  0 0  0 0  0.5 30.0  0 0  0 0  0 0\n"
    "20.0 0 0  0 0  0.5 30.0  0 0  0 0  0 0\n"
    "HEADING 345\n"
    "5.0  0 0  0 0  0.5 30.0  0 0  0 0  0 0\n"
    "20.0 0 0  0 0  0.5 30.0  0 0  0 0  0 0\n";

TEST(VesselLineSystems, ARegularWaveRaoVesselMovesTheClumpSystem) {
  Model model(deck_to_spec(deck::read_deck(write_files(
      "rao", clump_deck("10.0 TMax\nairy 2.0 10.0 0.0 waves\nrao.txt vesselRAO\n2.0|0.0|-5.0 vesselRef\n"),
      "rao.txt", kHeaveRao))));
  model.solve_statics();
  const Eigen::Vector3d clump_start = model.points()[model.point_index(2)].motion.position;
  model.start_dynamics();
  const double omega = 2 * std::numbers::pi / 10.0;
  const double k = env::solve_wavenumber(omega, 60.0, 9.80665);
  double worst = 0.0, clump_travel = 0.0;
  for (int step = 1; step <= 100; ++step) {
    model.advance(0.1);
    const double t = model.time();
    const double heave = 0.5 * 1.0 * std::cos(omega * t - k * 2.0 - 30.0 * std::numbers::pi / 180.0);
    worst = std::max(worst, (model.points()[model.point_index(1)].motion.position - Eigen::Vector3d(0.0, 0.0, -5.0 + heave)).norm());
    clump_travel = std::max(clump_travel, (model.points()[model.point_index(2)].motion.position - clump_start).norm());
    ASSERT_TRUE(std::isfinite(model.lines()[0].end_force.norm()) && std::isfinite(model.lines()[1].end_force.norm()));
  }
  std::printf("RAO vessel: fairlead |error| to the closed-form heave %.2e m; the clump moved up to %.3f m\n", worst,
              clump_travel);
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(clump_travel, 1e-2);
}

// Surge s(t) = 0.4 (1 - cos(0.8 t)) m with its exact rates, every 0.1 s to 4 s.
std::string surge_record() {
  std::ostringstream out;
  out.precision(17);
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.1 * k;
    out << t << "  " << 0.4 * (1 - std::cos(0.8 * t)) << " 0 0  0 0 0  " << 0.32 * std::sin(0.8 * t)
        << " 0 0  0 0 0  " << 0.256 * std::cos(0.8 * t) << " 0 0  0 0 0\n";
  }
  return out.str();
}

TEST(VesselLineSystems, ALineReleasedFromAMovingVesselFallsUnderItsSubmergedWeight) {
  const std::string deck =
      "--------------------- CableDyn Input File ---------------------\n"
      "a line from a surging vessel to an anchor, released at both ends\n"
      "--------------------- LINE TYPES ---------------------\n"
      "TypeName Diam MassDenInAir EA BA EI Cd_n Cd_t Ca_n Ca_t\n"
      "(-) (m) (kg/m) (N) (N-s) (N-m^2) (-) (-) (-) (-)\n"
      "bare 0.08 30.0 5.0e8 0.0 0.0 0.0 0.0 0.0 0.0\n"
      "--------------------- POINTS ---------------------\n"
      "ID Type X Y Z\n(-) (-) (m) (m) (m)\n"
      "1 Vessel 0.0 0.0 -50.0\n"
      "2 Fixed 80.0 0.0 -50.0\n"
      "--------------------- LINES ---------------------\n"
      "ID NodeA NodeB Outputs\n(-) (-) (-) (-)\n"
      "1 1 2 -\n"
      "--------------------- SECTIONS ---------------------\n"
      "LineID LineType Length NumSegs\n(-) (-) (m) (-)\n"
      "1 bare 100.0 20\n"
      "--------------------- FAILURE ---------------------\n"
      "FailID Point Line(s) FailTime FailTen\n(-) (-) (-) (s) (N)\n"
      "1 1 1 1.0 0\n"
      "2 2 1 1.0 0\n"
      "--------------------- OPTIONS ---------------------\n"
      "0.02 dtM\n4.0 TMax\nvessel.txt vesselMotion\n0|0|-50 vesselRef\n";
  Model model(deck_to_spec(deck::read_deck(write_files("failure", deck, "vessel.txt", surge_record()))));
  model.solve_statics();
  model.start_dynamics();
  const line::TensionLine& line = *model.lines()[0].line;
  std::vector<double> node_mass(static_cast<std::size_t>(line.node_count()), 0.0);
  double weight = 0.0;
  for (int e = 0; e < line.element_count(); ++e) {
    const double length = line.elements()[e].params.unstretched_length;
    node_mass[e] += 0.5 * line.elements()[e].params.mass_per_length * length;
    node_mass[e + 1] += 0.5 * line.elements()[e].params.mass_per_length * length;
    weight += line.elements()[e].submerged_weight * length;
  }
  const auto momentum = [&] {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int i = 0; i < line.node_count(); ++i) p += node_mass[i] * model.lines()[0].state->v.segment<3>(3 * i);
    return p;
  };
  for (int k = 0; k < 50; ++k) model.advance(0.02);  // to t = 1 s: the vessel surges, then both rows fire
  ASSERT_EQ(model.failure_events().size(), 2u);
  EXPECT_EQ(model.failure_events()[0].reserve_point, 3);
  EXPECT_EQ(model.failure_events()[1].reserve_point, 4);
  const double surge_speed = model.points()[model.point_index(1)].motion.velocity.x();
  Eigen::Vector3d p = momentum();
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    model.advance(0.02);
    const Eigen::Vector3d next = momentum();
    const Eigen::Vector3d rate = (next - p) / 0.02;
    if (k >= 10) worst = std::max(worst, (rate - Eigen::Vector3d(0.0, 0.0, -weight)).norm() / weight);
    p = next;
  }
  const PointResult& fairlead = model.points()[model.point_index(1)];
  std::printf("released from the vessel (surging at %.4f m/s at the release): W = %.6e N, worst |dP/dt + W| / W "
              "= %.2e over steps 10-100 after it; the fairlead's force %.2e N\n",
              surge_speed, weight, worst, fairlead.force.norm());
  EXPECT_GT(std::abs(surge_speed), 0.1);
  EXPECT_LT(worst, 1e-5);
  // The vessel keeps moving; the freed line no longer pulls on it.
  EXPECT_LT(fairlead.force.norm(), 1e-9 * weight);
  EXPECT_GT(model.points()[model.point_index(1)].motion.position.x(), 0.0);
}

}  // namespace
}  // namespace cabledyn::model
