// The MoorDyn face's node load breakdown (GetLineNodeForce / Weight / Drag / FroudeKrilov /
// SeabedForce / M, GetPointM) at a static equilibrium, against closed forms computed here from
// the face's own node positions: the grounded nodes of MoorDyn's OC3-Hywind chains carry their
// submerged weight on the seabed, a chain's node mass is rho_A l + rho A l (Ca_n (I - t t^T) +
// Ca_t t t^T) over its two half elements, a chain hanging in a uniform current carries Morison
// drag and balances it (net force zero at every interior node), and a buoy's mass matrix is its
// mass and added mass plus its tether's end-node mass.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "cabledyn/moordyn/MoorDyn2.h"
#include "moordyn_face_fixture.hpp"
#include "moordyn_face_node_readers.hpp"

namespace cabledyn::moordyn_test {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665;
const std::string kCurrentDeck = std::string(CABLEDYN_SOURCE_DIR) + "/tests/unit/moordyn_face/decks/chain_in_current.dat";
const std::string kBuoyDeck = std::string(CABLEDYN_SOURCE_DIR) + "/tests/unit/capi/decks/tethered_buoy.dat";

// The closed-form lumped mass of a half element of unstretched length l0 along unit t.
Eigen::Matrix3d half_element_mass(double mass_per_length, double diameter, double ca_n, double ca_t, double l0,
                                  const Eigen::Vector3d& t) {
  const double area = 0.25 * std::numbers::pi * diameter * diameter;
  const Eigen::Matrix3d tt = t * t.transpose();
  return 0.5 * l0 * (mass_per_length * Eigen::Matrix3d::Identity() +
                     kRho * area * (ca_n * (Eigen::Matrix3d::Identity() - tt) + ca_t * tt));
}

// lines.txt: 3 chains of 902.2 m in 20 segments, 77.7066 kg/m, d 0.09 m, Ca 1, CaAx 0, anchors
// at 320 m depth with about 250 m of each chain on the bed; no current, no friction.
TEST(MoorDynFaceNodeLoads, GroundedNodesCarryTheirSubmergedWeightOnTheSeabed) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  init_lines(system.get());
  const double l0 = 902.2 / 20, area = 0.25 * std::numbers::pi * 0.09 * 0.09;
  const double w = (77.7066 - kRho * area) * kG;  // N/m
  int grounded = 0, suspended = 0;
  for (unsigned l = 1; l <= 3; ++l) {
    MoorDynLine line = MoorDyn_GetLine(system.get(), l);
    for (unsigned i = 1; i < 20; ++i) {
      const double node_weight = w * l0;
      const Eigen::Vector3d weight = get3(MoorDyn_GetLineNodeWeight, line, i);
      const Eigen::Vector3d seabed = get3(MoorDyn_GetLineNodeSeabedForce, line, i);
      EXPECT_NEAR(weight.z(), -node_weight, 1e-9 * node_weight) << "line " << l << " node " << i;
      EXPECT_LT(get3(MoorDyn_GetLineNodeDrag, line, i).norm(), 1e-9 * node_weight);          // at rest, still water
      EXPECT_LT(get3(MoorDyn_GetLineNodeFroudeKrilov, line, i).norm(), 1e-9 * node_weight);  // no fluid acceleration
      // The static equilibrium: the components balance at every interior node.
      EXPECT_LT(get3(MoorDyn_GetLineNodeForce, line, i).norm(), 1e-4 * node_weight) << "line " << l << " node " << i;
      const double z_before = get3(MoorDyn_GetLineNodePos, line, i - 1).z(), z = get3(MoorDyn_GetLineNodePos, line, i).z(),
                   z_after = get3(MoorDyn_GetLineNodePos, line, i + 1).z();
      // On the bed with both neighbours, neither of them the anchor (which sits on the bed's
      // surface while the free nodes sink in by w l / k, 2.6 mm here, tilting the first
      // segment's tension by enough to carry 0.13 % of the next node's weight): a flat run,
      // whose tension is horizontal.
      if (i >= 2 && std::max({z_before, z, z_after}) < -319.9) {
        ++grounded;
        EXPECT_NEAR(seabed.z(), node_weight, 1e-3 * node_weight) << "line " << l << " node " << i;
        EXPECT_EQ(seabed.head<2>().norm(), 0.0);  // no friction in this deck
      } else if (z > -319.0) {
        ++suspended;
        EXPECT_EQ(seabed.norm(), 0.0) << "line " << l << " node " << i;
      }
    }
  }
  EXPECT_GE(grounded, 3);
  EXPECT_GE(suspended, 30);
}

TEST(MoorDynFaceNodeLoads, NodeMassIsTheClosedFormLumpedMassOfItsHalfElements) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  init_lines(system.get());
  const double l0 = 902.2 / 20;
  MoorDynLine line = MoorDyn_GetLine(system.get(), 2);
  const auto half = [&](unsigned from, unsigned to) {
    const Eigen::Vector3d t = (get3(MoorDyn_GetLineNodePos, line, to) - get3(MoorDyn_GetLineNodePos, line, from)).normalized();
    return half_element_mass(77.7066, 0.09, 1.0, 0.0, l0, t);
  };
  for (unsigned i = 0; i <= 20; ++i) {
    Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
    if (i > 0) expected += half(i - 1, i);
    if (i < 20) expected += half(i, i + 1);
    EXPECT_LT((node_mass(line, i) - expected).norm(), 1e-9 * expected.norm()) << "node " << i;
  }
  double m[3][3];
  EXPECT_EQ(MoorDyn_GetLineNodeM(line, 21, m), MOORDYN_INVALID_VALUE);
}

// chain_in_current.dat: 180 m of chain (80 kg/m, d 0.12, Cd_n 1.2, Cd_t 0.4) from a Coupled
// fairlead to an anchor in a uniform current (0.3, 0.5, 0) m/s.
TEST(MoorDynFaceNodeLoads, AChainInACurrentCarriesMorisonDragAndBalancesIt) {
  SystemGuard system(kCurrentDeck);
  ASSERT_NE(system.get(), nullptr);
  const double x[3] = {-5.0, 0.0, -14.0};
  ASSERT_EQ(MoorDyn_Init(system.get(), x, nullptr), MOORDYN_SUCCESS);
  MoorDynLine line = MoorDyn_GetLine(system.get(), 1);
  const Eigen::Vector3d current(0.3, 0.5, 0.0);
  const double d = 0.12, c_n = 0.5 * kRho * d * 1.2, c_t = 0.5 * kRho * std::numbers::pi * d * 0.4;
  // Drag of one half element at rest: 1/2 l (c_n |u_n| u_n + c_t |u_t| u_t), l stretched.
  const auto half_drag = [&](unsigned from, unsigned to) {
    const Eigen::Vector3d chord = get3(MoorDyn_GetLineNodePos, line, to) - get3(MoorDyn_GetLineNodePos, line, from);
    const Eigen::Vector3d t = chord.normalized(), u_t = current.dot(t) * t, u_n = current - u_t;
    return (0.5 * chord.norm() * (c_n * u_n.norm() * u_n + c_t * u_t.norm() * u_t)).eval();
  };
  const double node_weight = (80.0 - kRho * 0.25 * std::numbers::pi * d * d) * kG * 9.0;
  double largest_drag = 0.0;
  for (unsigned i = 1; i < 20; ++i) {
    const Eigen::Vector3d drag = get3(MoorDyn_GetLineNodeDrag, line, i);
    const Eigen::Vector3d expected = half_drag(i - 1, i) + half_drag(i, i + 1);
    EXPECT_LT((drag - expected).norm(), 1e-6 * expected.norm()) << "node " << i;
    largest_drag = std::max(largest_drag, drag.norm());
    EXPECT_LT(get3(MoorDyn_GetLineNodeForce, line, i).norm(), 1e-4 * node_weight) << "node " << i << ": the static balance";
  }
  EXPECT_GT(largest_drag, 0.02 * node_weight) << "the current must load the chain";
}

// tethered_buoy.dat: Free point 1 (200 kg, 1 m^3, Ca 0.5) on a 9.9 m tether of 10 elements
// (1 kg/m, d 0.02 m, Ca_n 1, Ca_t 0) to Fixed point 2. MoorDyn's Point::getM: (m + rho V Ca) I
// plus the attached end node's mass matrix.
TEST(MoorDynFaceNodeLoads, PointMassIsItsOwnMassAndAddedMassPlusItsLinesEndNodes) {
  SystemGuard system(kBuoyDeck);
  ASSERT_NE(system.get(), nullptr);
  ASSERT_EQ(MoorDyn_Init(system.get(), nullptr, nullptr), MOORDYN_SUCCESS);
  MoorDynLine tether = MoorDyn_GetLine(system.get(), 1);
  const auto end_half = [&](unsigned end, unsigned next) {
    const Eigen::Vector3d t = (get3(MoorDyn_GetLineNodePos, tether, next) - get3(MoorDyn_GetLineNodePos, tether, end)).normalized();
    return half_element_mass(1.0, 0.02, 1.0, 0.0, 0.99, t);
  };
  double m[3][3];
  ASSERT_EQ(MoorDyn_GetPointM(MoorDyn_GetPoint(system.get(), 1), m), MOORDYN_SUCCESS);
  const Eigen::Matrix3d buoy = (200.0 + kRho * 1.0 * 0.5) * Eigen::Matrix3d::Identity() + end_half(0, 1);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[r][c], buoy(r, c), 1e-9 * buoy.norm()) << r << c;
  ASSERT_EQ(MoorDyn_GetPointM(MoorDyn_GetPoint(system.get(), 2), m), MOORDYN_SUCCESS);
  const Eigen::Matrix3d anchor = end_half(10, 9);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[r][c], anchor(r, c), 1e-9 * anchor.norm()) << r << c;
}

TEST(MoorDynFaceNodeLoads, LoadGettersNeedAnInitialisedSystemAndAValidNode) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  MoorDynLine line = MoorDyn_GetLine(system.get(), 1);
  double v[3], m[3][3];
  EXPECT_EQ(MoorDyn_GetLineNodeForce(line, 3, v), MOORDYN_INVALID_VALUE);  // before Init
  EXPECT_EQ(MoorDyn_GetLineNodeM(line, 3, m), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_GetPointM(MoorDyn_GetPoint(system.get(), 1), m), MOORDYN_INVALID_VALUE);
  init_lines(system.get());
  EXPECT_EQ(MoorDyn_GetLineNodeSeabedForce(line, 21, v), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_GetLineNodeDrag(line, 0, nullptr), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_GetLineNodeFroudeKrilov(line, 20, v), MOORDYN_SUCCESS);
}

}  // namespace
}  // namespace cabledyn::moordyn_test
