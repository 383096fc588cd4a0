// Verification: the load a prescribed body takes from its lines and the analytic derivative of
// that load with respect to the body's pose (spec "Tension and coupled loads"). A Coupled body
// carries two chain catenaries; moving its pose by small translations and rotations about the
// reference point and re-solving the statics changes the force and moment by d_dq times the
// motion (central differences, 1e-4 of the derivative's scale); at rest the coupled load is
// the body's resultant (force, and moment about the reference point).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <Eigen/Eigenvalues>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/math/rotation.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

constexpr const char* kDeck =
    "CableDyn test deck: a held body on two chains\n"
    "--------------------- LINE TYPES ---------------------\n"
    "TypeName Diam MassDenInAir EA BA EI Cd_n Cd_t Ca_n Ca_t\n"
    "(-) (m) (kg/m) (N) (N-s) (N-m^2) (-) (-) (-) (-)\n"
    "chain 0.1 100.0 1.0e9 -1.0 0.0 1.2 0.5 1.0 0.0\n"
    "--------------------- BODIES ---------------------\n"
    "ID Type X Y Z Roll Pitch Yaw Mass Vol C33 C44 C55 CdA Ca\n"
    "(-) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m3) (N/m) (Nm/rad) (Nm/rad) (m2) (-)\n"
    "1 Coupled 1.0 2.0 -5.0 2.0 -3.0 20.0 1.0e4 0.0 0.0 0.0 0.0 0.0 0.0\n"
    "--------------------- POINTS ---------------------\n"
    "ID Type X Y Z\n(-) (-) (m) (m) (m)\n"
    "1 Body1 10.0 0.0 -3.0\n"
    "2 Fixed 110.0 40.0 -50.0\n"
    "3 Body1 -8.0 5.0 -2.0\n"
    "4 Fixed -100.0 -30.0 -50.0\n"
    "--------------------- LINES ---------------------\n"
    "ID NodeA NodeB Outputs\n(-) (-) (-) (-)\n"
    "1 1 2 -\n"
    "2 3 4 -\n"
    "--------------------- SECTIONS ---------------------\n"
    "LineID LineType Length NumSegs\n(-) (-) (m) (-)\n"
    "1 chain 125.0 30\n"
    "2 chain 118.0 30\n"
    "--------------------- OPTIONS ---------------------\n"
    "50.0 WtrDpth\n";

ModelSpec base_spec() {
  const std::filesystem::path dir = test::scratch_dir("body_coupled_load");
  std::ofstream(dir / "deck.dat") << kDeck;
  return deck_to_spec(deck::read_deck(dir / "deck.dat"));
}

// The body's (force, moment) after statics with its pose moved by (dr, dtheta).
Eigen::Matrix<double, 6, 1> load_at(const Eigen::Matrix<double, 6, 1>& motion) {
  ModelSpec spec = base_spec();
  const object::RigidMotion pose = spec.bodies[0].motion->at(0.0);
  spec.bodies[0].motion = std::make_shared<object::HeldPose>(
      pose.position + motion.head<3>(), math::so3_exp(motion.tail<3>()) * pose.rotation);
  Model model(std::move(spec));
  model.solve_statics();
  Eigen::Matrix<double, 6, 1> out;
  out << model.bodies()[0].force, model.bodies()[0].moment;
  return out;
}

TEST(BodyCoupledLoad, PoseDerivativeMatchesDifferencesOfTheStatics) {
  Model model(base_spec());
  model.solve_statics();
  const CoupledLoad coupled = model.body_coupled_load(1);
  const BodyResult& body = model.bodies()[0];
  EXPECT_LT((coupled.load.head<3>() - body.force).norm(), 1e-9 * body.force.norm());
  EXPECT_LT((coupled.load.tail<3>() - body.moment).norm(), 1e-9 * body.moment.norm());
  EXPECT_GT(body.moment.norm(), 1e4);

  Eigen::Matrix<double, 6, 6> difference;
  for (int j = 0; j < 6; ++j) {
    const double h = j < 3 ? 1e-3 : 1e-5;
    Eigen::Matrix<double, 6, 1> step = Eigen::Matrix<double, 6, 1>::Zero();
    step[j] = h;
    difference.col(j) = (load_at(step) - load_at(-step)) / (2 * h);
  }
  const double scale = coupled.d_dq.norm();
  EXPECT_GT(scale, 1e3);
  std::printf("body pose stiffness: |d_dq| = %.4e, |differences - d_dq| / |d_dq| = %.2e\n", scale,
              (difference - coupled.d_dq).norm() / scale);
  EXPECT_LT((difference - coupled.d_dq).norm(), 1e-4 * scale)
      << "analytic\n" << coupled.d_dq << "\ndifferences\n" << difference;
  // The condensed mass is symmetric and negative definite in the translations.
  const Eigen::Matrix3d mass = coupled.d_da.topLeftCorner<3, 3>();
  EXPECT_LT((mass - mass.transpose()).norm(), 1e-9 * mass.norm());
  EXPECT_LT(mass.eigenvalues().real().maxCoeff(), 0.0);
}

TEST(BodyCoupledLoad, APointLoadIsItsLineEndForce) {
  Model model(base_spec());
  model.solve_statics();
  const CoupledLoad point = model.point_coupled_load(1);
  EXPECT_LT((point.load.head<3>() - model.points()[model.point_index(1)].force).norm(),
            1e-9 * point.load.norm());
  EXPECT_EQ(point.d_dq.rightCols<3>().norm(), 0.0);
  EXPECT_THROW(model.point_coupled_load(99), InputError);
}

}  // namespace
}  // namespace cabledyn::model
