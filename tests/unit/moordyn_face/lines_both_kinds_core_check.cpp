// The MoorDyn face's lines cover both kinds (EI = 0 lines and bending cables) in deck LINES
// order, compared with an independent core Model built from the same deck and solved the same
// way (host motion at the deck positions, statics, dynamics started): counts, ids, node
// positions, velocities, tensions and curvatures in MoorDyn's node order (node 0 at the deck's
// AttachA, so a bending cable written anchor first reads the core's nodes backwards), the
// attached ends of each point and GetFASTtens. The bending force of a cable's nodes is checked
// against central differences of its elements' bending energy, their masses against closed
// forms.
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn/moordyn/MoorDyn2.h"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/line/hermite_node_loads.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/node_loads.hpp"
#include "moordyn_face_fixture.hpp"
#include "moordyn_face_node_readers.hpp"

namespace cabledyn::moordyn_test {
namespace {

const std::string kDeck = std::string(CABLEDYN_SOURCE_DIR) + "/tests/unit/moordyn_face/decks/cable_and_chain.dat";

// The core model as MoorDyn_Init drives it: host motion at the deck positions, statics,
// dynamics started, the bending cables without a factor kept across steps.
std::unique_ptr<model::Model> core_model(const std::string& path) {
  deck::ParseSettings settings;
  settings.use = deck::DeckUse::kCoupled;
  model::ModelSpec spec = model::deck_to_spec(deck::read_deck(path, settings));
  spec.hermite.reuse_factor_across_steps = false;
  auto core = std::make_unique<model::Model>(std::move(spec));
  std::vector<Eigen::Vector3d> positions;
  for (const auto& point : core->spec().points) positions.push_back(point.position);
  core->host_motion().activate(positions);
  core->set_commit_unconverged(true);
  core->solve_statics();
  core->start_dynamics();
  return core;
}

// The face initialised with its Coupled points (1 and 3) at their deck positions.
void init_at_deck(MoorDyn system) {
  const double x[6] = {5.0, 0.0, -14.0, -5.0, 0.0, -14.0};
  ASSERT_EQ(MoorDyn_Init(system, x, nullptr), MOORDYN_SUCCESS);
}

TEST(MoorDynFaceLines, BothKindsAreMoorDynLinesInDeckOrderWithTheCoresNodes) {
  SystemGuard face(kDeck);
  ASSERT_NE(face.get(), nullptr);
  init_at_deck(face.get());
  const auto core = core_model(kDeck);
  ASSERT_EQ(core->hermite_lines().size(), 1u);
  ASSERT_EQ(core->lines().size(), 1u);

  unsigned count = 0;
  ASSERT_EQ(MoorDyn_GetNumberLines(face.get(), &count), MOORDYN_SUCCESS);
  EXPECT_EQ(count, 2u);
  MoorDynLine cable = MoorDyn_GetLine(face.get(), 1), chain = MoorDyn_GetLine(face.get(), 2);
  ASSERT_NE(cable, nullptr);
  ASSERT_NE(chain, nullptr);
  EXPECT_EQ(MoorDyn_GetLine(face.get(), 3), nullptr);
  int id = 0;
  EXPECT_EQ(MoorDyn_GetLineID(cable, &id), MOORDYN_SUCCESS);
  EXPECT_EQ(id, 1);
  EXPECT_EQ(MoorDyn_GetLineID(chain, &id), MOORDYN_SUCCESS);
  EXPECT_EQ(id, 2);
  double length = 0.0;
  EXPECT_EQ(MoorDyn_GetLineUnstretchedLength(cable, &length), MOORDYN_SUCCESS);
  EXPECT_NEAR(length, 52.101 + 50.0 + 68.114, 1e-9);
  // EA of either kind by its deck LINES position (the chain is the model's EI = 0 line 0 but
  // MoorDyn's line 2), and the EI = 0 setter reaching the chain, not a line of that index.
  double ea = 0.0;
  int constant = -1;
  EXPECT_EQ(MoorDyn_GetLineConstantEA(cable, &ea), MOORDYN_SUCCESS);
  EXPECT_EQ(ea, 4.69e8);
  EXPECT_EQ(MoorDyn_IsLineConstantEA(cable, &constant), MOORDYN_SUCCESS);
  EXPECT_EQ(constant, 1);
  EXPECT_EQ(MoorDyn_GetLineConstantEA(chain, &ea), MOORDYN_SUCCESS);
  EXPECT_EQ(ea, 5.0e8);
  EXPECT_EQ(MoorDyn_SetLineConstantEA(cable, 6.0e8), MOORDYN_NON_IMPLEMENTED);
  EXPECT_EQ(MoorDyn_SetLineConstantEA(chain, 6.0e8), MOORDYN_SUCCESS);
  EXPECT_EQ(MoorDyn_GetLineConstantEA(chain, &ea), MOORDYN_SUCCESS);
  EXPECT_EQ(ea, 6.0e8);
  EXPECT_EQ(MoorDyn_SetLineConstantEA(chain, 5.0e8), MOORDYN_SUCCESS);  // back to the deck's

  const model::HermiteLineResult& core_cable = core->hermite_lines()[0];
  const model::LineResult& core_chain = core->lines()[0];
  unsigned n = 0;
  ASSERT_EQ(MoorDyn_GetLineN(cable, &n), MOORDYN_SUCCESS);
  ASSERT_EQ(static_cast<int>(n), core_cable.line->element_count());
  unsigned nodes = 0;
  ASSERT_EQ(MoorDyn_GetLineNumberNodes(cable, &nodes), MOORDYN_SUCCESS);
  EXPECT_EQ(nodes, n + 1);
  // Written anchor first: MoorDyn's node 0 is at the anchor (point 2), the core's last node.
  EXPECT_LT((get3(MoorDyn_GetLineNodePos, cable, 0) - Eigen::Vector3d(125.0, 0.0, -80.0)).norm(), 1e-9);
  EXPECT_LT((get3(MoorDyn_GetLineNodePos, cable, n) - Eigen::Vector3d(5.0, 0.0, -14.0)).norm(), 1e-9);
  for (unsigned i = 0; i <= n; ++i) {
    const int c = static_cast<int>(n - i);
    EXPECT_LT((get3(MoorDyn_GetLineNodePos, cable, i) - core_cable.positions.segment<3>(3 * c)).norm(), 1e-9) << i;
    EXPECT_LT((get3(MoorDyn_GetLineNodeVel, cable, i) - core_cable.velocities.segment<3>(3 * c)).norm(), 1e-9) << i;
    double curvature = NAN;
    EXPECT_EQ(MoorDyn_GetLineNodeCurv(cable, i, &curvature), MOORDYN_SUCCESS);
    EXPECT_NEAR(curvature, core_cable.node_curvature[c], 1e-9 * (1.0 + core_cable.node_curvature[c])) << i;
  }
  EXPECT_EQ(MoorDyn_GetLineNodePos(cable, n + 1, std::array<double, 3>{}.data()), MOORDYN_INVALID_VALUE);

  // Segment tensions along each element's chord, MoorDyn's node tension their mean inside.
  const auto segment = [&](unsigned k) {  // MoorDyn segment k of the cable = core element n - 1 - k
    const int e = static_cast<int>(n - 1 - k);
    const Eigen::Vector3d axis = core_cable.positions.segment<3>(3 * e) - core_cable.positions.segment<3>(3 * (e + 1));
    return (core_cable.element_tension[e] / axis.norm() * axis).eval();
  };
  for (unsigned i = 1; i < n; ++i)
    EXPECT_LT((get3(MoorDyn_GetLineNodeTen, cable, i) - 0.5 * (segment(i - 1) + segment(i))).norm(),
              1e-9 * core_cable.element_tension[0])
        << i;
  double fairlead = 0.0;
  EXPECT_EQ(MoorDyn_GetLineFairTen(cable, &fairlead), MOORDYN_SUCCESS);
  EXPECT_NEAR(fairlead, core_cable.element_tension[0], 1e-9 * core_cable.element_tension[0]);

  // The chain, fairlead first: MoorDyn's node i is the core's node i.
  unsigned chain_n = 0;
  ASSERT_EQ(MoorDyn_GetLineN(chain, &chain_n), MOORDYN_SUCCESS);
  ASSERT_EQ(static_cast<int>(chain_n), core_chain.line->element_count());
  for (unsigned i = 0; i <= chain_n; ++i)
    EXPECT_LT((get3(MoorDyn_GetLineNodePos, chain, i) - core_chain.state->q.segment<3>(3 * i)).norm(), 1e-9) << i;

  // GetFASTtens, deck order: the cable's fairlead is its AttachB (point 1), the core's End A.
  const int lines = 2;
  float fair_h[2], fair_v[2], anchor_h[2], anchor_v[2];
  ASSERT_EQ(MoorDyn_GetFASTtens(face.get(), &lines, fair_h, fair_v, anchor_h, anchor_v), MOORDYN_SUCCESS);
  const Eigen::Vector3d cable_fair = core_cable.end_force.head<3>(), cable_anchor = core_cable.end_force.tail<3>();
  EXPECT_NEAR(fair_h[0], cable_fair.head<2>().norm(), 1e-6 * cable_fair.norm());
  EXPECT_NEAR(fair_v[0], -cable_fair.z(), 1e-6 * cable_fair.norm());
  EXPECT_NEAR(anchor_h[0], cable_anchor.head<2>().norm(), 1e-6 * cable_fair.norm());
  EXPECT_NEAR(anchor_v[0], cable_anchor.z(), 1e-6 * cable_fair.norm());
  const Eigen::Vector3d chain_fair = core_chain.end_force.head<3>();
  EXPECT_NEAR(fair_h[1], chain_fair.head<2>().norm(), 1e-6 * chain_fair.norm());
  EXPECT_GT(fair_h[0], 0.0f);
}

TEST(MoorDynFaceLines, PointsCountTheEndsOfBothKindsInDeckOrder) {
  SystemGuard face(kDeck);
  ASSERT_NE(face.get(), nullptr);
  init_at_deck(face.get());
  MoorDynLine cable = MoorDyn_GetLine(face.get(), 1), chain = MoorDyn_GetLine(face.get(), 2);
  struct Expected {
    unsigned point;
    MoorDynLine line;
    int end;  // the deck's AttachA = 0, AttachB = 1
  };
  const Expected expected[] = {{1, cable, 1}, {2, cable, 0}, {3, chain, 0}, {4, chain, 1}};
  for (const Expected& e : expected) {
    MoorDynPoint point = MoorDyn_GetPoint(face.get(), e.point);
    unsigned attached = 0;
    ASSERT_EQ(MoorDyn_GetPointNAttached(point, &attached), MOORDYN_SUCCESS);
    EXPECT_EQ(attached, 1u) << "point " << e.point;
    MoorDynLine line = nullptr;
    int end = -1;
    ASSERT_EQ(MoorDyn_GetPointAttached(point, 0, &line, &end), MOORDYN_SUCCESS);
    EXPECT_EQ(line, e.line) << "point " << e.point;
    EXPECT_EQ(end, e.end) << "point " << e.point;
    EXPECT_EQ(MoorDyn_GetPointAttached(point, 1, &line, &end), MOORDYN_INVALID_VALUE);
  }
  unsigned attached = 7;
  ASSERT_EQ(MoorDyn_GetPointNAttached(MoorDyn_GetPoint(face.get(), 5), &attached), MOORDYN_SUCCESS);
  EXPECT_EQ(attached, 0u);
}

TEST(MoorDynFaceLines, ABendingCableGivesItsBendingForceAndRefusesTheDragFroudeKrylovSeabedSplitByName) {
  SystemGuard face(kDeck);
  ASSERT_NE(face.get(), nullptr);
  init_at_deck(face.get());
  const auto core = core_model(kDeck);
  const model::HermiteLineResult& core_cable = core->hermite_lines()[0];
  MoorDynLine cable = MoorDyn_GetLine(face.get(), 1), chain = MoorDyn_GetLine(face.get(), 2);
  unsigned n = 0;
  ASSERT_EQ(MoorDyn_GetLineN(cable, &n), MOORDYN_SUCCESS);
  const std::vector<Eigen::Vector3d> bending =
      line::hermite_node_bending_force(*core_cable.line, core_cable.state->q, core_cable.state->v);
  double largest = 0.0;
  for (unsigned i = 0; i <= n; ++i) {
    const Eigen::Vector3d expected = bending[n - i];
    largest = std::max(largest, expected.norm());
    EXPECT_LT((get3(MoorDyn_GetLineNodeBendStiff, cable, i) - expected).norm(), 1e-9 * (1.0 + expected.norm())) << i;
  }
  EXPECT_GT(largest, 0.0) << "the lazy wave bends";
  EXPECT_TRUE(get3(MoorDyn_GetLineNodeBendStiff, chain, 3).isZero(0.0));  // EI = 0

  // The drag, Froude-Krylov and seabed parts are split out for EI = 0 lines only.
  double v[3];
  EXPECT_EQ(MoorDyn_GetLineNodeDrag(cable, 3, v), MOORDYN_NON_IMPLEMENTED);
  EXPECT_EQ(MoorDyn_GetLineNodeFroudeKrilov(cable, 3, v), MOORDYN_NON_IMPLEMENTED);
  EXPECT_EQ(MoorDyn_GetLineNodeSeabedForce(cable, 3, v), MOORDYN_NON_IMPLEMENTED);
  EXPECT_EQ(MoorDyn_GetLineNodeDrag(chain, 3, v), MOORDYN_SUCCESS);
}

// A bending cable's net force and mass through the face are the core's committed dynamic force
// (f_ext - f_int on the node positions) and translational lumped mass, in MoorDyn's order; the
// point at its fairlead adds that end node's mass (MoorDyn's Point::getM).
TEST(MoorDynFaceLines, ABendingCableGivesItsNodesNetForceAndMassInMoorDynOrder) {
  SystemGuard face(kDeck);
  ASSERT_NE(face.get(), nullptr);
  init_at_deck(face.get());
  const auto core = core_model(kDeck);
  const model::HermiteNodeLoads loads = model::committed_hermite_node_loads(*core, 0);
  MoorDynLine cable = MoorDyn_GetLine(face.get(), 1);
  unsigned n = 0;
  ASSERT_EQ(MoorDyn_GetLineN(cable, &n), MOORDYN_SUCCESS);
  double weight_scale = 0.0;
  for (unsigned i = 0; i <= n; ++i) weight_scale = std::max(weight_scale, get3(MoorDyn_GetLineNodeWeight, cable, i).norm());
  for (unsigned i = 0; i <= n; ++i) {
    const Eigen::Vector3d net = get3(MoorDyn_GetLineNodeForce, cable, i);
    EXPECT_LT((net - loads.net[n - i]).norm(), 1e-9 * weight_scale) << i;
    EXPECT_LT((node_mass(cable, i) - loads.mass[n - i]).norm(), 1e-9 * loads.mass[n - i].norm()) << i;
    // The static equilibrium: interior nodes balance; the ends carry the supports' reactions.
    if (i > 0 && i < n) {
      EXPECT_LT(net.norm(), 1e-4 * weight_scale) << i;
    }
  }
  EXPECT_GT(get3(MoorDyn_GetLineNodeForce, cable, n).norm(), weight_scale);  // the fairlead carries its support
  double m[3][3];
  ASSERT_EQ(MoorDyn_GetPointM(MoorDyn_GetPoint(face.get(), 1), m), MOORDYN_SUCCESS);  // point 1 holds node n
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[r][c], loads.mass[0](r, c), 1e-9 * loads.mass[0].norm());
}

// Closed forms of the translational lumped mass: the structural part sums to the cable's mass
// sum rho_A L, and on a straight submerged cable every node carries L0/2 (rho_A I + rho A
// (Ca_n (I - t t^T) + Ca_t t t^T)) of each of its elements (rho A = pi d^2 / 4 rho_w).
TEST(MoorDynFaceLines, BendingCableNodeMassesHaveTheirClosedForms) {
  const auto core = core_model(kDeck);
  const line::HermiteLine& lazy_wave = *core->hermite_lines()[0].line;
  std::vector<line::Mat12> structural;
  for (int e = 0; e < lazy_wave.element_count(); ++e) structural.push_back(lazy_wave.element_mass(e));
  Eigen::Matrix3d total = Eigen::Matrix3d::Zero();
  for (const auto& m : line::hermite_node_translational_mass(lazy_wave, structural)) total += m;
  const double mass = 36.70 * (52.101 + 68.114) + 59.53 * 50.0;
  EXPECT_LT((total - mass * Eigen::Matrix3d::Identity()).norm(), 1e-9 * mass);

  line::HermiteSection section;
  section.type = {"straight", 0.2, 40.0, 1.0e8, 0.0, 1.2, 0.1, 0.9, 0.3};
  section.bending_stiffness = 1.0e4;
  section.length = 40.0;
  section.segments = 8;
  env::Environment environment;
  const line::HermiteLine straight("straight cable", {section}, environment);
  const Eigen::Vector3d t = Eigen::Vector3d(1.0, 0.5, -0.2).normalized();
  const Eigen::VectorXd q = straight.straight_state(Eigen::Vector3d(0.0, 0.0, -30.0), t);
  const env::StillWater still;
  line::HermiteStaticOptions options;
  options.fluid = &still;
  options.buoyancy_recovery = true;
  std::vector<line::Mat12> masses;
  straight.step_masses(q, options, masses);
  const std::vector<Eigen::Matrix3d> node = line::hermite_node_translational_mass(straight, masses);
  const double l0 = 5.0, area = 0.25 * M_PI * 0.2 * 0.2;
  const Eigen::Matrix3d tt = t * t.transpose();
  const Eigen::Matrix3d half = 0.5 * l0 * (40.0 * Eigen::Matrix3d::Identity() +
                                           1025.0 * area * (0.9 * (Eigen::Matrix3d::Identity() - tt) + 0.3 * tt));
  for (int i = 0; i < straight.node_count(); ++i) {
    const Eigen::Matrix3d expected = (i == 0 || i == straight.node_count() - 1) ? half : (2.0 * half).eval();
    EXPECT_LT((node[i] - expected).norm(), 1e-9 * expected.norm()) << "node " << i;
  }
}

// -dU_b/dr_i by central differences of the elements' bending energy, U_b = U(EI) - U(EI = 0),
// on the static lazy wave: the bending force is the energy's gradient (step 1e-6 m on nodes a
// few metres apart; truncation O(h^2 U''') is far below the 1e-4 relative tolerance).
TEST(MoorDynFaceLines, BendingForceIsMinusTheGradientOfTheBendingEnergy) {
  const auto core = core_model(kDeck);
  const model::HermiteLineResult& cable = core->hermite_lines()[0];
  const line::HermiteLine& mesh = *cable.line;
  const auto bending_energy = [&](const Eigen::VectorXd& q) {
    double energy = 0.0;
    for (int e = 0; e < mesh.element_count(); ++e) {
      line::HermiteElementParams without = mesh.elements()[e].params;
      without.bending_stiffness = 0.0;
      energy += line::hermite_element_energy(mesh.elements()[e].params, mesh.element_dofs(q, e)) -
                line::hermite_element_energy(without, mesh.element_dofs(q, e));
    }
    return energy;
  };
  const std::vector<Eigen::Vector3d> force = line::hermite_node_bending_force(mesh, cable.state->q, cable.state->v);
  double largest = 0.0;
  for (const auto& f : force) largest = std::max(largest, f.norm());
  const double h = 1e-6;
  for (int node = 1; node < mesh.node_count() - 1; node += 5)
    for (int c = 0; c < 3; ++c) {
      Eigen::VectorXd plus = cable.state->q, minus = cable.state->q;
      plus[6 * node + c] += h;
      minus[6 * node + c] -= h;
      const double difference = -(bending_energy(plus) - bending_energy(minus)) / (2.0 * h);
      EXPECT_NEAR(force[node][c], difference, 1e-4 * largest) << "node " << node << " component " << c;
    }
}

}  // namespace
}  // namespace cabledyn::moordyn_test
