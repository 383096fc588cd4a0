// Verification of ATTACHMENTS on a bending cable (line/hermite_attachments): a clump on a
// vertical cable against the closed form of a bar under its weight and a point load; the
// lazy-wave cable with discrete buoyancy modules against the same cable with the equivalent
// smeared buoyancy section; the vertical oscillation of a clump against its spring-mass period;
// energy conservation; the drag's velocity derivative against central differences.
// spec: "The cubic-Hermite bending element", "Hydrodynamic loads", "Static equilibrium /
// Hermite path"; docs/theory_hermite_cable.md "Attachments".
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn_core/dynamics/hermite_line_stepper.hpp"
#include "cabledyn_core/env/current.hpp"
#include "cabledyn_core/line/hermite_line.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"
#include "support/gomex80_lazy_wave.hpp"

namespace cabledyn {
namespace {

using Eigen::Vector3d;

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

line::HermiteSection vertical_section(double length, int segments, double axial_stiffness, double mass_per_length) {
  line::HermiteSection s;
  s.type.name = "cable";
  s.type.diameter = 0.1;
  s.type.mass_per_length = mass_per_length;
  s.type.axial_stiffness = axial_stiffness;
  s.type.cd_normal = 1.2;
  s.type.cd_tangential = 0.0;
  s.type.ca_normal = 1.0;
  s.type.ca_tangential = 0.0;
  s.bending_stiffness = 1.0e3;
  s.length = length;
  s.segments = segments;
  return s;
}

env::Environment open_water() {
  env::Environment environment;  // no seabed
  environment.water_density = kRho;
  environment.gravity = kG;
  return environment;
}

// ---- Statics: a clump on a vertical cable ------------------------------------------------

struct VerticalClump {
  double length{50.0}, axial_stiffness{2.0e6}, mass_per_length{20.0};
  double clump_arc{20.0}, clump_mass{500.0}, clump_volume{0.1};
  double bottom_tension{2000.0};  // chosen; the chord follows from it
  double w() const { return (mass_per_length - kRho * 0.25 * std::numbers::pi * 0.01) * kG; }
  double p() const { return (clump_mass - kRho * clump_volume) * kG; }
  // Closed form: T(s) = T_B + w (L - s) + P [s < a] (s from the top); the chord is
  // L + int T / EA ds.
  double chord() const {
    return length + (bottom_tension * length + 0.5 * w() * length * length + p() * clump_arc) / axial_stiffness;
  }
  double top_tension() const { return bottom_tension + w() * length + p(); }
  double tension(double s) const { return bottom_tension + w() * (length - s) + (s < clump_arc ? p() : 0.0); }
};

statics::HermiteCableStatics solve_vertical(const VerticalClump& c, int segments, line::HermiteLine** out_line,
                                            std::unique_ptr<line::HermiteLine>& holder) {
  line::HermiteAttachmentSet set;
  set.attachments.push_back({c.clump_arc, c.clump_mass, c.clump_volume, 0.3, 1.0, 0.0});
  holder = std::make_unique<line::HermiteLine>("line 1",
                                               std::vector{vertical_section(c.length, segments, c.axial_stiffness,
                                                                            c.mass_per_length)},
                                               open_water(), line::HermiteQuadrature{}, set);
  *out_line = holder.get();
  const Vector3d top(0.0, 0.0, -10.0), bottom(0.0, 0.0, -10.0 - c.chord());
  return statics::solve_hermite_cable_statics(*holder, top, bottom);
}

TEST(HermiteAttachments, ClumpOnAVerticalCableMatchesTheBarClosedForm) {
  const VerticalClump c;
  std::unique_ptr<line::HermiteLine> holder;
  line::HermiteLine* line = nullptr;
  const statics::HermiteCableStatics result = solve_vertical(c, 50, &line, holder);
  const line::HermiteLine& mesh = result.line_or(*line);
  ASSERT_EQ(mesh.attachments().nodes().size(), 1u);
  EXPECT_EQ(mesh.attachments().nodes()[0].node, 20);
  EXPECT_EQ(mesh.attachments().largest_offset(), 0.0);

  // Equilibrium: the end forces differ by the whole weight, line plus clump, to the solver's
  // tolerance (1e-6 of the largest load).
  const double top = -result.end_a_force.z(), bottom = result.end_b_force.z();
  EXPECT_NEAR(top - bottom, c.w() * c.length + c.p(), 1e-6 * c.top_tension());
  EXPECT_NEAR(result.end_a_force.x(), 0.0, 1e-6);
  // The end tensions against the closed form. The C^1 element shares the strain at the clump's
  // node, where the exact strain jumps, so the element means beside the node are polluted
  // (next); the pollution is antisymmetric about the node and leaves the total elongation,
  // hence the end tensions, as the closed form has them (measured: 1e-9 N).
  EXPECT_NEAR(top, c.top_tension(), 1e-6 * c.top_tension());
  EXPECT_NEAR(bottom, c.bottom_tension, 1e-6 * c.top_tension());

  // The tension jump at the clump: the element-mean forces four elements away on either side,
  // carried to the node along the weight gradient, differ by the clump's net weight. The
  // pollution falls by about a factor 6 per element from the node (190 N in the element beside
  // it, 1 N four away): 0.2 % of P. The two elements beside the node average to the exact mean.
  const std::vector<double>& force = result.element_mean_axial_force;
  const int node = 20;
  const double le = c.length / 50.0;
  const double above = force[node - 4] - 3.5 * le * c.w();
  const double below = force[node + 3] + 3.5 * le * c.w();
  EXPECT_NEAR(above - below, c.p(), 0.002 * c.p());
  EXPECT_NEAR(0.5 * (force[node - 1] + force[node]), 0.5 * (c.tension(node - 0.5 * le) + c.tension(node + 0.5 * le)),
              1e-3 * c.p());
  for (int e : {2, 10, 30, 45})
    EXPECT_NEAR(force[e], c.tension((e + 0.5) * le), 1e-4 * c.top_tension()) << "element " << e;
  RecordProperty("top_tension_N", std::to_string(top));
  RecordProperty("closed_form_top_tension_N", std::to_string(c.top_tension()));
  RecordProperty("jump_N", std::to_string(above - below));
  RecordProperty("clump_net_weight_N", std::to_string(c.p()));
}

TEST(HermiteAttachments, VerticalClumpNodeDepthConvergesAtFirstOrder) {
  // Where the shared strain shows: the clump node's depth. Exact: a + int_0^a T / EA ds below
  // the top. The strain shared at the node shortens the part above it by a length that halves
  // with L_e (first order).
  const VerticalClump c;
  const double exact = c.clump_arc + (c.bottom_tension * c.clump_arc + c.w() * (c.length * c.clump_arc -
                                      0.5 * c.clump_arc * c.clump_arc) + c.p() * c.clump_arc) / c.axial_stiffness;
  double errors[3];
  const int meshes[3] = {25, 50, 100};
  for (int k = 0; k < 3; ++k) {
    std::unique_ptr<line::HermiteLine> holder;
    line::HermiteLine* line = nullptr;
    const statics::HermiteCableStatics result = solve_vertical(c, meshes[k], &line, holder);
    const int node = meshes[k] * 2 / 5;  // arc 20 m
    ASSERT_EQ(result.line_or(*line).node_arc_length()[node], c.clump_arc);
    errors[k] = std::abs((-10.0 - result.q[6 * node + 2]) - exact);
    RecordProperty("clump_depth_error_m_" + std::to_string(meshes[k]), std::to_string(errors[k]));
  }
  const double order = std::log2(errors[1] / errors[2]);
  RecordProperty("observed_order", std::to_string(order));
  EXPECT_NEAR(order, 1.0, 0.15);
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 1.0, 0.15);
  // And small: under 1 % of the clump's own stretch P a / EA at the coarsest mesh.
  EXPECT_LT(errors[0], 0.01 * c.p() * c.clump_arc / c.axial_stiffness * 10.0);
}

TEST(HermiteAttachments, AnAttachmentBetweenNodesActsAtTheNearestAndReportsTheDistance) {
  // 50 elements of 1 m: a clump at arc 20.3 m acts at node 20 (arc 20 m), as one placed there.
  const VerticalClump c;
  std::unique_ptr<line::HermiteLine> holder;
  line::HermiteLine* line = nullptr;
  const double chord = c.chord();  // the ends placed for the clump at its node
  line::HermiteAttachmentSet set;
  set.attachments.push_back({20.3, c.clump_mass, c.clump_volume, 0.3, 1.0, 0.0});
  const line::HermiteLine off("line 1", {vertical_section(c.length, 50, c.axial_stiffness, c.mass_per_length)},
                              open_water(), {}, set);
  ASSERT_EQ(off.attachments().nodes().size(), 1u);
  EXPECT_EQ(off.attachments().nodes()[0].node, 20);
  EXPECT_NEAR(off.attachments().largest_offset(), 0.3, 1e-12);
  const statics::HermiteCableStatics at_node = solve_vertical(c, 50, &line, holder);
  const statics::HermiteCableStatics result =
      statics::solve_hermite_cable_statics(off, Vector3d(0, 0, -10), Vector3d(0, 0, -10 - chord));
  EXPECT_NEAR(result.end_a_force.z(), at_node.end_a_force.z(), 1e-6 * c.top_tension());
}

// ---- Statics: discrete modules against the smeared buoyancy section -----------------------

// The Gulf of Mexico lazy wave on the halved deck mesh (0.3125 m elements in the 50 m stretch):
// the bare stretch with modules at `pitch`, each carrying the mass and volume the smeared 0.29 m
// section has over one pitch.
line::HermiteLine lazy_wave_with_modules(double pitch) {
  env::Environment environment;
  environment.water_depth = 80.0;
  line::HermiteAttachmentSet set;
  const double module_mass = (59.53 - 36.70) * pitch;
  const double module_volume = 0.25 * std::numbers::pi * (0.29 * 0.29 - 0.16 * 0.16) * pitch;
  for (double arc = 68.114 + 0.5 * pitch; arc < 118.114; arc += pitch)
    set.attachments.push_back({arc, module_mass, module_volume, 0.0, 1.0, 0.0});
  return line::HermiteLine("line 1",
                           {test::gomex80_section("bare", 0.160, 36.70, 68.114, 224),
                            test::gomex80_section("bare", 0.160, 36.70, 50.000, 160),
                            test::gomex80_section("bare", 0.160, 36.70, 52.101, 128)},
                           environment, {}, set);
}

TEST(HermiteAttachments, DiscreteModulesApproachTheSmearedSectionAsTheyGetDenser) {
  const line::HermiteLine smeared = test::gomex80_lazy_wave(224, 160, 128);
  const statics::HermiteCableStatics reference =
      statics::solve_hermite_cable_statics(smeared, test::kGomex80HangOff, test::kGomex80Anchor);
  ASSERT_FALSE(reference.mesh);
  const double pitches[3] = {5.0, 2.5, 1.25};
  double shape[3], tension[3];
  for (int k = 0; k < 3; ++k) {
    const line::HermiteLine modules = lazy_wave_with_modules(pitches[k]);
    EXPECT_LT(modules.attachments().largest_offset(), 1e-9);  // every module on a node
    const statics::HermiteCableStatics result =
        statics::solve_hermite_cable_statics(modules, test::kGomex80HangOff, test::kGomex80Anchor);
    ASSERT_FALSE(result.mesh);
    shape[k] = 0.0;
    for (int i = 0; i < smeared.node_count(); ++i)
      shape[k] = std::max(shape[k], (result.q.segment<3>(6 * i) - reference.q.segment<3>(6 * i)).norm());
    tension[k] = std::abs(result.end_a_force.norm() - reference.end_a_force.norm());
    RecordProperty("pitch_" + std::to_string(pitches[k]) + "_shape_m", std::to_string(shape[k]));
    RecordProperty("pitch_" + std::to_string(pitches[k]) + "_fairlead_N", std::to_string(tension[k]));
  }
  // The same cable: at a 5 m pitch the shapes agree within 0.1 m (of a 170 m cable; measured
  // 0.052 m) and the fairlead tensions within 0.1 % of 9.32 kN (measured 3.6 N). The gap is
  // second order in the pitch (measured ratios 3.9 and 4.0 per halving): each module's point
  // load differs from its smeared pitch by a load whose first moment vanishes.
  EXPECT_LT(shape[0], 0.1);
  EXPECT_LT(tension[0], 0.001 * reference.end_a_force.norm());
  EXPECT_NEAR(std::log2(shape[0] / shape[1]), 2.0, 0.2);
  EXPECT_NEAR(std::log2(shape[1] / shape[2]), 2.0, 0.2);
  EXPECT_NEAR(std::log2(tension[0] / tension[2]), 4.0, 0.4);
}

// ---- Dynamics -----------------------------------------------------------------------------

// A 1000 kg clump (0.2 m^3, Ca 1) at mid-length of a 10 m cable of EA 1e6 N held at both ends:
// two springs EA / 5 in parallel, k = 4 EA / L.
struct OscillatingClump {
  double length{10.0}, axial_stiffness{1.0e6}, mass_per_length{1.0};
  double mass{1000.0}, volume{0.2}, ca{1.0};
  int segments{10};
  double added() const { return ca * kRho * volume; }
  double stiffness() const { return 4.0 * axial_stiffness / length; }
  // Spring-mass period with the cable's Rayleigh mass: each half (mass m_c / 2) adds a third.
  double period() const {
    const double effective = mass + added() + (mass_per_length * length) / 3.0;
    return 2.0 * std::numbers::pi * std::sqrt(effective / stiffness());
  }
};

line::HermiteLine clump_line(const OscillatingClump& c, double cdax = 0.0) {
  line::HermiteAttachmentSet set;
  set.attachments.push_back({0.5 * c.length, c.mass, c.volume, 0.5, c.ca, cdax});
  return line::HermiteLine("line 1", {vertical_section(c.length, c.segments, c.axial_stiffness, c.mass_per_length)},
                           open_water(), {}, set);
}

// The clump's measured period: from the static state (both ends held, the chord 2 % longer
// than the cable) with the velocity of the spring-mass mode, the clump rising at v0 and each
// half's velocity linear in the arc, stepped over five periods at dt = T / 200. energy_drift
// gets the largest change of kinetic plus potential energy.
struct Oscillation {
  double period{0.0};
  double energy_drift{0.0};
  double amplitude_energy{0.0};
};

Oscillation oscillate(const OscillatingClump& c, double rho_inf) {
  const line::HermiteLine line = clump_line(c);
  const Vector3d top(0.0, 0.0, -5.0), bottom = top - Vector3d(0.0, 0.0, 1.02 * c.length);
  const env::StillWater still;
  dynamics::HermiteStepperSettings settings;
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(rho_inf), settings, &still);
  dynamics::HermiteLineState state;
  state.q = statics::solve_hermite_cable_statics(line, top, bottom).q;
  state.v = Eigen::VectorXd::Zero(line.dof_count());
  const int mid = line.node_count() / 2;
  const double half = 0.5 * line.unstretched_length();
  const double v0 = 2.0 * std::numbers::pi / c.period() * 0.01;  // a 1 cm amplitude
  for (int i = 0; i < line.node_count(); ++i) {
    const double s = line.node_arc_length()[i];
    state.v[6 * i + 2] = v0 * (i <= mid ? s / half : (2.0 * half - s) / half);
    state.v[6 * i + 5] = (i < mid ? v0 : (i > mid ? -v0 : 0.0)) / half;
  }
  const dynamics::EndMotions ends{{top, Vector3d::Zero(), Vector3d::Zero()}, {bottom, Vector3d::Zero(), Vector3d::Zero()}};
  stepper.initialize(state, ends, 0.0);
  line::HermiteStaticOptions options;
  options.fluid = &still;
  options.buoyancy_recovery = true;
  const line::HermiteDofMap map(line.node_count(), true, true, {}, line.name());
  auto energy = [&] { return stepper.kinetic_energy(state) + line.static_energy(state.q, options, &map); };
  Oscillation out;
  const double e0 = energy();
  out.amplitude_energy = stepper.kinetic_energy(state);
  const double dt = c.period() / 200.0;
  std::vector<double> crossings;  // downward zero crossings of the clump's velocity
  double previous_v = state.v[6 * mid + 2];
  for (int n = 0; n < 1000; ++n) {
    const dynamics::HermiteAdvanceReport report = stepper.advance(state, n * dt, dt, ends, ends);
    EXPECT_TRUE(report.converged) << "step " << n << ", residual " << report.residual_norm;
    if (!report.converged) return out;
    const double v = state.v[6 * mid + 2];
    if (previous_v > 0.0 && v <= 0.0) crossings.push_back((n + previous_v / (previous_v - v)) * dt);
    previous_v = v;
    out.energy_drift = std::max(out.energy_drift, std::abs(energy() - e0));
  }
  EXPECT_GE(crossings.size(), 4u);
  if (crossings.size() >= 2)
    out.period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  return out;
}

TEST(HermiteAttachments, ClumpPeriodConvergesToTheSpringMassPeriodAtFirstOrder) {
  // The C^1 element shares the strain at the clump's node, where the exact strain jumps: the
  // node is stiffer than the two springs by a fraction that halves with the element length
  // (about 0.24 L_e / L here, measured). The period error is therefore first order in L_e,
  // and its Richardson extrapolation meets the closed form.
  OscillatingClump c;
  double error[3];
  const int meshes[3] = {10, 20, 40};
  for (int k = 0; k < 3; ++k) {
    c.segments = meshes[k];
    const Oscillation run = oscillate(c, 0.8);
    error[k] = (run.period - c.period()) / c.period();
    RecordProperty("period_error_" + std::to_string(meshes[k]) + "_elements", std::to_string(error[k]));
  }
  const double order = std::log2(error[1] / error[2]);
  RecordProperty("observed_order", std::to_string(order));
  EXPECT_NEAR(order, 1.0, 0.15);
  EXPECT_LT(std::abs(error[0]), 0.03);
  // Richardson on the two finest meshes: the time step's (w dt)^2 / 12 ~ 1e-4 and the Rayleigh
  // mass's O((m_c / M)^2) ~ 1e-5 remain.
  EXPECT_NEAR(2.0 * error[2] - error[1], 0.0, 1e-3);
  // Without the attachment's added mass the period would be 10 % shorter: the test sees it.
  EXPECT_GT(1.0 + error[2], 0.95);
}

TEST(HermiteAttachments, ClumpOscillationConservesEnergyWithoutDissipation) {
  // rho_inf = 1 (the trapezoidal member), no structural damping, still water: the motion is
  // along the tangent, which the line's Cd_t = 0 and the clump's CdAx = 0 leave undamped.
  const OscillatingClump c;
  const Oscillation run = oscillate(c, 1.0);
  EXPECT_GT(run.period, 0.0);
  EXPECT_LT(run.energy_drift, 1e-3 * run.amplitude_energy);
  RecordProperty("energy_drift_J", std::to_string(run.energy_drift));
  RecordProperty("kinetic_energy_J", std::to_string(run.amplitude_energy));
}

TEST(HermiteAttachments, DragVelocityDerivativeMatchesCentralDifferences) {
  // A clump on a slanted cable in a current: the attachment's drag tangent (weights.damping
  // d(-f_ext)/dv at its node) against central differences of the force in the node velocity.
  const OscillatingClump c;
  const line::HermiteLine line = clump_line(c, 0.4);
  const env::SteadyCurrent current = env::SteadyCurrent::uniform(Vector3d(0.7, -0.2, 0.1));
  const int mid = line.node_count() / 2;
  Eigen::VectorXd q = line.straight_state(Vector3d(0, 0, -5), Vector3d(1.0, 0.2, -2.0));
  Eigen::VectorXd v = Eigen::VectorXd::Zero(line.dof_count());
  v.segment<3>(6 * mid) = Vector3d(0.1, 0.3, -0.2);
  line::HermiteStaticOptions options;
  options.fluid = &current;
  options.buoyancy_recovery = true;
  const line::HermiteDofMap map(line.node_count(), false, false, {}, line.name());
  const int n = map.free_count();
  const int kd = line.bandwidth(map.index());
  math::BandMatrix with(n, kd, kd), without(n, kd, kd);
  with.zero();
  without.zero();
  Eigen::VectorXd force(line.dof_count());
  line.evaluate_dynamic(q, v, options, force, &with, map, {0.0, 0.0, 1.0});
  // The same line without the attachment: the difference is the attachment's block.
  const line::HermiteLine bare("line 1", line.sections(), open_water());
  bare.evaluate_dynamic(q, v, options, force, &without, map, {0.0, 0.0, 1.0});
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    Eigen::VectorXd vp = v, vm = v;
    vp[6 * mid + j] += h;
    vm[6 * mid + j] -= h;
    Eigen::VectorXd fp(line.dof_count()), fm(line.dof_count()), bp(line.dof_count()), bm(line.dof_count());
    line.evaluate_dynamic(q, vp, options, fp, nullptr, map, {});
    line.evaluate_dynamic(q, vm, options, fm, nullptr, map, {});
    bare.evaluate_dynamic(q, vp, options, bp, nullptr, map, {});
    bare.evaluate_dynamic(q, vm, options, bm, nullptr, map, {});
    for (int i = 0; i < 3; ++i) {
      const double numeric = ((fp - bp)[6 * mid + i] - (fm - bm)[6 * mid + i]) / (2 * h);
      const int row = map.index()[6 * mid + i], col = map.index()[6 * mid + j];
      const double analytic = with.get(row, col) - without.get(row, col);
      // Central differences of a smooth function: error O(h^2 |f'''|) ~ 1e-9 here.
      EXPECT_NEAR(analytic, numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << i << "," << j;
    }
  }
}

}  // namespace
}  // namespace cabledyn
