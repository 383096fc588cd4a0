// Verification: free Rigid6 bodies on the staggered body scheme (spec "bodyScheme staggered";
// docs/bodies_vessels.md "Free Rigid6 bodies"), against closed forms and conservation laws:
//  * free heave on C33 alone (released out of balance from its deck pose, bodyIC deck): the
//    closed form z(t) = z_eq + (z_0 - z_eq) cos(omega t), omega^2 = C33 / (m + rho V Ca); the
//    error falls as dt^2 (observed order 2), and the central difference's own phase error
//    (omega dt)^2 / 24 per radian (plus its (omega dt)^2 / 8 amplitude band) bounds it;
//  * an undamped spring-mass body (no water): the central-difference scheme conserves the
//    modified energy 1/2 m v^2 + 1/2 C33 x^2 (1 - (omega dt)^2 / 4) exactly (to round-off, over
//    fifty periods), and the plain energy stays within that (omega dt)^2 / 4 band (no drift);
//  * a torque-free spinning body with three different inertias conserves its angular momentum
//    in global axes; the error is second order in dt;
//  * a body heaving on a chain: its position and the fairlead tension history converge at
//    order 2 (self-convergence of dt, dt/2, dt/4, dt/8).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

struct BodyRow {
  double z{0.0};
  double mass{1.0e5};
  double volume{0.0};
  double c33{0.0};
  double ca{0.0};
  double cda{0.0};
  Eigen::Vector3d inertia{1.0e6, 1.0e6, 1.0e6};
};

// A deck of one free body (no lines unless `lines` is given) in still water.
std::string body_deck(const BodyRow& b, double dt, double t_max, double water_density, const std::string& lines = {},
                      const std::string& points = {}) {
  std::ostringstream deck;
  deck.precision(17);
  deck << "Rigid6 verification deck\n"
          "--------------------- LINE TYPES ---------------------\n"
          "TypeName Diam MassDenInAir EA BA EI Cd_n Cd_t Ca_n Ca_t\n"
          "(-) (m) (kg/m) (N) (N-s) (N-m^2) (-) (-) (-) (-)\n"
          "chain 0.1 100.0 5.0e8 -1.0 0.0 1.2 0.5 1.0 0.0\n"
          "--------------------- BODIES ---------------------\n"
          "ID Type X Y Z Roll Pitch Yaw Mass Vol C33 C44 C55 CdA Ca Ixx Iyy Izz\n"
          "(-) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m3) (N/m) (Nm/rad) (Nm/rad) (m2) (-) (kgm2) (kgm2) (kgm2)\n"
       << "1 Rigid6 0.0 0.0 " << b.z << " 0.0 0.0 0.0 " << b.mass << " " << b.volume << " " << b.c33 << " 0.0 0.0 "
       << b.cda << " " << b.ca << " " << b.inertia.x() << " " << b.inertia.y() << " " << b.inertia.z() << "\n";
  deck << points << lines;
  deck << "--------------------- OPTIONS ---------------------\n"
       << water_density << " rhoW\n"
       << dt << " dtM\n"
       << t_max << " TMax\n"
          "staggered bodyScheme\n"
          "none bodySubstep\n"
          "deck bodyIC\n";
  return deck.str();
}

std::unique_ptr<Model> build(const std::string& deck, const std::string& tag) {
  const std::filesystem::path dir = test::scratch_dir(tag);
  std::ofstream(dir / "deck.dat") << deck;
  auto model = std::make_unique<Model>(deck_to_spec(deck::read_deck(dir / "deck.dat")));
  model->solve_statics();
  model->start_dynamics();
  return model;
}

void march(Model& model, double dt, double t_end) {
  const long steps = std::lround(t_end / dt);
  for (long k = 0; k < steps; ++k) model.advance(dt);
}

TEST(Rigid6Staggered, FreeHeaveFollowsTheClosedFormAtSecondOrder) {
  BodyRow b;
  b.z = -2.0;
  b.mass = 1.0e5;
  b.volume = 110.0;  // buoyancy exceeds the weight: released, the body rises
  b.c33 = 2.0e6;
  b.ca = 0.8;
  const double rho = 1025.0, g = 9.80665;
  const double mass = b.mass + rho * b.volume * b.ca;
  const double omega = std::sqrt(b.c33 / mass);
  const double z_eq = b.z + (rho * b.volume - b.mass) * g / b.c33;
  // 3.25 periods: a zero crossing, where a phase error shows at first order (at a turning point
  // it would show only at second order in the phase, fourth in dt).
  const double t_end = 3.25 * 2.0 * std::numbers::pi / omega;
  std::vector<double> errors;
  for (const double dt : {0.04, 0.02, 0.01}) {
    auto model = build(body_deck(b, dt, t_end, rho), "heave");
    march(*model, dt, t_end);
    const double exact = z_eq + (b.z - z_eq) * std::cos(omega * model->time());
    errors.push_back(std::abs(model->bodies()[0].motion.position.z() - exact));
    // The central difference's errors: the phase (omega dt)^2 / 24 per radian, and the
    // amplitude of its modified energy, (omega dt)^2 / 8 of the amplitude.
    const double bound = std::pow(omega * dt, 2) * (omega * model->time() / 24.0 + 1.0 / 8.0);
    EXPECT_LT(errors.back(), 1.05 * std::abs(b.z - z_eq) * bound) << "dt " << dt;
  }
  const double order = std::log2(errors[1] / errors[2]);
  std::printf("free heave: period %.4f s, errors %.3e %.3e %.3e m, observed order %.3f\n", 2.0 * std::numbers::pi / omega,
              errors[0], errors[1], errors[2], order);
  EXPECT_NEAR(order, 2.0, 0.1);
}

TEST(Rigid6Staggered, UndampedSpringMassConservesTheCentralDifferenceEnergy) {
  BodyRow b;
  b.z = 0.0;
  b.mass = 5.0e4;
  b.c33 = 3.0e6;
  const double g = 9.80665;
  const double omega = std::sqrt(b.c33 / b.mass);
  const double dt = 0.1 / omega;  // omega dt = 0.1
  const double z_eq = -b.mass * g / b.c33;
  const double periods = 50.0;
  auto model = build(body_deck(b, dt, periods * 2.0 * std::numbers::pi / omega, 0.0), "energy");
  const auto energies = [&](double& plain, double& modified) {
    const double x = model->bodies()[0].motion.position.z() - z_eq;
    const double v = model->bodies()[0].motion.velocity.z();
    plain = 0.5 * b.mass * v * v + 0.5 * b.c33 * x * x;
    modified = 0.5 * b.mass * v * v + 0.5 * b.c33 * x * x * (1.0 - std::pow(omega * dt, 2) / 4.0);
  };
  double plain0 = 0.0, modified0 = 0.0;
  energies(plain0, modified0);
  double worst_plain = 0.0, worst_modified = 0.0;
  const long steps = std::lround(periods * 2.0 * std::numbers::pi / omega / dt);
  for (long k = 0; k < steps; ++k) {
    model->advance(dt);
    double plain = 0.0, modified = 0.0;
    energies(plain, modified);
    worst_plain = std::max(worst_plain, std::abs(plain - plain0) / plain0);
    worst_modified = std::max(worst_modified, std::abs(modified - modified0) / modified0);
  }
  std::printf("spring-mass, omega dt = 0.1, %ld steps: modified energy drift %.3e, plain energy band %.3e "
              "(bound (omega dt)^2/4 = %.3e)\n",
              steps, worst_modified, worst_plain, std::pow(omega * dt, 2) / 4.0);
  EXPECT_LT(worst_modified, 1e-10);
  EXPECT_LT(worst_plain, 1.0001 * std::pow(omega * dt, 2) / 4.0);
  EXPECT_GT(worst_plain, 0.5 * std::pow(omega * dt, 2) / 4.0);  // the band is the scheme's, not zero
}

Eigen::Vector3d angular_momentum(const Model& model, const Eigen::Vector3d& inertia) {
  const object::RigidMotion& m = model.bodies()[0].motion;
  return m.rotation * inertia.asDiagonal() * m.rotation.transpose() * m.omega;
}

TEST(Rigid6Staggered, TorqueFreeSpinConservesAngularMomentumAtSecondOrder) {
  BodyRow b;
  b.mass = 1.0e3;
  b.inertia = {1.0e3, 2.0e3, 3.5e3};
  const Eigen::Vector3d omega0(0.2, 1.0, 0.3);  // near the unstable middle axis: it tumbles
  const double t_end = 10.0;
  std::vector<double> errors;
  for (const double dt : {0.02, 0.01, 0.005}) {
    auto model = build(body_deck(b, dt, t_end, 0.0), "spin");
    std::vector<object::RigidMotion> motion = model->free_body_motions();
    motion[0].omega = omega0;
    model->set_free_body_motions(motion);
    model->start_dynamics();  // the initial angular acceleration of the spinning state
    const Eigen::Vector3d momentum0 = angular_momentum(*model, b.inertia);
    march(*model, dt, t_end);
    errors.push_back((angular_momentum(*model, b.inertia) - momentum0).norm() / momentum0.norm());
  }
  const double order = std::log2(errors[1] / errors[2]);
  std::printf("torque-free spin: relative angular momentum errors %.3e %.3e %.3e, observed order %.3f\n", errors[0],
              errors[1], errors[2], order);
  EXPECT_LT(errors[2], 1e-3);
  EXPECT_NEAR(order, 2.0, 0.2);
}

TEST(Rigid6Staggered, BodyOnAChainConvergesAtSecondOrderInPositionAndTension) {
  BodyRow b;
  b.z = -3.0;
  b.mass = 2.0e5;
  b.volume = 240.0;
  b.c33 = 4.0e6;
  b.ca = 0.5;
  b.inertia = {5.0e6, 5.0e6, 5.0e6};
  const std::string points =
      "--------------------- POINTS ---------------------\n"
      "ID Type X Y Z\n(-) (-) (m) (m) (m)\n"
      "1 Body1 5.0 0.0 -2.0\n"
      "2 Fixed 100.0 0.0 -60.0\n";
  const std::string lines =
      "--------------------- LINES ---------------------\n"
      "ID NodeA NodeB Outputs\n(-) (-) (-) (-)\n1 1 2 -\n"
      "--------------------- SECTIONS ---------------------\n"
      "LineID LineType Length NumSegs\n(-) (-) (m) (-)\n1 chain 115.0 20\n";
  const double t_end = 4.0, sample = 0.04;
  // The position at t_end, and the fairlead tension history on the 0.04 s grid (its largest
  // difference between runs: a single instant could sit near a zero of the error).
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::VectorXd> tensions;
  for (const double dt : {0.04, 0.02, 0.01, 0.005}) {
    auto model = build(body_deck(b, dt, t_end, 1025.0, lines, points), "chain");
    const long per_sample = std::lround(sample / dt);
    Eigen::VectorXd history(std::lround(t_end / sample));
    for (Eigen::Index k = 0; k < history.size(); ++k) {
      for (long s = 0; s < per_sample; ++s) model->advance(dt);
      history[k] = model->lines()[0].end_force.head<3>().norm();
    }
    positions.push_back(model->bodies()[0].motion.position);
    tensions.push_back(history);
  }
  const auto position_difference = [&](int k) { return (positions[k] - positions[k + 1]).norm(); };
  const auto tension_difference = [&](int k) { return (tensions[k] - tensions[k + 1]).lpNorm<Eigen::Infinity>(); };
  const double position_order = std::log2(position_difference(1) / position_difference(2));
  const double tension_order = std::log2(tension_difference(1) / tension_difference(2));
  std::printf("body on a chain: position differences %.3e %.3e %.3e m (order %.3f); fairlead tension history "
              "differences %.3e %.3e %.3e N (order %.3f)\n",
              position_difference(0), position_difference(1), position_difference(2), position_order,
              tension_difference(0), tension_difference(1), tension_difference(2), tension_order);
  EXPECT_NEAR(position_order, 2.0, 0.25);
  EXPECT_NEAR(tension_order, 2.0, 0.3);
}

}  // namespace
}  // namespace cabledyn::model
