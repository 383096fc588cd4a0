// Unit and verification: a host's changes to a built EI = 0 line through the model
// (model/line_host_changes.cpp, model/line_failure.cpp; docs/line_control.md "Whole-line
// length", docs/line_failure.md "Host detachment"): the whole-line length law (MoorDyn's
// SetLineUnstretchedLength/Vel), a new EA (SetLineConstantEA) and a host detachment
// (BreakLine), each against a closed form or a conservation statement, and each through a
// checkpoint round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/math/band_matrix.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_checkpoint.hpp"

namespace cabledyn::model {
namespace {

constexpr double kGravity = 9.80665;
constexpr double kRho = 1025.0;
constexpr double kDiameter = 0.1, kMassPerLength = 30.0, kEA = 1.0e8, kClump = 1000.0;

double clump_depth_below_top(double length);

// A 100 m wire hanging from a Fixed point at z = -10 m with a 1 t clump (a Free point, no
// volume, no drag) at its end; no drag or added mass on the line, BA a damping ratio 0.8. The
// clump starts at its closed-form static depth, held there by the statics (spec_of): the core's
// free-point statics has no trust-region step for a line hanging straight down.
std::string hanging_deck(double dt) {
  char clump_z[32];
  std::snprintf(clump_z, sizeof clump_z, "%.12f", -10.0 - clump_depth_below_top(100.0));
  return R"(--------------------- CableDyn Input File ------------------------------------
a clump on a vertical wire
--------------------- LINE TYPES ---------------------------------------
TypeName   Diam     MassDenInAir   EA         BA/-zeta   EI       Cd_n  Cd_t  Ca_n  Ca_t
(-)        (m)      (kg/m)         (N)        (N-s/-)    (N-m^2)  (-)   (-)   (-)   (-)
wire       0.1      30.0           1.0e8      -0.8       0.0      0.0   0.0   0.0   0.0
--------------------- POINTS -------------------------------------------
ID    Type      X        Y         Z         Mass    Vol    CdA    Ca
(-)   (-)       (m)      (m)       (m)       (kg)    (m^3)  (m^2)  (-)
1     Fixed     0.0      0.0       -10.0     0       0      0      0
2     Free      0.0      0.0       )" + std::string(clump_z) + R"(    1000    0      0      0
--------------------- LINES --------------------------------------------
ID    NodeA   NodeB   Outputs
(-)   (-)     (-)     (-)
1     1       2       -
--------------------- SECTIONS -----------------------------------------
LineID   LineType   Length   NumSegs
(-)      (-)        (m)      (-)
1        wire       100.0    20
--------------------- OPTIONS ------------------------------------------
500.0        WtrDpth   - Water depth (m)
1025.0       WtrDnsty  - Water density (kg/m^3)
9.80665      g         - gravity (m/s^2)
)" + std::to_string(dt) +
         R"(     dtM       - time step (s)
100.0        TMax      - duration (s)
--------------------- need this line -----------------------------------
)";
}

// Two 60 m wires from Fixed tops at x = -/+40 m, z = -10 m, meeting at a 500 kg clump.
std::string two_line_deck() {
  return R"(--------------------- CableDyn Input File ------------------------------------
a clump on two wires
--------------------- LINE TYPES ---------------------------------------
TypeName   Diam     MassDenInAir   EA         BA/-zeta   EI       Cd_n  Cd_t  Ca_n  Ca_t
(-)        (m)      (kg/m)         (N)        (N-s/-)    (N-m^2)  (-)   (-)   (-)   (-)
wire       0.1      30.0           1.0e8      -0.8       0.0      1.2   0.2   1.0   0.0
--------------------- POINTS -------------------------------------------
ID    Type      X        Y         Z         Mass    Vol    CdA    Ca
(-)   (-)       (m)      (m)       (m)       (kg)    (m^3)  (m^2)  (-)
1     Fixed     -40.0    0.0       -10.0     0       0      0      0
2     Fixed     40.0     0.0       -10.0     0       0      0      0
3     Free      0.0      0.0       -50.0     500     0      0.5    0
--------------------- LINES --------------------------------------------
ID    NodeA   NodeB   Outputs
(-)   (-)     (-)     (-)
1     1       3       -
2     2       3       -
--------------------- SECTIONS -----------------------------------------
LineID   LineType   Length   NumSegs
(-)      (-)        (m)      (-)
1        wire       60.0     12
2        wire       60.0     12
--------------------- OPTIONS ------------------------------------------
500.0        WtrDpth   - Water depth (m)
0.02         dtM       - time step (s)
100.0        TMax      - duration (s)
--------------------- need this line -----------------------------------
)";
}

ModelSpec spec_of(const std::string& text) { return deck_to_spec(deck::parse_deck(text, "host_changes.dat")); }
ModelSpec hanging_spec(double dt) {
  ModelSpec spec = spec_of(hanging_deck(dt));
  spec.points_at_deck_position = true;  // the clump at its deck (closed-form) depth, at rest
  return spec;
}

void start(Model& model) {
  model.solve_statics();
  model.start_dynamics();
}

// Submerged weight per metre of the wire (N/m).
double wire_weight() {
  return (kMassPerLength - kRho * 0.25 * std::numbers::pi * kDiameter * kDiameter) * kGravity;
}

// The static hanging line of length L with the clump: top tension W_c + w L; the clump hangs
// L + (W_c L + w L^2 / 2) / EA below the top (linear strain, every element in tension).
double top_tension(double length) { return kClump * kGravity + wire_weight() * length; }
double clump_depth_below_top(double length) {
  return length + (kClump * kGravity * length + 0.5 * wire_weight() * length * length) / kEA;
}

double total_mass_from_elements(const line::TensionLine& line) {
  double mass = 0.0;
  for (const auto& element : line.elements()) mass += element.params.mass_per_length * element.params.unstretched_length;
  return mass;
}

// The x-x entries of the assembled consistent mass summed: the total mass it moves in x.
double total_mass_from_matrix(const line::TensionLine& line, const Eigen::VectorXd& q) {
  const std::vector<int> all = line.all_dofs_map();
  math::BandMatrix mass(line.dof_count(), line.bandwidth(all), line.bandwidth(all));
  line.assemble_mass(q, {}, false, mass, all);
  double sum = 0.0;
  for (int i = 0; i < line.dof_count(); i += 3)
    for (int j = std::max(0, i - 3); j <= std::min(line.dof_count() - 1, i + 3); j += 3) sum += mass.get(i, j);
  return sum;
}

TEST(LineLengthLaw, AConstantRateGivesLinearLengthAndTheMassFollowsIt) {
  const double dt = 0.02, rate = 0.05;
  Model model(hanging_spec(dt));
  start(model);
  const double l0 = model.lines()[0].line->unstretched_length();
  ASSERT_DOUBLE_EQ(l0, 100.0);
  model.set_line_length_law(0, l0, rate);
  for (int n = 1; n <= 200; ++n) {
    model.advance(dt);
    const line::TensionLine& line = *model.lines()[0].line;
    const double expected = l0 + rate * model.time();
    ASSERT_NEAR(line.unstretched_length(), expected, 1e-12 * expected) << "step " << n;
    // Mass per unstretched metre stays: the line's mass is rho_A L(t), element by element and
    // in the assembled consistent mass.
    EXPECT_NEAR(total_mass_from_elements(line), kMassPerLength * expected, 1e-12 * kMassPerLength * expected);
    if (n % 50 == 0) {
      EXPECT_NEAR(total_mass_from_matrix(line, model.lines()[0].state->q), kMassPerLength * expected,
                  1e-11 * kMassPerLength * expected);
    }
    // Every element is scaled alike: the arc lengths end at L(t).
    EXPECT_NEAR(line.node_arc_length().back(), expected, 1e-12 * expected);
  }
  EXPECT_NEAR(model.time(), 4.0, 1e-12);
}

TEST(LineLengthLaw, APaidOutLineSettlesOnTheClosedFormOfTheLongerLine) {
  const double dt = 0.02, rate = 0.05, pay_time = 60.0, hold_time = 30.0;
  Model model(hanging_spec(dt));
  start(model);
  // The statics first: the 100 m line against its own closed form.
  EXPECT_NEAR(model.points()[0].force.norm(), top_tension(100.0), 1e-6 * top_tension(100.0));
  EXPECT_NEAR(-10.0 - model.points()[1].motion.position.z(), clump_depth_below_top(100.0), 1e-6);
  model.set_line_length_law(0, 100.0, rate);
  const int pay_steps = static_cast<int>(std::lround(pay_time / dt));
  for (int n = 0; n < pay_steps; ++n) model.advance(dt);
  const double length = model.lines()[0].line->unstretched_length();
  EXPECT_NEAR(length, 103.0, 1e-9);
  model.set_line_length_law(0, length, 0.0);  // hold
  const int hold_steps = static_cast<int>(std::lround(hold_time / dt));
  for (int n = 0; n < hold_steps; ++n) model.advance(dt);
  // The clump's axial mode (about 0.3 s) decays with a damping ratio of about 0.025: after 30 s
  // the pay-out's transient (a few kN) is below 1e-3 N, far under these bounds.
  const double tension = model.points()[0].force.norm();
  std::printf("paid out to %.9g m: top tension %.9g N (closed form %.9g N), clump %.6e m off its closed form\n",
              length, tension, top_tension(103.0),
              -10.0 - model.points()[1].motion.position.z() - clump_depth_below_top(103.0));
  EXPECT_NEAR(tension, top_tension(103.0), 1e-5 * top_tension(103.0)) << tension;
  EXPECT_NEAR(-10.0 - model.points()[1].motion.position.z(), clump_depth_below_top(103.0), 1e-6);
  // The longer line pulls harder: the change is the weight of the 3 m paid out.
  EXPECT_NEAR(tension - top_tension(100.0), 3.0 * wire_weight(), 1e-4 * 3.0 * wire_weight());
}

// The top tension history, every 0.02 s over 4 s, under a 0.05 m/s pay-out from rest.
std::vector<double> tension_history(double dt) {
  Model model(hanging_spec(dt));
  start(model);
  model.set_line_length_law(0, 100.0, 0.05);
  const int steps = static_cast<int>(std::lround(4.0 / dt)), every = static_cast<int>(std::lround(0.02 / dt));
  std::vector<double> history;
  for (int n = 1; n <= steps; ++n) {
    model.advance(dt);
    if (n % every == 0) history.push_back(model.points()[0].force.norm());
  }
  return history;
}

TEST(LineLengthLaw, APayOutTensionHistoryConvergesAtSecondOrderInDt) {
  // The RMS difference of the history from a dt = 0.00125 s run: a single instant of this
  // lightly damped axial oscillation gives no clean order (its error changes sign with dt).
  const std::vector<double> reference = tension_history(0.00125);
  std::vector<double> errors;
  for (const double dt : {0.02, 0.01, 0.005}) {
    const std::vector<double> history = tension_history(dt);
    ASSERT_EQ(history.size(), reference.size());
    double sum = 0.0;
    for (std::size_t k = 0; k < history.size(); ++k) sum += (history[k] - reference[k]) * (history[k] - reference[k]);
    errors.push_back(std::sqrt(sum / static_cast<double>(history.size())));
  }
  for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
    const double order = std::log2(errors[k] / errors[k + 1]);
    EXPECT_NEAR(order, 2.0, 0.3) << "errors " << errors[k] << " -> " << errors[k + 1];
  }
  std::printf("pay-out top tension RMS errors: %.3e %.3e %.3e N\n", errors[0], errors[1], errors[2]);
}

TEST(LineLengthLaw, ASetLengthActsAtOnceAndARestoredRunContinuesBitIdentically) {
  const double dt = 0.02;
  Model model(hanging_spec(dt));
  start(model);
  const std::vector<std::uint8_t> before = save_state(model);
  model.set_line_length_law(0, 100.5, -0.02);  // a step of +0.5 m now, then reeling in
  EXPECT_EQ(model.lines()[0].line->unstretched_length(), 100.5);  // at once, as MoorDyn
  EXPECT_GT(model.points()[0].force.norm(), 0.0);
  for (int n = 0; n < 40; ++n) model.advance(dt);
  const std::vector<std::uint8_t> record = save_state(model);
  const double saved_length = model.lines()[0].line->unstretched_length();
  for (int n = 0; n < 40; ++n) model.advance(dt);

  Model fresh(hanging_spec(dt));
  start(fresh);
  restore_state(fresh, record);
  EXPECT_EQ(fresh.lines()[0].line->unstretched_length(), saved_length);
  EXPECT_TRUE(fresh.line_control().length_law(0).active);
  EXPECT_EQ(fresh.line_control().length_law(0).rate, -0.02);
  for (int n = 0; n < 40; ++n) fresh.advance(dt);
  const auto& a = model.lines()[0].state->q;
  const auto& b = fresh.lines()[0].state->q;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())), 0);
  EXPECT_EQ(model.points()[0].force, fresh.points()[0].force);
  EXPECT_EQ(model.lines()[0].line->unstretched_length(), fresh.lines()[0].line->unstretched_length());

  // Back to the state before any command: the meshed lengths and no law.
  restore_state(model, before);
  EXPECT_EQ(model.lines()[0].line->unstretched_length(), 100.0);
  EXPECT_FALSE(model.line_control().length_law(0).active);
  EXPECT_EQ(model.lines()[0].line->elements()[3].params.unstretched_length, 5.0);
}

TEST(LineLengthLaw, BadCommandsAreRefusedByName) {
  Model model(hanging_spec(0.02));
  start(model);
  const auto message = [&](double length, double rate) {
    try {
      model.set_line_length_law(0, length, rate);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_NE(message(0.0, 0.0).find("line 1"), std::string::npos);
  EXPECT_NE(message(-1.0, 0.0).find("must be positive"), std::string::npos);
  EXPECT_NE(message(std::nan(""), 0.0).find("line 1"), std::string::npos);
  EXPECT_NE(message(100.0, INFINITY).find("rate"), std::string::npos);
  EXPECT_EQ(model.lines()[0].line->unstretched_length(), 100.0);  // nothing changed
  // A reel-in that would reach zero length is refused before the step, naming the line.
  model.set_line_length_law(0, 0.01, -1.0);
  try {
    model.advance(0.02);
    ADD_FAILURE() << "a non-positive length stepped";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("line 1"), std::string::npos) << error.what();
  }
}

// A vertical wire held taut between two Fixed points 100.5 m apart, 100 m long.
std::string taut_deck() {
  std::string text = hanging_deck(0.01);
  const std::size_t row = text.find("2     Free");
  text.replace(row, text.find('\n', row) - row, "2     Fixed     0.0      0.0       -110.5    0       0      0      0");
  return text;
}

TEST(LineConstantEA, ANewEAScalesTheElasticTensionAndSettlesOnTheTautClosedForm) {
  Model model(spec_of(taut_deck()));
  start(model);
  const double span = 100.5, length = 100.0, w = wire_weight();
  // The static taut line: top force EA (D - L)/L + w L/2, bottom EA (D - L)/L - w L/2.
  const double static_top = kEA * (span - length) / length + 0.5 * w * length;
  EXPECT_NEAR(model.points()[0].force.norm(), static_top, 1e-6 * static_top);
  const std::vector<double> before = model.lines()[0].element_tension;
  model.set_line_axial_stiffness(0, 2.0 * kEA);
  // At rest, every element's tension is EA eps: it doubles exactly at the same strain.
  for (std::size_t e = 0; e < before.size(); ++e)
    EXPECT_NEAR(model.lines()[0].element_tension[e], 2.0 * before[e], 1e-12 * before[e]);
  for (int n = 0; n < 2000; ++n) model.advance(0.01);
  const double expected_top = 2.0 * kEA * (span - length) / length + 0.5 * w * length;
  const double expected_bottom = 2.0 * kEA * (span - length) / length - 0.5 * w * length;
  EXPECT_NEAR(model.points()[0].force.norm(), expected_top, 1e-6 * expected_top);
  std::printf("EA doubled: top %.9g N (closed form %.9g N), bottom %.9g N (%.9g N)\n", model.points()[0].force.norm(),
              expected_top, model.points()[1].force.norm(), expected_bottom);
  EXPECT_NEAR(model.points()[1].force.norm(), expected_bottom, 1e-6 * expected_bottom);

  // Checkpoint: the host EA travels in the record (format 5) and a fresh model continues the same.
  const std::vector<std::uint8_t> record = save_state(model);
  for (int n = 0; n < 20; ++n) model.advance(0.01);
  Model fresh(spec_of(taut_deck()));
  start(fresh);
  restore_state(fresh, record);
  EXPECT_EQ(fresh.lines()[0].line->host_axial_stiffness(), 2.0 * kEA);
  for (int n = 0; n < 20; ++n) fresh.advance(0.01);
  EXPECT_EQ(model.points()[0].force, fresh.points()[0].force);
  EXPECT_THROW(model.set_line_axial_stiffness(0, -1.0), InputError);
  EXPECT_THROW(model.set_line_axial_stiffness(0, INFINITY), InputError);
}

// The end (0: End A, 1: End B) of a line whose node sits at position.
int end_at(const LineResult& line, const Eigen::Vector3d& position) {
  return (line.state->q.head<3>() - position).norm() < 1e-9 ? 0 : 1;
}

TEST(HostDetachment, TheClumpKeepsTheOtherLineAndTheFreedEndFalls) {
  Model model(spec_of(two_line_deck()));
  start(model);
  for (int n = 0; n < 10; ++n) model.advance(0.02);
  const std::size_t clump = 2;
  const int freed_end = end_at(model.lines()[1], model.points()[clump].motion.position);
  const int kept_end = end_at(model.lines()[0], model.points()[clump].motion.position);
  const double freed_tension_before = model.lines()[1].end_force.segment<3>(3 * freed_end).norm();
  ASSERT_GT(freed_tension_before, 1.0e3);
  // Errors first: nothing changes.
  EXPECT_THROW(model.detach_line_end(1, 2), InputError);  // line 2 is not on point 1
  try {
    model.detach_line_end(1, 2);
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("not attached to point 1"), std::string::npos) << error.what();
  }
  EXPECT_THROW(model.detach_line_end(9, 1), InputError);
  EXPECT_THROW(model.detach_line_end(3, 7), InputError);
  EXPECT_EQ(model.points().size(), 3u);

  const int id = model.detach_line_end(3, 2);
  EXPECT_EQ(id, 4);
  ASSERT_EQ(model.points().size(), 4u);
  EXPECT_EQ(model.points()[3].id, 4);
  EXPECT_THROW(model.detach_line_end(3, 2), InputError);  // no longer attached there
  // From now on the clump carries line 1 alone.
  model.advance(0.02);
  EXPECT_EQ(model.points()[clump].force, model.lines()[0].end_force.segment<3>(3 * kept_end));
  const std::vector<std::uint8_t> record = save_state(model);
  for (int n = 0; n < 250; ++n) model.advance(0.02);
  // The freed end is held by a massless point: it carries no weight, only its end node's
  // inertia, far below the weight of that node's half element (w L0 / 2).
  const double freed_tension = model.lines()[1].end_force.segment<3>(3 * freed_end).norm();
  const double half_element_weight = 0.5 * wire_weight() * 5.0;
  EXPECT_LT(freed_tension, 0.1 * half_element_weight) << freed_tension;
  std::printf("freed end force %.4g N (at the detachment %.6g N)\n", freed_tension, freed_tension_before);
  EXPECT_EQ(model.points()[clump].force, model.lines()[0].end_force.segment<3>(3 * kept_end));
  // The freed end has fallen and swung away from the clump.
  EXPECT_GT((model.points()[3].motion.position - model.points()[clump].motion.position).norm(), 1.0);

  // A fresh model replays the detachment from the record and continues bit-identically.
  Model fresh(spec_of(two_line_deck()));
  start(fresh);
  restore_state(fresh, record);
  ASSERT_EQ(fresh.points().size(), 4u);
  for (int n = 0; n < 250; ++n) fresh.advance(0.02);
  for (int k = 0; k < 2; ++k) {
    const auto& a = model.lines()[k].state->q;
    const auto& b = fresh.lines()[k].state->q;
    EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())), 0);
  }
  EXPECT_EQ(model.points()[3].motion.position, fresh.points()[3].motion.position);

  // And a record from before the detachment undoes it.
  Model undone(spec_of(two_line_deck()));
  start(undone);
  const std::vector<std::uint8_t> intact = save_state(undone);
  restore_state(fresh, intact);
  EXPECT_EQ(fresh.points().size(), 3u);
  EXPECT_TRUE(fresh.host_detachments().empty());
  for (int n = 0; n < 5; ++n) {
    fresh.advance(0.02);
    undone.advance(0.02);
  }
  EXPECT_EQ(fresh.points()[clump].force, undone.points()[clump].force);
}

}  // namespace
}  // namespace cabledyn::model
