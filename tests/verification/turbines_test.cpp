// Verification: TURBINES of a standalone farm deck (docs/bodies_vessels.md, "Turbines").
//  * Turbine-local points land at (X0, Y0, Z0) + (surge, sway, heave) + Rz(yaw) Ry(pitch) Rx(roll) p,
//    the rotation built here from Eigen angle-axis factors (not from the code under test).
//  * Two turbines sharing one suspended line between their Turbine points: the line's end tension
//    is the closed-form elastic catenary's for the span their poses give (H solved here by
//    bisection of the span equation).
//  * motionFile turbine rows: at every row the carried points sit at x + R(q) p with the rigid
//    velocity and acceleration; between rows their velocity and acceleration are Richardson
//    central differences of their positions (and of their velocities) to 1e-8; a pure-yaw
//    quaternion history turning through 229 deg gives the closed-form rotated positions at and
//    between rows, and a model march follows them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/turbines.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

constexpr const char* kLineTypes =
    "--------------------- CableDyn Input File ---------------------\n"
    "TURBINES verification deck\n"
    "--------------------- LINE TYPES ---------------------\n"
    "TypeName Diam MassDenInAir EA BA EI Cd_n Cd_t Ca_n Ca_t\n"
    "(-) (m) (kg/m) (N) (N-s) (N-m^2) (-) (-) (-) (-)\n"
    "chain 0.1 100.0 1.0e9 -1.0 0.0 1.2 0.5 1.0 0.0\n";

std::filesystem::path write_files(const std::string& tag, const std::string& deck, const std::string& motion = {}) {
  const std::filesystem::path dir = test::scratch_dir("turbines_" + tag);
  std::ofstream(dir / "deck.dat") << deck;
  if (!motion.empty()) std::ofstream(dir / "motion.txt") << motion;
  return dir / "deck.dat";
}

Eigen::Matrix3d orcaflex_rotation(double roll_deg, double pitch_deg, double yaw_deg) {
  return (Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// One turbine with a non-trivial PtfmInit; two Turbine1 points, each on a chain to an anchor.
std::string one_turbine_deck(const std::string& options) {
  return std::string(kLineTypes) +
         "--------------------- POINTS ---------------------\n"
         "ID Type X Y Z\n(-) (-) (m) (m) (m)\n"
         "1 Turbine1 20.0 5.0 -10.0\n"
         "2 T1 -15.0 8.0 -12.0\n"
         "3 Fixed 230.0 60.0 -80.0\n"
         "4 Fixed 60.0 -60.0 -80.0\n"
         "--------------------- TURBINES ---------------------\n"
         "J X0 Y0 Z0 PtfmSurge PtfmSway PtfmHeave PtfmRoll PtfmPitch PtfmYaw\n"
         "1 100.0 50.0 0.0 3.0 -2.0 1.0 5.0 -4.0 30.0\n"
         "--------------------- LINES ---------------------\n"
         "ID NodeA NodeB Outputs\n(-) (-) (-) (-)\n"
         "1 1 3 -\n"
         "2 4 2 -\n"  // listed anchor first: the parser swaps it (a Turbine point is a fairlead)
         "--------------------- SECTIONS ---------------------\n"
         "LineID LineType Length NumSegs\n(-) (-) (m) (-)\n"
         "1 chain 200.0 20\n"
         "2 chain 200.0 20\n"
         "--------------------- OPTIONS ---------------------\n"
         "80.0 WtrDpth\n" +
         options;
}

TEST(Turbines, LocalPointsLandAtTheClosedFormGlobalPositions) {
  Model model(deck_to_spec(deck::read_deck(write_files("pose", one_turbine_deck("0.1 dtM\n0.5 TMax\n")))));
  model.solve_statics();
  const Eigen::Matrix3d R = orcaflex_rotation(5.0, -4.0, 30.0);
  const Eigen::Vector3d r = Eigen::Vector3d(100.0, 50.0, 0.0) + Eigen::Vector3d(3.0, -2.0, 1.0);
  const Eigen::Vector3d expected_1 = r + R * Eigen::Vector3d(20.0, 5.0, -10.0);
  const Eigen::Vector3d expected_2 = r + R * Eigen::Vector3d(-15.0, 8.0, -12.0);
  const double error_1 = (model.points()[model.point_index(1)].motion.position - expected_1).norm();
  const double error_2 = (model.points()[model.point_index(2)].motion.position - expected_2).norm();
  std::printf("turbine points: |error| %.2e m, %.2e m (point 1 at %.6f %.6f %.6f)\n", error_1, error_2,
              expected_1.x(), expected_1.y(), expected_1.z());
  EXPECT_LT(error_1, 1e-12);
  EXPECT_LT(error_2, 1e-12);
  // Line 2 was listed anchor first: End A is now the turbine point.
  EXPECT_EQ(model.spec().lines[1].end_a_point, 2);
  // The lines pull: the points carry a load, and the turbine holds its pose through a march.
  EXPECT_GT(model.points()[model.point_index(1)].force.norm(), 1e4);
  model.start_dynamics();
  for (int k = 0; k < 5; ++k) model.advance(0.1);
  EXPECT_LT((model.points()[model.point_index(1)].motion.position - expected_1).norm(), 1e-12);
  EXPECT_TRUE(model.points()[model.point_index(1)].motion.velocity.isZero(0.0));
}

// Horizontal tension H of an elastic catenary hanging between two points at one height, span
// S, unstretched length L, weight w per length: S = 2 (H / w) asinh(w L / (2 H)) + H L / EA.
double catenary_horizontal_tension(double span, double length, double weight, double ea) {
  double lo = 1.0, hi = 1e9;
  for (int k = 0; k < 200; ++k) {
    const double h = 0.5 * (lo + hi);
    const double s = 2.0 * h / weight * std::asinh(weight * length / (2.0 * h)) + h * length / ea;
    (s > span ? hi : lo) = h;
  }
  return 0.5 * (lo + hi);
}

TEST(Turbines, ASharedLineBetweenTwoTurbinesHasTheCatenaryTension) {
  // Turbine 1 yawed 90 deg carries its point from local (0, -10, -20) to (10, 0, -20) from its
  // reference (2, 0, 0); turbine 2 yawed 180 deg from local (10, 0, -20) to (-10, 0, -20) from
  // (400, 0, 0): the span is 390 - 12 = 378 m at z = -20 m.
  const std::string deck = std::string(kLineTypes) +
                           "--------------------- POINTS ---------------------\n"
                           "ID Type X Y Z\n(-) (-) (m) (m) (m)\n"
                           "1 Turbine1 0.0 -10.0 -20.0\n"
                           "2 Turbine2 10.0 0.0 -20.0\n"
                           "--------------------- TURBINES ---------------------\n"
                           "J X0 Y0 Z0 PtfmSurge PtfmSway PtfmHeave PtfmRoll PtfmPitch PtfmYaw\n"
                           "1 0.0 0.0 0.0 2.0 0.0 0.0 0.0 0.0 90.0\n"
                           "2 400.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 180.0\n"
                           "--------------------- LINES ---------------------\n"
                           "ID NodeA NodeB Outputs\n(-) (-) (-) (-)\n"
                           "1 1 2 -\n"
                           "--------------------- SECTIONS ---------------------\n"
                           "LineID LineType Length NumSegs\n(-) (-) (m) (-)\n"
                           "1 chain 420.0 160\n"
                           "--------------------- OPTIONS ---------------------\n"
                           "1025.0 rhoW\n";
  Model model(deck_to_spec(deck::read_deck(write_files("shared", deck))));
  model.solve_statics();
  const Eigen::Vector3d a = model.points()[model.point_index(1)].motion.position;
  const Eigen::Vector3d b = model.points()[model.point_index(2)].motion.position;
  EXPECT_LT((a - Eigen::Vector3d(12.0, 0.0, -20.0)).norm(), 1e-12);
  EXPECT_LT((b - Eigen::Vector3d(390.0, 0.0, -20.0)).norm(), 1e-12);
  const double weight = (100.0 - 1025.0 * std::numbers::pi * 0.1 * 0.1 / 4.0) * 9.80665;  // N/m submerged
  const double length = 420.0;
  const double h = catenary_horizontal_tension(378.0, length, weight, 1.0e9);
  const double expected = std::hypot(h, 0.5 * weight * length);
  const LineResult& line = model.lines()[0];
  const double tension_a = line.end_force.segment<3>(0).norm(), tension_b = line.end_force.segment<3>(3).norm();
  std::printf("shared line: closed-form end tension %.6f N (H %.6f N); End A %.6f N, End B %.6f N, "
              "relative error %.2e\n",
              expected, h, tension_a, tension_b, std::abs(tension_a - expected) / expected);
  // 160 straight elements: the lumped catenary is within h^2-order 1e-4 (ei0_statics_test.cpp).
  EXPECT_LT(std::abs(tension_a - expected), 1e-4 * expected);
  EXPECT_LT(std::abs(tension_b - expected), 1e-4 * expected);
  EXPECT_LT(std::abs(line.end_force[0] - h), 1e-4 * h);  // the pull on End A points toward B
}

// A rotation about the fixed unit axis n by theta(t): omega = theta' n, alpha = theta'' n.
struct AxisMotion {
  Eigen::Vector3d axis{Eigen::Vector3d(1.0, 2.0, 2.0) / 3.0};
  Eigen::Vector3d x0{100.0, 50.0, 0.0};
  Eigen::Vector3d x(double t) const { return x0 + Eigen::Vector3d(0.5 * std::sin(0.7 * t), 0.2 * (1 - std::cos(0.5 * t)), 0.1 * std::sin(t)); }
  Eigen::Vector3d v(double t) const { return {0.35 * std::cos(0.7 * t), 0.1 * std::sin(0.5 * t), 0.1 * std::cos(t)}; }
  Eigen::Vector3d a(double t) const { return {-0.245 * std::sin(0.7 * t), 0.05 * std::cos(0.5 * t), -0.1 * std::sin(t)}; }
  double theta(double t) const { return 0.3 * std::sin(0.9 * t); }
  double theta_rate(double t) const { return 0.27 * std::cos(0.9 * t); }
  double theta_accel(double t) const { return -0.243 * std::sin(0.9 * t); }
};

// motionFile rows of one turbine (J = 1) on the 0.1 s grid to t_max.
template <class Motion>
std::string turbine_rows(const Motion& m, double t_max) {
  std::ostringstream out;
  out.precision(17);
  out << "# time J x y z q0 q1 q2 q3 vx vy vz wx wy wz ax ay az alx aly alz\n";
  const int steps = static_cast<int>(std::lround(t_max / 0.1));
  for (int k = 0; k <= steps; ++k) {
    const double t = 0.1 * k;
    const double th = m.theta(t);
    const Eigen::Vector3d x = m.x(t), v = m.v(t), a = m.a(t);
    const Eigen::Vector3d q = std::sin(0.5 * th) * m.axis, w = m.theta_rate(t) * m.axis,
                          al = m.theta_accel(t) * m.axis;
    out << t << " 1 " << x.x() << " " << x.y() << " " << x.z() << " " << std::cos(0.5 * th) << " " << q.x() << " "
        << q.y() << " " << q.z() << " " << v.x() << " " << v.y() << " " << v.z() << " " << w.x() << " " << w.y() << " "
        << w.z() << " " << a.x() << " " << a.y() << " " << a.z() << " " << al.x() << " " << al.y() << " " << al.z()
        << "\n";
  }
  return out.str();
}

const std::string kMotionOptions = "0.1 dtM\n2.0 TMax\nmotion.txt motionFile\n";

TEST(Turbines, MotionFileRowsCarryThePointsWithConsistentRates) {
  const AxisMotion m;
  const ModelSpec spec =
      deck_to_spec(deck::read_deck(write_files("axis", one_turbine_deck(kMotionOptions), turbine_rows(m, 2.0))));
  ASSERT_EQ(spec.bodies.size(), 1u);
  EXPECT_EQ(spec.bodies[0].id, turbine_body_id(1));
  const object::RigidMotionSource& source = *spec.bodies[0].motion;
  const Eigen::Vector3d p{20.0, 5.0, -10.0};
  // At the rows: x + R(q) p with the rigid rates (closed form).
  double worst_row = 0.0;
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.1 * k;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(m.theta(t), m.axis).toRotationMatrix();
    const Eigen::Vector3d arm = R * p, w = m.theta_rate(t) * m.axis, al = m.theta_accel(t) * m.axis;
    const object::CarriedPoint c = object::carry(source.at(t), p);
    worst_row = std::max({worst_row, (c.position - (m.x(t) + arm)).norm(),
                          (c.velocity - (m.v(t) + w.cross(arm))).norm(),
                          (c.acceleration - (m.a(t) + al.cross(arm) + w.cross(w.cross(arm)))).norm()});
  }
  // Between the rows: Richardson central differences (error O(h^4), round-off ~1e-16 |x| / h).
  const auto richardson = [&](auto f, double t) {
    const double h = 1e-3;
    const Eigen::Vector3d d1 = (f(t + h) - f(t - h)) / (2 * h), d2 = (f(t + h / 2) - f(t - h / 2)) / h;
    return Eigen::Vector3d((4 * d2 - d1) / 3);
  };
  const auto position = [&](double t) { return object::carry(source.at(t), p).position; };
  const auto velocity = [&](double t) { return object::carry(source.at(t), p).velocity; };
  double worst_v = 0.0, worst_a = 0.0;
  for (const double t : {0.03, 0.26, 0.55, 0.871, 1.333, 1.96}) {
    const object::CarriedPoint c = object::carry(source.at(t), p);
    worst_v = std::max(worst_v, (c.velocity - richardson(position, t)).norm());
    worst_a = std::max(worst_a, (c.acceleration - richardson(velocity, t)).norm());
  }
  std::printf("turbine rows: worst |error| at the rows %.2e; between rows |v - dx/dt| %.2e m/s, "
              "|a - dv/dt| %.2e m/s^2\n",
              worst_row, worst_v, worst_a);
  EXPECT_LT(worst_row, 1e-9);
  EXPECT_LT(worst_v, 1e-8);
  EXPECT_LT(worst_a, 1e-8);
}

// Pure yaw psi = Omega t through 229 deg in 20 s: a polynomial of degree 1, which the quintic
// interpolant of the angles reproduces between the rows too.
struct YawMotion {
  double omega{0.2};  // rad/s
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
  Eigen::Vector3d x(double) const { return {100.0, 50.0, 0.0}; }
  Eigen::Vector3d v(double) const { return Eigen::Vector3d::Zero(); }
  Eigen::Vector3d a(double) const { return Eigen::Vector3d::Zero(); }
  double theta(double t) const { return omega * t; }
  double theta_rate(double) const { return omega; }
  double theta_accel(double) const { return 0.0; }
};

TEST(Turbines, APureYawQuaternionHistoryGivesTheRotatedPositions) {
  const YawMotion m;
  const std::filesystem::path path =
      write_files("yaw", one_turbine_deck("0.1 dtM\n20.0 TMax\nmotion.txt motionFile\n"), turbine_rows(m, 20.0));
  const Eigen::Vector3d p{20.0, 5.0, -10.0};
  const auto expected = [&](double t) {
    const double psi = m.omega * t;
    return Eigen::Vector3d(100.0 + std::cos(psi) * p.x() - std::sin(psi) * p.y(),
                           50.0 + std::sin(psi) * p.x() + std::cos(psi) * p.y(), p.z());
  };
  const ModelSpec spec = deck_to_spec(deck::read_deck(path));
  double worst = 0.0;
  for (const double t : {0.0, 0.05, 0.4, 0.777, 5.5, 11.6, 15.93, 19.99, 20.0})
    worst = std::max(worst, (object::carry(spec.bodies[0].motion->at(t), p).position - expected(t)).norm());
  std::printf("pure yaw: worst |x - closed form| %.2e m over t in [0, 20] s (yaw to %.1f deg)\n", worst,
              m.omega * 20.0 / kDeg);
  EXPECT_LT(worst, 1e-9);
  // The model march follows them (the statics at the t = 0 row, then every step).
  Model model(spec);
  model.solve_statics();
  model.start_dynamics();
  double worst_march = 0.0;
  for (int k = 0; k < 200; ++k) {
    model.advance(0.1);
    worst_march = std::max(worst_march, (model.points()[model.point_index(1)].motion.position - expected(model.time())).norm());
  }
  EXPECT_LT(worst_march, 1e-9);
  EXPECT_TRUE(std::isfinite(model.lines()[0].end_force.norm()));
}

// A turbine row pitched to 90 deg has no Euler-angle rates for the interpolant: refused with the
// turbine and the file line named.
TEST(Turbines, ARowPitchedTo90DegreesIsRefusedWithItsLine) {
  std::string rows = turbine_rows(AxisMotion{}, 2.0);
  const std::string pitched = "1.5 1 100 50 0 0.70710678118654757 0 0.70710678118654757 0 "
                              "0 0 0 0 0 0 0 0 0 0 0 0";
  const std::size_t at = rows.find("\n1.5 1 ");
  ASSERT_NE(at, std::string::npos);
  rows.replace(at + 1, rows.find('\n', at + 1) - at - 1, pitched);
  try {
    deck_to_spec(deck::read_deck(write_files("pitched", one_turbine_deck(kMotionOptions), rows)));
    FAIL() << "a turbine row at pitch 90 deg was accepted";
  } catch (const InputError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("motionFile turbine 1"), std::string::npos) << text;
    EXPECT_NE(text.find("line 17"), std::string::npos) << text;  // the comment row, then t = 0 ... 1.5
    EXPECT_NE(text.find("pitch is at +-90 deg"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace cabledyn::model
