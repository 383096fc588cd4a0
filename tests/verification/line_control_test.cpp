// Verification of active line control (spec "Attached objects and line ends", "Active line
// control"; docs/line_control.md): the End-A element of an EI = 0 line commanded to a new
// unstretched length L0 = L0_base + Delta L with its rate.
//
// - Paying a suspended chain out slowly from L to L + dL ends at the static tension of the
//   closed-form extensible catenary (math::solve_catenary) of the new length, within the
//   discretisation error of the unchanged mesh, which is measured first: the static FE solve of
//   that mesh at the new length against the same closed form.
// - A fast pay-out converges at second order in dt (the command enters at the alpha level).
// - The line's mass after the change is rho_A (L + dL) to round-off, in the element data and
//   in the assembled consistent mass matrix.
// - A top element reeled in at a constant rate lifts a clump weight hung from the line at that
//   rate (the clump's and the line's momentum: every node moves up at the rate), while the top
//   tension is the weight hanging below it (the rate is constant, nothing accelerates).
// - A command that makes the element length non-positive is rejected by name and nothing
//   commits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/catenary.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/line_fixtures.hpp"

namespace cabledyn {
namespace {

constexpr double kDiameter = 0.1, kMass = 150.0, kEa = 8e8;
constexpr double kLength = 100.0, kPayOut = 5.0;
constexpr int kSegments = 20;

line::TensionLineType chain() {
  line::TensionLineType type = test::line_type(kDiameter, kMass, kEa, -0.5);
  type.cd_normal = 1.2;
  type.cd_tangential = 0.4;
  type.ca_normal = 1.0;
  return type;
}

// A chain hanging between two held points, no seabed: End A (point 1) at (80, 0, -10), End B
// (point 2) at (0, 0, -60).
model::ModelSpec suspended_chain(const std::vector<line::LineSection>& sections) {
  model::ModelSpec spec;
  spec.environment.water_depth.reset();
  model::PointSpec a, b;
  a.id = 1;
  a.kind = model::PointKind::kFixed;
  a.position = {80.0, 0.0, -10.0};
  b.id = 2;
  b.kind = model::PointKind::kFixed;
  b.position = {0.0, 0.0, -60.0};
  spec.points = {a, b};
  model::LineSpec line;
  line.id = 1;
  line.end_a_point = 1;
  line.end_b_point = 2;
  line.sections = sections;
  spec.lines = {line};
  spec.clock.dt = 0.1;
  spec.clock.t_max = 100.0;
  return spec;
}

// Smoothstep pay-out over [0, ramp]: Delta L and its exact rate, sampled every dt.
std::vector<model::ControlSample> pay_out_samples(double delta, double ramp, double t_max, double dt) {
  std::vector<model::ControlSample> rows;
  const long steps = std::lround(t_max / dt);
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double s = std::min(t / ramp, 1.0);
    const double value = delta * s * s * (3.0 - 2.0 * s);
    const double rate = t < ramp ? delta * 6.0 * s * (1.0 - s) / ramp : 0.0;
    rows.push_back({t, 1, value, rate, static_cast<int>(k) + 1});
  }
  return rows;
}

void run(model::Model& model, double t_end, double dt) {
  model.solve_statics();
  model.start_dynamics();
  while (model.time() < t_end - 0.5 * dt) model.advance(dt);
}

double closed_form_fairlead_tension(const line::TensionLine& line, double length) {
  math::CatenaryProblem problem;
  problem.segments = {{length, kEa, line.elements().back().submerged_weight}};
  problem.horizontal_span = 80.0;
  problem.vertical_rise = 50.0;
  return math::solve_catenary(problem).fairlead_tension;
}

TEST(LineControl, PayingOutEndsAtTheCatenaryTensionOfTheNewLength) {
  // The mesh the pay-out ends on: the End-A element 5 m + dL, the other 19 elements 5 m.
  const double h = kLength / kSegments;
  model::Model reference(suspended_chain({{chain(), h + kPayOut, 1}, {chain(), kLength - h, kSegments - 1}}));
  reference.solve_statics();
  const double t_fe = reference.lines()[0].end_force.head<3>().norm();
  const double t_exact = closed_form_fairlead_tension(*reference.lines()[0].line, kLength + kPayOut);
  const double mesh_error = std::abs(t_fe - t_exact) / t_exact;

  model::ModelSpec spec = suspended_chain({{chain(), kLength, kSegments}});
  spec.controls = {{1, {1}, 0}};
  spec.control_samples = pay_out_samples(kPayOut, 60.0, 100.0, 0.1);
  model::Model model(std::move(spec));
  model.solve_statics();
  const double t_start = model.lines()[0].end_force.head<3>().norm();
  const double t_start_exact = closed_form_fairlead_tension(*model.lines()[0].line, kLength);
  model.start_dynamics();
  while (model.time() < 100.0 - 0.05) model.advance(0.1);
  const double t_end = model.lines()[0].end_force.head<3>().norm();
  const double error = std::abs(t_end - t_exact) / t_exact;
  const double settle = std::abs(t_end - t_fe) / t_fe;
  std::printf("fairlead tension: L = %.0f m %.6e N (closed form %.6e); L + dL: paid out %.8e N, static FE "
              "%.8e N, closed form %.8e N; FE mesh error %.3e, paid-out error %.3e, paid-out vs static FE %.3e\n",
              kLength, t_start, t_start_exact, t_end, t_fe, t_exact, mesh_error, error, settle);
  // The pay-out changes the tension by tens of percent; the closed form predicts it to within
  // the mesh's own static error plus a settling remainder well below it.
  EXPECT_GT(std::abs(t_end - t_start) / t_start, 0.1);
  EXPECT_LT(settle, 1e-4);
  EXPECT_LT(error, mesh_error + 1e-4);
}

TEST(LineControl, AFastPayOutConvergesAtSecondOrderInTheTimeStep) {
  // 2 m paid out in 4 s (a C2 quintic ramp): the height of the mid node at 6 s, mid-transient,
  // for dt = 0.1, 0.05, 0.025 s against dt = 0.003125 s. The command enters at the step's alpha
  // level, as the end motion does, so generalised-alpha keeps its second order. (The fairlead
  // tension of this stiff chain carries unresolved axial vibration at these steps and shows no
  // clean order, with the command or with the same ramp given as fairlead motion alike.)
  const auto mid_height_at = [](double dt) {
    model::ModelSpec spec = suspended_chain({{chain(), kLength, kSegments}});
    spec.controls = {{1, {1}, 0}};
    spec.newton.relative_tolerance = 1e-12;
    const double ramp = 4.0, delta = 2.0, fine = 0.003125;
    for (long k = 0; k <= std::lround(8.0 / fine); ++k) {
      const double t = static_cast<double>(k) * fine, s = std::min(t / ramp, 1.0);
      const double value = delta * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
      const double rate = delta * 30.0 * s * s * (1.0 - s) * (1.0 - s) / ramp;
      spec.control_samples.push_back({t, 1, value, rate, static_cast<int>(k) + 1});
    }
    model::Model model(std::move(spec));
    model.solve_statics();
    model.start_dynamics();
    for (long k = 0; k < std::lround(6.0 / dt); ++k) model.advance(dt);
    return model.lines()[0].state->q[3 * (kSegments / 2) + 2];
  };
  const double reference = mid_height_at(0.003125);
  const double e1 = std::abs(mid_height_at(0.1) - reference), e2 = std::abs(mid_height_at(0.05) - reference),
               e3 = std::abs(mid_height_at(0.025) - reference);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  std::printf("fast pay-out, mid-node height at 6 s: %.10f m (dt 0.003125); errors %.3e %.3e %.3e m at dt 0.1 "
              "0.05 0.025; observed order %.2f %.2f\n", reference, e1, e2, e3, p1, p2);
  EXPECT_GT(e3, 0.0);
  EXPECT_NEAR(p1, 2.0, 0.3);
  EXPECT_NEAR(p2, 2.0, 0.3);
}

TEST(LineControl, LineMassAfterThePayOutIsRhoATimesTheNewLength) {
  model::ModelSpec spec = suspended_chain({{chain(), kLength, kSegments}});
  spec.controls = {{1, {1}, 0}};
  spec.control_samples = pay_out_samples(kPayOut, 2.0, 3.0, 0.1);
  model::Model model(std::move(spec));
  run(model, 3.0, 0.1);
  const line::TensionLine& line = *model.lines()[0].line;
  double element_mass = 0.0;
  for (const auto& element : line.elements()) element_mass += element.params.mass_per_length * element.params.unstretched_length;
  const std::vector<int> all = line.all_dofs_map();
  math::BandMatrix mass(line.dof_count(), line.bandwidth(all), line.bandwidth(all));
  line.assemble_mass(model.lines()[0].state->q, {}, false, mass, all);
  double matrix_mass = 0.0;  // 1^T M_x 1: the x block carries the whole mass once
  for (int i = 0; i < line.node_count(); ++i)
    for (int j = 0; j < line.node_count(); ++j)
      if (mass.in_band(3 * i, 3 * j)) matrix_mass += mass.get(3 * i, 3 * j);
  const double expected = kMass * (kLength + kPayOut);
  EXPECT_NEAR(line.unstretched_length(), kLength + kPayOut, 1e-12 * kLength);
  EXPECT_NEAR(line.node_arc_length().back(), kLength + kPayOut, 1e-12 * kLength);
  EXPECT_NEAR(element_mass, expected, 1e-12 * expected);
  EXPECT_NEAR(matrix_mass, expected, 1e-12 * expected);
  EXPECT_DOUBLE_EQ(line.elements().front().params.unstretched_length, kLength / kSegments + kPayOut);
  // BA keeps the resolution of the meshed length (zeta L0_base sqrt(EA rho_A)).
  EXPECT_DOUBLE_EQ(line.elements().front().params.axial_damping, line.elements().back().params.axial_damping);
}

TEST(LineControl, ReelingInLiftsAHangingClumpAtTheReelRate) {
  // In vacuum: a 50 m vertical line from a fixed top (End A) to a 2 t clump (a Free point).
  model::ModelSpec spec;
  spec.environment.water_depth.reset();
  spec.environment.water_density = 0.0;
  model::PointSpec top, clump;
  top.id = 1;
  top.kind = model::PointKind::kFixed;
  top.position = {0.0, 0.0, 0.0};
  clump.id = 2;
  clump.kind = model::PointKind::kFree;
  // At its static position (the line's stretch (M g L + w L^2 / 2) / EA below 50 m), held
  // there for the line statics (bodyIC deck): the vertical start is the balance.
  const double g0 = spec.environment.gravity;
  clump.position = {0.0, 0.0, -50.0 - (2000.0 * g0 * 50.0 + kMass * g0 * 50.0 * 50.0 / 2.0) / kEa};
  clump.params.mass = 2000.0;
  spec.points_at_deck_position = true;
  spec.points = {top, clump};
  model::LineSpec line;
  line.id = 1;
  line.end_a_point = 1;
  line.end_b_point = 2;
  line.sections = {{test::line_type(kDiameter, kMass, kEa, -1.0), 50.0, 10}};
  spec.lines = {line};
  // Reel in: the rate ramps (smoothstep) to -0.1 m/s over 5 s, then holds.
  const double rate = -0.1, ramp = 5.0, dt = 0.05, t_max = 25.0;
  for (long k = 0; k <= std::lround(t_max / dt); ++k) {
    const double t = static_cast<double>(k) * dt;
    const double s = std::min(t / ramp, 1.0);
    // Delta L = rate (ramp (s^3 - s^4 / 2)) for t < ramp, then rate (t - ramp / 2).
    const double value = t < ramp ? rate * ramp * (s * s * s - 0.5 * s * s * s * s) : rate * (t - 0.5 * ramp);
    const double r = t < ramp ? rate * s * s * (3.0 - 2.0 * s) : rate;
    spec.control_samples.push_back({t, 1, value, r, static_cast<int>(k) + 1});
  }
  spec.controls = {{1, {1}, 0}};
  model::Model model(std::move(spec));
  run(model, t_max, dt);
  const double g = model.spec().environment.gravity;
  const line::TensionLine& l = *model.lines()[0].line;
  const double clump_velocity = model.points()[1].motion.velocity.z();
  const double top_tension = model.lines()[0].end_force.head<3>().norm();
  const double hanging_weight = (kMass * l.unstretched_length() + 2000.0) * g;
  double momentum = 2000.0 * clump_velocity;  // vertical momentum of the clump and the line
  const auto& state = *model.lines()[0].state;
  for (int e = 0; e < l.element_count(); ++e)
    momentum += (line::tension_element_mass(l.elements()[e].params) * state.v.segment<6>(3 * e))[2] +
                (line::tension_element_mass(l.elements()[e].params) * state.v.segment<6>(3 * e))[5];
  const double moving_mass = 2000.0 + kMass * (l.unstretched_length() - 0.5 * l.elements().front().params.unstretched_length);
  std::printf("reel-in at %.3f m/s: clump velocity %.6f m/s, top tension %.6e N vs hanging weight %.6e N "
              "(%.2e), momentum %.6e vs %.6e kg m/s\n",
              -rate, clump_velocity, top_tension, hanging_weight, std::abs(top_tension - hanging_weight) / hanging_weight,
              momentum, -rate * moving_mass);
  // The clump rises at the reel rate up to the line's strain (about 1e-4); the top tension
  // differs from the hanging weight by less than the momentum flux rho_A u^2 / (rho_A L g) scale.
  EXPECT_NEAR(clump_velocity, -rate, 1e-3 * -rate);
  EXPECT_NEAR(momentum, -rate * moving_mass, 1e-3 * -rate * moving_mass);
  EXPECT_NEAR(top_tension, hanging_weight, 1e-4 * hanging_weight);
}

TEST(LineControl, ANonPositiveElementLengthIsRejectedByNameAndNothingCommits) {
  // A host command: line 1's End-A element is 5 m; Delta L = -5 m would make it 0.
  model::ModelSpec spec = suspended_chain({{chain(), kLength, kSegments}});
  spec.controls = {{1, {1}, 7}};
  model::Model model(std::move(spec));
  run(model, 0.2, 0.1);
  const double t = model.time();
  const Eigen::VectorXd q = model.lines()[0].state->q;
  const double delta[1] = {-5.0}, rate[1] = {0.0};
  try {
    model.line_control().set_targets(delta, rate, t);
    FAIL() << "a non-positive element length was accepted";
  } catch (const InputError& error) {
    const std::string text = error.what();
    for (const char* part : {"line 1", "CONTROL channel 1", "-5", "non-positive", "t = 0.2"})
      EXPECT_NE(text.find(part), std::string::npos) << part << " missing from: " << text;
  }
  EXPECT_EQ(model.line_control().target(1).delta_length, 0.0);
  EXPECT_EQ(model.time(), t);
  EXPECT_EQ(model.lines()[0].state->q, q);
  EXPECT_DOUBLE_EQ(model.lines()[0].line->elements().front().params.unstretched_length, kLength / kSegments);
  model.advance(0.1);  // the model still steps with the last valid command
  EXPECT_DOUBLE_EQ(model.time(), t + 0.1);

  // A controlFile row doing the same is refused when the model is built, naming the row.
  model::ModelSpec from_file = suspended_chain({{chain(), kLength, kSegments}});
  from_file.controls = {{1, {1}, 7}};
  from_file.control_samples = {{0.0, 1, 0.0, 0.0, 3}, {1.0, 1, -5.5, 0.0, 4}};
  from_file.control_file = "controlFile pay.txt";
  try {
    model::Model refused(std::move(from_file));
    FAIL() << "a controlFile row with a non-positive element length was accepted";
  } catch (const InputError& error) {
    const std::string text = error.what();
    for (const char* part : {"line 1", "channel 1", "-5.5", "controlFile pay.txt line 4"})
      EXPECT_NE(text.find(part), std::string::npos) << part << " missing from: " << text;
  }

  // The line itself refuses and stays as it was.
  line::TensionLine line = test::single_section_line(chain(), kLength, kSegments, env::Environment{});
  EXPECT_THROW(line.set_end_a_element(0.0, 0.0), InputError);
  EXPECT_THROW(line.set_end_a_element(std::nan(""), 0.0), InputError);
  EXPECT_DOUBLE_EQ(line.unstretched_length(), kLength);
  EXPECT_FALSE(line.end_a_element().controlled);
}

}  // namespace
}  // namespace cabledyn
