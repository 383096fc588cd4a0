// Unit: prescribed bodies and the standalone vessel through deck_to_spec and the model.
//  * A Coupled BODY held at its deck pose carries its Body<N> point at r + R p (R from the
//    x-y'-z'' attitude); the body's load is the line-end force on its point and that force's
//    moment about the reference point.
//  * A vesselMotion record carries a Coupled point rigidly: the line end follows r + R (P -
//    vesselRef) through a march; a record that stops short of TMax is refused by name.
//  * A vesselRAO deck in a regular Airy wave heaves the point by A (H/2) cos(omega t - k x_r - P)
//    (closed form); a wave heading beyond the table's last heading is refused at its deck line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/env/dispersion.hpp"
#include "cabledyn_core/math/euler_angles.hpp"
#include "cabledyn_core/math/rotation.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_outputs.hpp"
#include "cabledyn_core/model/vessel_files.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

constexpr const char* kHead =
    "CableDyn test deck\n"
    "--------------------- LINE TYPES ---------------------\n"
    "TypeName Diam MassDenInAir EA BA EI Cd_n Cd_t Ca_n Ca_t\n"
    "(-) (m) (kg/m) (N) (N-s) (N-m^2) (-) (-) (-) (-)\n"
    "chain 0.1 100.0 1.0e9 -1.0 0.0 1.2 0.5 1.0 0.0\n";

constexpr const char* kTail =
    "--------------------- LINES ---------------------\n"
    "ID NodeA NodeB Outputs\n"
    "(-) (-) (-) (-)\n"
    "1 1 2 -\n"
    "--------------------- SECTIONS ---------------------\n"
    "LineID LineType Length NumSegs\n"
    "(-) (-) (m) (-)\n"
    "1 chain 120.0 20\n";

std::filesystem::path write_files(const std::string& name, const std::string& deck,
                                  const std::string& aux_name = {}, const std::string& aux = {}) {
  const std::filesystem::path dir = test::scratch_dir("vessels_" + name);
  std::ofstream(dir / "deck.dat") << deck;
  if (!aux_name.empty()) std::ofstream(dir / aux_name) << aux;
  return dir / "deck.dat";
}

TEST(BodiesDeck, CoupledBodyCarriesItsPointAndTakesItsLoad) {
  const std::string deck = std::string(kHead) +
                           "--------------------- BODIES ---------------------\n"
                           "ID Type X Y Z Roll Pitch Yaw Mass Vol C33 C44 C55 CdA Ca\n"
                           "(-) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m3) (N/m) (Nm/rad) (Nm/rad) (m2) (-)\n"
                           "1 Coupled 0.0 0.0 -5.0 0.0 0.0 30.0 1.0e4 0.0 0.0 0.0 0.0 0.0 0.0\n"
                           "--------------------- POINTS ---------------------\n"
                           "ID Type X Y Z\n(-) (-) (m) (m) (m)\n"
                           "1 Body1 10.0 0.0 -3.0\n"
                           "2 Fixed 110.0 40.0 -50.0\n" +
                           kTail +
                           "--------------------- OPTIONS ---------------------\n"
                           "50.0 WtrDpth\n0.01 dtM\n0.05 TMax\n";
  Model model(deck_to_spec(deck::read_deck(write_files("body", deck))));
  model.solve_statics();
  const Eigen::Matrix3d R = math::rigid6_rotation(math::rigid6_angles_from_degrees(0.0, 0.0, 30.0));
  const Eigen::Vector3d r{0.0, 0.0, -5.0};
  const Eigen::Vector3d expected = r + R * Eigen::Vector3d(10.0, 0.0, -3.0);
  const PointResult& point = model.points()[model.point_index(1)];
  EXPECT_LT((point.motion.position - expected).norm(), 1e-12);
  ASSERT_EQ(model.bodies().size(), 1u);
  const BodyResult& body = model.bodies()[0];
  EXPECT_LT((body.force - point.force).norm(), 1e-12 * point.force.norm());
  EXPECT_GT(point.force.norm(), 1e3);
  EXPECT_LT((body.moment - (expected - r).cross(point.force)).norm(), 1e-9 * point.force.norm());
  // The Body channels report the pose (Rz = 30 deg) and the load.
  const std::vector<io::ChannelToken> tokens{{"Body1Rz", 1}, {"Body1Pz", 2}, {"Body1Fx", 3}, {"Body1Mz", 4}};
  const std::vector<io::ChannelSpec> channels = io::parse_channels(tokens, output_catalog(model));
  require_evaluable(channels);
  EXPECT_NEAR(channel_value(model, channels[0]), 30.0, 1e-12);
  EXPECT_DOUBLE_EQ(channel_value(model, channels[1]), -5.0);
  EXPECT_DOUBLE_EQ(channel_value(model, channels[2]), body.force.x());
  EXPECT_DOUBLE_EQ(channel_value(model, channels[3]), body.moment.z());
  model.start_dynamics();
  for (int k = 0; k < 5; ++k) model.advance(0.01);
  EXPECT_LT((model.points()[model.point_index(1)].motion.position - expected).norm(), 1e-12);
}

// A Fixed BODY (MoorDyn's Fixed/Anchor) holds its Body<N> point at r + R p in a statics and a
// march: the same balance as a Fixed point placed there by hand. Both row forms are read.
TEST(BodiesDeck, FixedBodyHoldsItsPointWhereAFixedPointWouldBe) {
  const Eigen::Matrix3d R = math::rigid6_rotation(math::rigid6_angles_from_degrees(5.0, -10.0, 30.0));
  const Eigen::Vector3d r{1.0, -2.0, -5.0};
  const Eigen::Vector3d mapped = r + R * Eigen::Vector3d(10.0, 0.0, -3.0);
  std::ostringstream at;
  at.precision(17);
  at << mapped.x() << " " << mapped.y() << " " << mapped.z();
  const std::string tail = std::string(kTail) + "--------------------- OPTIONS ---------------------\n50.0 WtrDpth\n";
  const std::string by_hand = std::string(kHead) +
                              "--------------------- POINTS ---------------------\n"
                              "ID Type X Y Z\n(-) (-) (m) (m) (m)\n"
                              "1 Fixed " + at.str() + "\n"
                              "2 Fixed 110.0 40.0 -50.0\n" + tail;
  Model reference(deck_to_spec(deck::read_deck(write_files("fixed_by_hand", by_hand))));
  reference.solve_statics();
  const Eigen::Vector3d reference_force = reference.points()[reference.point_index(1)].force;
  const std::string rows[2] = {
      "ID Type X Y Z Roll Pitch Yaw Mass Vol C33 C44 C55 CdA Ca\n"
      "(-) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m3) (N/m) (Nm/rad) (Nm/rad) (m2) (-)\n"
      "1 Fixed 1.0 -2.0 -5.0 5.0 -10.0 30.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0\n",
      "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG* I* Volume CdA* Ca*\n"
      "(#) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)\n"
      "1 Anchor 1.0 -2.0 -5.0 5.0 -10.0 30.0 0.0 0.0 0.0 0.0 0.0 0.0\n"};
  for (const std::string& row : rows) {
    const std::string deck = std::string(kHead) + "--------------------- BODIES ---------------------\n" + row +
                             "--------------------- POINTS ---------------------\n"
                             "ID Type X Y Z\n(-) (-) (m) (m) (m)\n"
                             "1 Body1 10.0 0.0 -3.0\n"
                             "2 Fixed 110.0 40.0 -50.0\n" + tail;
    Model model(deck_to_spec(deck::read_deck(write_files("fixed_body", deck))));
    model.solve_statics();
    const PointResult& point = model.points()[model.point_index(1)];
    EXPECT_LT((point.motion.position - mapped).norm(), 1e-12);
    EXPECT_LT((point.force - reference_force).norm(), 1e-9 * reference_force.norm());
    ASSERT_EQ(model.bodies().size(), 1u);
    EXPECT_LT((model.bodies()[0].moment - (mapped - r).cross(point.force)).norm(), 1e-9 * point.force.norm());
  }
}

std::string vessel_record(double t_end) {
  // Surge s(t) = 0.5 (1 - cos(0.4 t)) m and yaw psi(t) = 0.02 sin(0.4 t) rad, exact rates.
  std::ostringstream out;
  out.precision(17);
  for (double t = 0.0; t <= t_end + 1e-9; t += 0.1) {
    const double s = 0.5 * (1 - std::cos(0.4 * t)), sd = 0.2 * std::sin(0.4 * t), sdd = 0.08 * std::cos(0.4 * t);
    const double psi = 0.02 * std::sin(0.4 * t), psid = 0.008 * std::cos(0.4 * t), psidd = -0.0032 * std::sin(0.4 * t);
    out << t << " " << s << " 0 0  0 0 " << psi * 180.0 / std::numbers::pi << "  " << sd << " 0 0  0 0 " << psid
        << "  " << sdd << " 0 0  0 0 " << psidd << "\n";
  }
  return out.str();
}

std::string vessel_deck(const std::string& t_max) {
  return std::string(kHead) +
         "--------------------- POINTS ---------------------\n"
         "ID Type X Y Z\n(-) (-) (m) (m) (m)\n"
         "1 Vessel 12.0 0.0 -4.0\n"
         "2 Fixed 110.0 0.0 -50.0\n" +
         kTail +
         "--------------------- OPTIONS ---------------------\n"
         "50.0 WtrDpth\n0.1 dtM\n" + t_max + " TMax\n"
         "vessel.txt vesselMotion\n"
         "2.0|0.0|-4.0 vesselRef\n";
}

TEST(VesselDeck, VesselMotionCarriesTheCoupledPoint) {
  Model model(deck_to_spec(deck::read_deck(write_files("vessel", vessel_deck("2.0"), "vessel.txt", vessel_record(2.0)))));
  model.solve_statics();
  model.start_dynamics();
  for (int k = 0; k < 20; ++k) model.advance(0.1);
  const double t = model.time();
  const double s = 0.5 * (1 - std::cos(0.4 * t)), psi = 0.02 * std::sin(0.4 * t);
  const Eigen::Vector3d ref{2.0, 0.0, -4.0};
  const Eigen::Vector3d expected = ref + Eigen::Vector3d(s, 0, 0) + math::rotation_z(psi) * Eigen::Vector3d(10.0, 0, 0);
  EXPECT_LT((model.points()[model.point_index(1)].motion.position - expected).norm(), 1e-12);
}

TEST(VesselDeck, ARecordShortOfTMaxIsRefusedByName) {
  const auto path = write_files("short", vessel_deck("3.0"), "vessel.txt", vessel_record(2.0));
  try {
    deck_to_spec(deck::read_deck(path));
    FAIL() << "a short vesselMotion record was accepted";
  } catch (const deck::DeckError& error) {
    EXPECT_NE(std::string(error.what()).find("vesselMotion"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("TMax"), std::string::npos) << error.what();
  }
}

std::string rao_deck(const std::string& heading_deg) {
  return std::string(kHead) +
         "--------------------- POINTS ---------------------\n"
         "ID Type X Y Z\n(-) (-) (m) (m) (m)\n"
         "1 Vessel 12.0 0.0 -4.0\n"
         "2 Fixed 110.0 0.0 -50.0\n" +
         kTail +
         "--------------------- OPTIONS ---------------------\n"
         "50.0 WtrDpth\n0.1 dtM\n2.0 TMax\n"
         "airy 2.0 10.0 " + heading_deg + " waves\n"
         "rao.txt vesselRAO\n"
         "2.0|0.0|-4.0 vesselRef\n";
}

constexpr const char* kRaoTable =
    "# heave 0.5 m/m lagging 30 deg at every period; the other DOFs at rest\n"
    "HEADING 0\n"
    "5.0  0 0  0 0  0.5 30.0  0 0  0 0  0 0\n"
    "20.0 0 0  0 0  0.5 30.0  0 0  0 0  0 0\n"
    "HEADING 345\n"
    "5.0  0 0  0 0  0.5 30.0  0 0  0 0  0 0\n"
    "20.0 0 0  0 0  0.5 30.0  0 0  0 0  0 0\n";

TEST(VesselDeck, RaoHeavesThePointAsTheClosedForm) {
  Model model(deck_to_spec(deck::read_deck(write_files("rao", rao_deck("0.0"), "rao.txt", kRaoTable))));
  model.solve_statics();
  model.start_dynamics();
  const double omega = 2 * std::numbers::pi / 10.0;
  const double k = env::solve_wavenumber(omega, 50.0, 9.80665);
  for (int step = 1; step <= 10; ++step) {
    model.advance(0.1);
    const double t = model.time();
    const double heave = 0.5 * 1.0 * std::cos(omega * t - k * 2.0 - 30.0 * std::numbers::pi / 180.0);
    const Eigen::Vector3d expected{12.0, 0.0, -4.0 + heave};
    EXPECT_LT((model.points()[model.point_index(1)].motion.position - expected).norm(), 1e-12) << "t = " << t;
  }
}

TEST(VesselDeck, AWaveHeadingBeyondTheRaoTableIsRefused) {
  const auto path = write_files("rao_wrap", rao_deck("350.0"), "rao.txt", kRaoTable);
  try {
    deck_to_spec(deck::read_deck(path));
    FAIL() << "a heading past the last RAO block was accepted";
  } catch (const deck::DeckError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("heading"), std::string::npos) << text;
    EXPECT_NE(text.find("350"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace cabledyn::model

namespace cabledyn::model {
namespace {

// The original's vessel record (12 s surge/heave/pitch after a quintic ramp): its angles (deg)
// and rates (rad/s) and its displacements and velocities agree under this reader's units, row
// against central differences of the neighbouring rows (O(h^2), h = 0.05 s).
TEST(VesselMotionFile, TheOriginalsRecordIsReadInConsistentUnits) {
  const std::filesystem::path path = std::filesystem::path(CABLEDYN_SHARED_DIR) /
                                     "cabledyn_decks/examples/data/vessel/vessel_surge_heave_pitch_12s_dt005.txt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared decks not found: " << path;
  const std::vector<object::VesselRecordRow> rows = read_vessel_motion_file(path.string());
  ASSERT_GT(rows.size(), 100u);
  double worst_omega = 0.0, worst_velocity = 0.0, largest_omega = 0.0, largest_velocity = 0.0;
  for (std::size_t k = 1; k + 1 < rows.size(); ++k) {
    const double h = rows[k + 1].time - rows[k - 1].time;
    const Eigen::Vector3d omega = math::vee((rows[k + 1].rotation - rows[k - 1].rotation) / h * rows[k].rotation.transpose());
    const Eigen::Vector3d velocity = (rows[k + 1].displacement - rows[k - 1].displacement) / h;
    worst_omega = std::max(worst_omega, (omega - rows[k].omega).norm());
    worst_velocity = std::max(worst_velocity, (velocity - rows[k].velocity).norm());
    largest_omega = std::max(largest_omega, rows[k].omega.norm());
    largest_velocity = std::max(largest_velocity, rows[k].velocity.norm());
  }
  EXPECT_GT(largest_omega, 1e-2);  // 3 deg at 12 s: 0.027 rad/s
  EXPECT_LT(worst_omega, 1e-3 * largest_omega);
  EXPECT_LT(worst_velocity, 1e-3 * largest_velocity);
  const object::VesselRecord record(rows, Eigen::Vector3d::Zero());
  EXPECT_NEAR(record.last_time(), 36.0, 1e-9);
}

}  // namespace
}  // namespace cabledyn::model
