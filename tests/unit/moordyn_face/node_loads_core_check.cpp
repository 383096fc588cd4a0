// Verification of line::evaluate_node_loads, the core query behind the MoorDyn face's node
// getters: each component against its closed form (a straight line at rest in still water, in
// a uniform current normal to and along it, in a uniform fluid acceleration), and the whole
// split against the line's own residual (TensionLine::evaluate) on a state that exercises
// every term: net = -R(q, v, a = 0) and the lumped masses = R(q, v, a = e_c) - R(q, v, 0), the
// mass applied to a uniform unit acceleration.
#include <cmath>
#include <cstdio>
#include <string>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/line/tension_line.hpp"
#include "cabledyn_core/line/tension_line_node_loads.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/node_loads.hpp"

namespace cabledyn::line {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665;
constexpr double kDiameter = 0.1, kMassPerLength = 20.0, kEA = 1.0e8;
constexpr double kCdN = 1.2, kCdT = 0.3, kCaN = 0.8, kCaT = 0.2;
constexpr int kSegments = 6;
constexpr double kLength = 60.0, kL0 = kLength / kSegments;
const double kArea = 0.25 * std::numbers::pi * kDiameter * kDiameter;

TensionLine make_line(const env::Environment& environment) {
  LineSection section;
  section.type = {"test", kDiameter, kMassPerLength, kEA, 1.0e5, kCdN, kCdT, kCaN, kCaT};
  section.length = kLength;
  section.segments = kSegments;
  return TensionLine("line 1", {section}, environment);
}

env::Environment still_water() {
  env::Environment environment;
  environment.water_density = kRho;
  environment.gravity = kG;
  return environment;
}

// Nodes on a straight line from `start` along unit `axis`, spaced stretch * L0, at rest.
LineKinematics straight(const Eigen::Vector3d& start, const Eigen::Vector3d& axis, double stretch) {
  const int n = kSegments + 1;
  LineKinematics state{Eigen::VectorXd::Zero(3 * n), Eigen::VectorXd::Zero(3 * n), Eigen::VectorXd::Zero(3 * n)};
  for (int i = 0; i < n; ++i) state.q.segment<3>(3 * i) = start + (i * stretch * kL0) * axis;
  return state;
}

std::vector<env::FluidSample> uniform_fluid(const Eigen::Vector3d& velocity, const Eigen::Vector3d& acceleration) {
  env::FluidSample sample;
  sample.velocity = velocity;
  sample.acceleration = acceleration;
  return std::vector<env::FluidSample>(kSegments + 1, sample);
}

// The share of the line a node carries: half an element at an end, a whole one inside.
double share(int node) { return (node == 0 || node == kSegments) ? 0.5 : 1.0; }

void expect_vector_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance,
                        const char* what, int node) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(actual[c], expected[c], tolerance) << what << " node " << node << " component " << c;
}

// Closed form: a line at rest at zero strain in still water carries only its submerged weight;
// its node mass is rho_A l I + rho A l (Ca_n (I - t t^T) + Ca_t t t^T).
TEST(TensionLineNodeLoads, StillWaterLineAtRestCarriesItsSubmergedWeightAndClosedFormMass) {
  const TensionLine line = make_line(still_water());
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  const LineKinematics state = straight(Eigen::Vector3d(0.0, 0.0, -50.0), axis, 1.0);
  const NodeLoads loads = evaluate_node_loads(line, state, uniform_fluid({0, 0, 0}, {0, 0, 0}), {});
  const double w = (kMassPerLength - kRho * kArea) * kG;  // N/m, + down
  const Eigen::Matrix3d tt = axis * axis.transpose();
  for (int i = 0; i <= kSegments; ++i) {
    const double l = share(i) * kL0;
    expect_vector_near(loads.drag[i], Eigen::Vector3d::Zero(), 1e-12, "drag", i);
    expect_vector_near(loads.froude_krylov[i], Eigen::Vector3d::Zero(), 1e-12, "Froude-Krylov", i);
    expect_vector_near(loads.seabed[i], Eigen::Vector3d::Zero(), 0.0, "seabed", i);
    expect_vector_near(loads.tension[i], Eigen::Vector3d::Zero(), 1e-6, "tension", i);
    expect_vector_near(loads.weight[i], Eigen::Vector3d(0.0, 0.0, -w * l), 1e-9 * w * l, "weight", i);
    expect_vector_near(loads.net[i], loads.weight[i], 1e-6, "net", i);
    const Eigen::Matrix3d expected = kMassPerLength * l * Eigen::Matrix3d::Identity() +
                                     kRho * kArea * l * (kCaN * (Eigen::Matrix3d::Identity() - tt) + kCaT * tt);
    EXPECT_LT((loads.mass[i] - expected).norm(), 1e-10 * expected.norm()) << "node " << i;
  }
}

// Closed form: a uniform current u on a straight line at rest, stretched 1 %: Morison drag
// 1/2 rho Cd_n d |u_n| u_n l normal to it, 1/2 rho Cd_t pi d |u_t| u_t l along it, l the
// node's share of the stretched length; a horizontal and a vertical line, both directions.
TEST(TensionLineNodeLoads, UniformCurrentGivesMorisonDragOnTheStretchedLength) {
  const TensionLine line = make_line(still_water());
  const double stretch = 1.01;
  struct Case {
    Eigen::Vector3d axis, current;
  };
  const Case cases[] = {{Eigen::Vector3d::UnitX(), Eigen::Vector3d(0.0, 0.7, 0.0)},  // horizontal, normal
                        {Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0.5, 0.0, 0.0)},  // vertical, normal
                        {Eigen::Vector3d::UnitX(), Eigen::Vector3d(0.6, 0.0, 0.0)},  // horizontal, along
                        {Eigen::Vector3d::UnitX(), Eigen::Vector3d(0.6, 0.8, 0.0)}};  // both at once
  for (const Case& c : cases) {
    const LineKinematics state = straight(Eigen::Vector3d(0.0, 0.0, -100.0), c.axis, stretch);
    const NodeLoads loads = evaluate_node_loads(line, state, uniform_fluid(c.current, {0, 0, 0}), {});
    const Eigen::Vector3d u_t = c.current.dot(c.axis) * c.axis, u_n = c.current - u_t;
    for (int i = 0; i <= kSegments; ++i) {
      const double l = share(i) * stretch * kL0;
      const Eigen::Vector3d expected = 0.5 * kRho * kCdN * kDiameter * u_n.norm() * u_n * l +
                                       0.5 * kRho * kCdT * std::numbers::pi * kDiameter * u_t.norm() * u_t * l;
      expect_vector_near(loads.drag[i], expected, 1e-10 * (1.0 + expected.norm()), "drag", i);
      expect_vector_near(loads.froude_krylov[i], Eigen::Vector3d::Zero(), 1e-12, "Froude-Krylov", i);
    }
  }
}

// Closed form: a uniform fluid acceleration du/dt: rho A L0 ((1 + Ca_n) a_n + (1 + Ca_t) a_t)
// on the node's share of the unstretched length (MoorDyn's Ap + Aq), no drag at rest.
TEST(TensionLineNodeLoads, UniformFluidAccelerationGivesFroudeKrylovWithAddedMassCoefficients) {
  const TensionLine line = make_line(still_water());
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  const Eigen::Vector3d fluid_acceleration(0.3, -0.2, 0.4);
  const LineKinematics state = straight(Eigen::Vector3d(0.0, 0.0, -30.0), axis, 1.0);
  const NodeLoads loads = evaluate_node_loads(line, state, uniform_fluid({0, 0, 0}, fluid_acceleration), {});
  const Eigen::Vector3d a_t = fluid_acceleration.dot(axis) * axis, a_n = fluid_acceleration - a_t;
  for (int i = 0; i <= kSegments; ++i) {
    const double l = share(i) * kL0;
    const Eigen::Vector3d expected = kRho * kArea * l * ((1.0 + kCaN) * a_n + (1.0 + kCaT) * a_t);
    expect_vector_near(loads.froude_krylov[i], expected, 1e-10 * expected.norm(), "Froude-Krylov", i);
    expect_vector_near(loads.drag[i], Eigen::Vector3d::Zero(), 1e-12, "drag", i);
  }
}

// Consistency with the residual the stepper solves, R = M a + f_int - f_ext: on a slack,
// moving line that crosses the free surface, lies partly on a seabed with friction springs
// and sits in waves over a current, the components sum to -R(q, v, 0) at every node, and the
// lumped masses are the mass applied to a uniform unit acceleration, R(e_c) - R(0).
TEST(TensionLineNodeLoads, ComponentsSumToTheLineResidualAndMassesLumpItsMassMatrix) {
  env::Environment environment = still_water();
  environment.water_depth = 40.0;
  environment.seabed_stiffness = 3.0e6;
  environment.seabed_damping = 3.0e5;
  environment.friction = env::SeabedFriction::isotropic_mu(0.5);
  const TensionLine line = make_line(environment);
  const int n = kSegments + 1;
  LineKinematics state{Eigen::VectorXd::Zero(3 * n), Eigen::VectorXd::Zero(3 * n), Eigen::VectorXd::Zero(3 * n)};
  std::vector<env::FluidSample> fluid(n);
  Eigen::VectorXd anchors(2 * n);
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / kSegments;
    // Slack (chords shorter than L0), from 2 m above the surface down to 5 cm into the bed
    // over the last two nodes.
    state.q.segment<3>(3 * i) << 4.0 * i, 0.8 * std::sin(3.0 * s), 2.0 - 42.0 * std::min(1.0, 1.25 * s) - 0.05 * (i >= 5);
    state.v.segment<3>(3 * i) << 0.2 * std::cos(2.0 * s), -0.1 * s, 0.05 * (1.0 - s);
    state.a.segment<3>(3 * i) << 0.3 * s, 0.1, -0.2 * s;
    fluid[i].velocity << 0.4 + 0.1 * s, 0.2 * s, -0.05;
    fluid[i].acceleration << 0.1 * std::cos(s), 0.05, 0.2 * s;
    fluid[i].surface_z = 0.3 * std::sin(4.0 * s);
    anchors.segment<2>(2 * i) = state.q.segment<2>(3 * i) + Eigen::Vector2d(0.01, -0.02);
  }
  EvaluationOptions options;
  options.time = 12.5;
  options.friction = {FrictionMode::kStickSlip, &anchors, nullptr};
  const NodeLoads loads = evaluate_node_loads(line, state, fluid, options);

  const auto residual = [&](const Eigen::VectorXd& a) {
    Eigen::VectorXd r(3 * n);
    line.evaluate({state.q, state.v, a}, fluid, options, r, nullptr, line.all_dofs_map(), {}, {});
    return r;
  };
  const Eigen::VectorXd at_rest = residual(Eigen::VectorXd::Zero(3 * n));
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, loads.net[i].norm());
  bool some_contact = false, some_drag = false, some_inertia = false;
  for (int i = 0; i < n; ++i) {
    expect_vector_near(loads.net[i], -at_rest.segment<3>(3 * i), 1e-10 * scale, "net", i);
    some_contact |= loads.seabed[i].z() > 0.0 && loads.seabed[i].head<2>().norm() > 0.0;
    some_drag |= loads.drag[i].norm() > 1.0;
    some_inertia |= loads.froude_krylov[i].norm() > 1.0;
  }
  EXPECT_TRUE(some_contact && some_drag && some_inertia) << "the state must exercise every term";
  for (int c = 0; c < 3; ++c) {
    Eigen::VectorXd unit = Eigen::VectorXd::Zero(3 * n);
    for (int i = 0; i < n; ++i) unit[3 * i + c] = 1.0;
    const Eigen::VectorXd mass_times_unit = residual(unit) - at_rest;
    for (int i = 0; i < n; ++i)
      expect_vector_near(loads.mass[i].col(c), mass_times_unit.segment<3>(3 * i), 1e-9 * kMassPerLength * kL0,
                         "lumped mass column", i);
  }
}

// The balance behind GetLineNodeForce in the dynamics: net = sum_j M_ij a_j at a free node,
// M the consistent mass (M a = R(a) - R(0) from the line's own residual). It is exact at the
// start of the dynamics (the initial accelerations solve it); generalised-alpha enforces it at
// the step's alpha level, and its committed positions, velocities and accelerations are each
// second-order accurate (Chung and Hulbert's gamma = 1/2 - alpha_m + alpha_f), so at a
// committed state the balance holds to O(dt^2). A chain in a current whose fairlead surges
// 1 - cos(2 pi t / 10) m, at t = 2 s with dt and dt/2: observed order 2.09 (over dt 0.2 s to
// 0.00625 s the ratios of successive halvings are 3.9, 4.0, 4.3, 3.5, 3.4).
double worst_imbalance(double dt, double t_end) {
  deck::ParseSettings settings;
  settings.use = deck::DeckUse::kCoupled;
  const std::string path = std::string(CABLEDYN_SOURCE_DIR) + "/tests/unit/moordyn_face/decks/chain_in_current.dat";
  model::Model core(model::deck_to_spec(deck::read_deck(path, settings)));
  std::vector<Eigen::Vector3d> positions;
  for (const auto& point : core.spec().points) positions.push_back(point.position);
  core.host_motion().activate(positions);
  core.solve_statics();
  core.start_dynamics();
  const int fairlead = core.point_index(1);
  const double w = 2.0 * std::numbers::pi / 10.0;
  for (int k = 1; k * dt <= t_end + 1e-9; ++k) {
    const double t = k * dt;
    dynamics::EndMotion motion;
    motion.position = positions[fairlead] + Eigen::Vector3d(1.0 - std::cos(w * t), 0.0, 0.0);
    motion.velocity = Eigen::Vector3d(w * std::sin(w * t), 0.0, 0.0);
    motion.acceleration = Eigen::Vector3d(w * w * std::cos(w * t), 0.0, 0.0);
    core.host_motion().set_target(fairlead, motion);
    core.advance(dt);
  }
  const model::LineResult& result = core.lines()[0];
  const dynamics::TensionLineState& state = *result.state;
  const TensionLine& line = *result.line;
  const NodeLoads loads = model::committed_node_loads(core, 0);
  // M a from the line's residual with the same fluid (the steady current) and options.
  std::vector<env::FluidSample> fluid(line.node_count());
  line.sample_fluid(*core.dynamic_fluid(), state.q, core.time(), fluid);
  EvaluationOptions options;
  options.time = core.time();
  const auto residual = [&](const Eigen::VectorXd& a) {
    Eigen::VectorXd r(line.dof_count());
    line.evaluate({state.q, state.v, a}, fluid, options, r, nullptr, line.all_dofs_map(), {}, {});
    return r;
  };
  const Eigen::VectorXd mass_times_a = residual(state.a) - residual(Eigen::VectorXd::Zero(line.dof_count()));
  double worst = 0.0;
  for (int i = 1; i + 1 < line.node_count(); ++i)
    worst = std::max(worst, (loads.net[i] - mass_times_a.segment<3>(3 * i)).norm());
  return worst;
}

TEST(TensionLineNodeLoads, NetForceIsMassTimesAccelerationAtStartAndToSecondOrderInDtAfter) {
  const double node_weight = (80.0 - kRho * 0.25 * std::numbers::pi * 0.12 * 0.12) * kG * 9.0;
  const double at_start = worst_imbalance(0.05, 0.0);
  EXPECT_LT(at_start, 1e-6 * node_weight);
  const double coarse = worst_imbalance(0.05, 2.0), fine = worst_imbalance(0.025, 2.0);
  const double order = std::log2(coarse / fine);
  std::printf("net - M a at interior nodes: t = 0 %.3e N; t = 2 s, dt 0.05 s %.3e N, dt 0.025 s %.3e N; order %.2f "
              "(node weight %.1f N)\n",
              at_start, coarse, fine, order, node_weight);
  EXPECT_LT(coarse, 0.05 * node_weight);
  EXPECT_NEAR(order, 2.0, 0.3);
}

}  // namespace
}  // namespace cabledyn::line
