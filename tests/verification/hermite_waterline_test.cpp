// The surface-piercing cubic-Hermite cable against closed forms and conservation (spec
// "Buoyancy and wetting", Hermite paragraph; the circular-segment band of "Static equilibrium /
// Hermite path"):
// - the line's static residual, tangent and energy with the buoyancy recovery by central
//   differences (tangent symmetric, residual = energy gradient);
// - a vertical cable hanging through the waterline from a point above it, with a clump: the
//   top tension rho_A g L_dry + (rho_A - rho A) g L_wet + clump with the crossing of the
//   stretched continuum, waterline at a node and inside an element;
// - an inclined cable piercing the surface against the two-weight elastic catenary whose
//   dry/wet split is iterated to the height of the crossing, with the observed order;
// - the dynamics: a U-shaped cable hanging through the surface from two points above it stays
//   at rest from its static state in still water, and an undamped swing of it keeps its energy.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <functional>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn_core/dynamics/hermite_line_stepper.hpp"
#include "cabledyn_core/line/hermite_line.hpp"
#include "cabledyn_core/line/hermite_waterline.hpp"
#include "cabledyn_core/math/catenary.hpp"
#include "cabledyn_core/math/root_finding.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"
#include "cabledyn_core/statics/hermite_minimiser.hpp"
#include "support/finite_difference.hpp"

namespace cabledyn {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

struct Cable {
  double length{40.0}, diameter{0.2}, mass_per_length{60.0}, ea{5e8}, ei{1e3};
  double cd{0.0}, ca{0.0};
  int elements{20};
  env::Environment environment{};
  double area() const { return 0.25 * kPi * diameter * diameter; }
  double dry_weight() const { return mass_per_length * environment.gravity; }
  double buoyancy() const { return environment.water_density * area() * environment.gravity; }
  double submerged_weight() const { return dry_weight() - buoyancy(); }
  line::HermiteLine make() const {
    line::HermiteSection s;
    s.type.name = "cable";
    s.type.diameter = diameter;
    s.type.mass_per_length = mass_per_length;
    s.type.axial_stiffness = ea;
    s.type.cd_normal = cd;
    s.type.ca_normal = ca;
    s.bending_stiffness = ei;
    s.length = length;
    s.segments = elements;
    return line::HermiteLine("cable", {s}, environment);
  }
};

std::string sci(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  return text;
}

line::HermiteStaticOptions still_water_recovery() {
  line::HermiteStaticOptions options;
  options.buoyancy_recovery = true;
  return options;
}

TEST(HermiteWaterlineLine, StaticResidualTangentAndEnergyAgreeWithCentralDifferences) {
  // A bent cable crossing the waterline in several elements (an arc dipping through z = 0).
  Cable c;
  c.elements = 6;
  c.length = 12.0;
  const line::HermiteLine line = c.make();
  Eigen::VectorXd q(line.dof_count());
  for (int i = 0; i < line.node_count(); ++i) {
    const double s = line.node_arc_length()[i], phi = 0.9 * kPi * s / c.length;
    // An arc of radius 4 m whose lowest point is 1.3 m below the surface, tilted out of plane.
    q.segment<3>(6 * i) = Vector3d(4.0 * std::sin(phi), 0.3 * std::sin(phi), 2.7 - 4.0 * std::sin(phi + 0.2));
    q.segment<3>(6 * i + 3) = 1.001 * Vector3d(std::cos(phi), 0.3 * std::cos(phi) / 4.0, -std::cos(phi + 0.2)).normalized();
  }
  const std::vector<int> index = line.dof_map_without({});
  const line::HermiteDofMap map(index);
  const line::HermiteStaticOptions options = still_water_recovery();
  int crossing_elements = 0;
  for (int e = 0; e < line.element_count(); ++e) crossing_elements += line.element_waterline(q, e, options).crossings > 0;
  ASSERT_GE(crossing_elements, 2);

  const int n = line.dof_count();
  math::BandMatrix tangent(n, 11, 11);
  Eigen::VectorXd residual(n);
  line.evaluate_static(q, options, residual, &tangent, map);
  double worst_gradient = 0.0, worst_tangent = 0.0, worst_symmetry = 0.0;
  for (int k = 0; k < n; ++k) {
    const double h = 1e-6 * (k % 6 < 3 ? 1.0 : 0.1);
    Eigen::VectorXd plus = q, minus = q;
    plus[k] += h;
    minus[k] -= h;
    const double slope = (line.static_energy(plus, options) - line.static_energy(minus, options)) / (2 * h);
    worst_gradient = std::max(worst_gradient, std::abs(slope - residual[k]) / std::max(1.0, residual.cwiseAbs().maxCoeff()));
    Eigen::VectorXd rp(n), rm(n);
    line.evaluate_static(plus, options, rp, nullptr, map);
    line.evaluate_static(minus, options, rm, nullptr, map);
    const Eigen::VectorXd column = (rp - rm) / (2 * h);
    double scale = 0.0;
    for (int i = std::max(0, k - 11); i <= std::min(n - 1, k + 11); ++i) scale = std::max(scale, std::abs(tangent.get(i, k)));
    for (int i = std::max(0, k - 11); i <= std::min(n - 1, k + 11); ++i) {
      worst_tangent = std::max(worst_tangent, std::abs(column[i] - tangent.get(i, k)) / scale);
      worst_symmetry = std::max(worst_symmetry, std::abs(tangent.get(i, k) - tangent.get(k, i)) / scale);
    }
  }
  EXPECT_LT(worst_gradient, 1e-7);
  EXPECT_LT(worst_tangent, 1e-6);
  EXPECT_LT(worst_symmetry, 1e-12);
  RecordProperty("gradient_error", sci(worst_gradient));
  RecordProperty("tangent_error", sci(worst_tangent));
}

// The vertical cable from End A at (0, 0, z_top) with a clump at its free End B: the continuum
// tension T(s) = clump + w_sub (L - s_c) + w_dry (s_c - s) above the crossing s_c, and the
// height z_top that puts the stretched crossing at s_c: z_top = s_c + int_0^s_c T / EA ds.
struct HangingResult {
  double top_tension{0.0}, expected{0.0}, crossing_height{0.0}, dry_length{0.0};
};

HangingResult hang_vertically(const Cable& c, double crossing_arc, double clump) {
  const line::HermiteLine line = c.make();
  const double L = c.length, w_dry = c.dry_weight(), w_sub = c.submerged_weight();
  const double t_crossing = clump + w_sub * (L - crossing_arc);
  const double z_top = crossing_arc + (crossing_arc * t_crossing + 0.5 * w_dry * crossing_arc * crossing_arc) / c.ea;
  Eigen::VectorXd q = line.straight_state(Vector3d(0, 0, z_top), -Vector3d::UnitZ());
  Eigen::VectorXd clump_load = Eigen::VectorXd::Zero(line.dof_count());
  clump_load[6 * (line.node_count() - 1) + 2] = -clump;
  line::HermiteStaticOptions options = still_water_recovery();
  options.nodal_loads = &clump_load;
  const line::HermiteDofMap map(line.node_count(), true, false, {}, "cable");
  statics::HermiteMinimiserSettings settings;
  settings.tolerance = 1e-12;
  const statics::HermiteMinimiserResult result = statics::minimise_hermite_energy(line, q, map, options, settings);
  EXPECT_TRUE(result.converged) << "residual " << result.residual_norm;
  Eigen::VectorXd residual(line.dof_count());
  line.evaluate_static(q, options, residual, nullptr, map);
  HangingResult out;
  out.top_tension = residual[2];  // the support holds the line up: its reaction is -r_z
  out.expected = clump + w_sub * (L - crossing_arc) + w_dry * crossing_arc;
  // The centreline height at the arc length of the continuum's crossing.
  const int e = static_cast<int>(crossing_arc / (L / c.elements) - 1e-9);
  const double xi = crossing_arc / (L / c.elements) - e;
  out.crossing_height = line::hermite_point(line.element_dofs(q, e), xi, L / c.elements).position.z();
  for (int k = 0; k < line.element_count(); ++k) out.dry_length += line.element_waterline(q, k, options).dry_length;
  return out;
}

TEST(HermiteWaterlineStatics, VerticalCableThroughTheSurfaceCarriesItsDryWeightAndWetSubmergedWeight) {
  const Cable c;  // 20 elements of 2 m
  for (const double crossing : {10.0, 11.0}) {  // the waterline at node 5, then mid-element
    const HangingResult r = hang_vertically(c, crossing, 2000.0);
    SCOPED_TRACE(::testing::Message() << "crossing at s = " << crossing);
    EXPECT_NEAR(r.top_tension, r.expected, 1e-8 * r.expected);
    EXPECT_NEAR(r.crossing_height, 0.0, 1e-8);
    EXPECT_NEAR(r.dry_length, crossing, 1e-8);
    RecordProperty(crossing == 10.0 ? "top_tension_error_at_node" : "top_tension_error_mid_element",
                   sci((r.top_tension - r.expected) / r.expected));
  }
}

// The two-weight catenary through r_a (above the surface) and r_b (below): the dry weight
// from End A to the arc length s_c, the submerged weight beyond.
struct TwoWeight {
  math::CatenaryProblem problem;
  math::CatenarySolution solution;
  double crossing_height{0.0};  // world z of the profile at s_c
};

TwoWeight two_weight_catenary(const Cable& c, const Vector3d& r_a, const Vector3d& r_b, double s_c) {
  TwoWeight out;
  out.problem.segments = {{s_c, c.ea, c.dry_weight()}, {c.length - s_c, c.ea, c.submerged_weight()}};
  out.problem.horizontal_span = std::hypot(r_a.x() - r_b.x(), r_a.y() - r_b.y());
  out.problem.vertical_rise = r_a.z() - r_b.z();
  out.solution = math::solve_catenary(out.problem);
  out.crossing_height = r_b.z() + math::CatenaryProfile(out.problem, out.solution).at(s_c).z;
  return out;
}

// The same catenary with the circular-segment band of the section, the law the line uses: the
// band |z| < D/2 cut into 400 pieces of weight w_sub + rho g A D(z) at each piece's middle,
// the band's arc lengths and heights iterated on the profile (an independent EI = 0
// reference; the piecewise-constant weight is accurate to about 1e-10 of the tension).
math::CatenarySolution band_catenary(const Cable& c, const Vector3d& r_a, const Vector3d& r_b, double s_sharp) {
  const double r = 0.5 * c.diameter;
  constexpr int kPieces = 400;
  math::CatenaryProblem problem;
  problem.horizontal_span = std::hypot(r_a.x() - r_b.x(), r_a.y() - r_b.y());
  problem.vertical_rise = r_a.z() - r_b.z();
  double s_top = s_sharp - 0.2, s_bottom = s_sharp + 0.2;  // arc lengths where z = +r and z = -r
  std::vector<double> height(kPieces);
  for (int k = 0; k < kPieces; ++k) height[k] = r - 2.0 * r * (k + 0.5) / kPieces;
  math::CatenarySolution solution;
  for (int pass = 0; pass < 40; ++pass) {
    const double piece = (s_bottom - s_top) / kPieces;
    problem.segments = {{s_top, c.ea, c.dry_weight()}};
    for (int k = 0; k < kPieces; ++k)
      problem.segments.push_back({piece, c.ea, c.submerged_weight() + c.buoyancy() * line::dry_fraction(height[k], r).fraction});
    problem.segments.push_back({c.length - s_bottom, c.ea, c.submerged_weight()});
    solution = math::solve_catenary(problem);
    const math::CatenaryProfile profile(problem, solution);
    auto level = [&](double s, double at) {
      return math::ValueAndSlope{r_b.z() + profile.at(std::clamp(s, 0.0, c.length)).z - at, NAN};
    };
    const double lo = std::max(0.0, s_top - 2.0), hi = std::min(c.length, s_bottom + 2.0);
    const double top = math::find_bracketed_root([&](double s) { return level(s, r); }, lo, hi, NAN).x;
    const double bottom = math::find_bracketed_root([&](double s) { return level(s, -r); }, lo, hi, NAN).x;
    const double moved = std::max(std::abs(top - s_top), std::abs(bottom - s_bottom));
    s_top = top;
    s_bottom = bottom;
    for (int k = 0; k < kPieces; ++k) height[k] = level(s_top + (k + 0.5) * (s_bottom - s_top) / kPieces, 0.0).value;
    if (moved < 1e-13 * c.length) break;
  }
  return solution;
}

// The fairlead tension errors of the Hermite statics against reference on 8 .. 64 elements.
std::vector<double> fairlead_errors(Cable c, const Vector3d& r_a, const Vector3d& r_b, double reference) {
  std::vector<double> errors;
  for (const int elements : {8, 16, 32, 64}) {
    c.elements = elements;
    const line::HermiteLine line = c.make();
    const statics::HermiteCableStatics s = statics::solve_hermite_cable_statics(line, r_a, r_b);
    errors.push_back(std::abs(s.end_a_force.norm() - reference) / reference);
  }
  return errors;
}

Cable inclined_cable() {
  Cable c;
  c.length = 120.0;
  c.ei = 0.1;  // bending length (EI / w)^(1/3) = 0.07 m: the catenary limit
  return c;
}

TEST(HermiteWaterlineStatics, InclinedCablePiercingTheSurfaceConvergesToTheTwoWeightCatenary) {
  // The crossing where the geometry puts it: s_c iterated until the two-weight profile is at
  // z = 0 there (the dry/wet split is by height, the catenary's segments by arc length).
  const Cable c = inclined_cable();
  const Vector3d r_a(0.0, 0.0, 6.0), r_b(80.0, 0.0, -60.0);
  const math::RootResult root = math::find_bracketed_root(
      [&](double s_c) { return math::ValueAndSlope{two_weight_catenary(c, r_a, r_b, s_c).crossing_height, NAN}; },
      1e-6 * c.length, c.length * (1 - 1e-6), NAN);
  ASSERT_TRUE(root.converged);
  const TwoWeight reference = two_weight_catenary(c, r_a, r_b, root.x);
  ASSERT_GT(root.x, 5.0);
  const std::vector<double> errors = fairlead_errors(c, r_a, r_b, reference.solution.fairlead_tension);
  const double band = band_catenary(c, r_a, r_b, root.x).fairlead_tension;
  const std::vector<double> band_errors = fairlead_errors(c, r_a, r_b, band);
  for (std::size_t k = 0; k < errors.size(); ++k) {
    RecordProperty("fairlead_tension_error_" + std::to_string(8 << k), sci(errors[k]));
    RecordProperty("band_reference_error_" + std::to_string(8 << k), sci(band_errors[k]));
  }
  RecordProperty("crossing_arc_length", sci(root.x));
  RecordProperty("band_minus_sharp_reference", sci(band / reference.solution.fairlead_tension - 1.0));
  // Measured: 9.4e-6, 4.7e-6, 4.7e-7, 2.3e-8 against the band reference on 8 .. 64 elements;
  // the two references differ by 4.4e-8 (the band's smearing).
  EXPECT_LT(errors.back(), 2e-7);
  EXPECT_LT(band_errors.back(), 1e-7);
  for (std::size_t k = 1; k < band_errors.size(); ++k) EXPECT_LT(band_errors[k], band_errors[k - 1]);
}

TEST(HermiteWaterlineStatics, InclinedCableWithTheWaterlineAtANodeConvergesAtFourthOrder) {
  // End A's height chosen so that the two-weight catenary crosses z = 0 at s_c = L/8, a node of
  // every mesh: the weight jumps at a node, so the order is observable (against the band
  // reference, which is the law the line solves).
  const Cable c = inclined_cable();
  const double s_c = c.length / 8;
  const Vector3d r_b(80.0, 0.0, -60.0);
  const math::RootResult root = math::find_bracketed_root(
      [&](double z_a) {
        return math::ValueAndSlope{two_weight_catenary(c, Vector3d(0, 0, z_a), r_b, s_c).crossing_height, NAN};
      },
      0.5, 40.0, NAN);
  ASSERT_TRUE(root.converged);
  const Vector3d r_a(0.0, 0.0, root.x);
  const TwoWeight reference = two_weight_catenary(c, r_a, r_b, s_c);
  const std::vector<double> errors = fairlead_errors(c, r_a, r_b, reference.solution.fairlead_tension);
  const double band = band_catenary(c, r_a, r_b, s_c).fairlead_tension;
  const std::vector<double> band_errors = fairlead_errors(c, r_a, r_b, band);
  for (std::size_t k = 0; k < errors.size(); ++k) {
    RecordProperty("fairlead_tension_error_" + std::to_string(8 << k), sci(errors[k]));
    RecordProperty("band_reference_error_" + std::to_string(8 << k), sci(band_errors[k]));
  }
  for (std::size_t k = 1; k < errors.size(); ++k)
    RecordProperty("band_observed_order_" + std::to_string(k), sci(std::log2(band_errors[k - 1] / band_errors[k])));
  RecordProperty("end_a_height", sci(root.x));
  RecordProperty("band_minus_sharp_reference", sci(band / reference.solution.fairlead_tension - 1.0));
  // Measured: 4.5e-6, 1.6e-6, 1.6e-7, 7.8e-9, orders 1.5, 3.3, 4.4 (the element's fourth order
  // once the elements resolve the catenary's curvature).
  EXPECT_LT(errors.back(), 2e-7);
  EXPECT_LT(band_errors.back(), 3e-8);
  EXPECT_GT(std::log2(band_errors[2] / band_errors[3]), 3.5);
}

// A U-shaped cable hanging from two points 3 m above the surface, 20 m apart: 40 m long, its
// bottom about 12 m deep, so two elements pierce the waterline.
struct UCable {
  Cable cable;
  Vector3d a{0.0, 0.0, 3.0}, b{20.0, 0.0, 3.0};
  UCable(double cd, double ca) {
    cable.cd = cd;
    cable.ca = ca;
  }
};

dynamics::EndMotions held(const Vector3d& a, const Vector3d& b) {
  dynamics::EndMotions ends;
  ends.a.position = a;
  ends.b.position = b;
  return ends;
}

TEST(HermiteWaterlineDynamics, SurfacePiercingCableStaysAtItsStaticStateInStillWater) {
  const UCable u(1.2, 1.0);
  const line::HermiteLine line = u.cable.make();
  const statics::HermiteCableStatics s = statics::solve_hermite_cable_statics(line, u.a, u.b);
  int piercing = 0;
  const line::HermiteStaticOptions options = still_water_recovery();
  for (int e = 0; e < line.element_count(); ++e) piercing += line.element_waterline(s.q, e, options).crossings > 0;
  ASSERT_EQ(piercing, 2);
  const env::StillWater water;
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(0.4), {}, &water);
  dynamics::HermiteLineState state;
  state.q = s.q;
  state.v.setZero(line.dof_count());
  const dynamics::EndMotions ends = held(u.a, u.b);
  stepper.initialize(state, ends, 0.0);
  const Eigen::Matrix<double, 6, 1> start = stepper.end_forces(state);
  // The static end force and the dynamics' agree (the same recovery at the same surface).
  EXPECT_LT((start.head<3>() - s.end_a_force).norm(), 1e-6 * s.end_a_force.norm());
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    const auto report = stepper.advance(state, 0.1 * k, 0.1, ends, ends);
    ASSERT_TRUE(report.converged) << "step " << k;
    const Eigen::Matrix<double, 6, 1> f = stepper.end_forces(state);
    for (int end = 0; end < 2; ++end)
      worst = std::max(worst, std::abs(f.segment<3>(3 * end).norm() - start.segment<3>(3 * end).norm()) /
                                  start.segment<3>(3 * end).norm());
  }
  EXPECT_LT(worst, 1e-6);
  RecordProperty("end_tension_change", sci(worst));
}

TEST(HermiteWaterlineDynamics, UndampedSwingThroughTheSurfaceKeepsItsEnergy) {
  // No drag, no added mass, no axial damping, rhoInf = 1: the only forces are elastic, weight
  // and the buoyancy with its recovery, all conservative. Started from the static state with
  // an out-of-plane velocity 0.5 sin(pi s / L) m/s, the cable swings and lifts its crossings.
  const UCable u(0.0, 0.0);
  const line::HermiteLine line = u.cable.make();
  const statics::HermiteCableStatics s = statics::solve_hermite_cable_statics(line, u.a, u.b);
  const env::StillWater water;
  dynamics::HermiteLineStepper stepper(line, dynamics::GeneralisedAlpha::from_rho_inf(1.0), {}, &water);
  dynamics::HermiteLineState state;
  state.q = s.q;
  state.v.setZero(line.dof_count());
  for (int i = 1; i + 1 < line.node_count(); ++i) {
    const double phase = kPi * line.node_arc_length()[i] / line.unstretched_length();
    state.v[6 * i + 1] = 0.5 * std::sin(phase);
    state.v[6 * i + 4] = 0.5 * kPi / line.unstretched_length() * std::cos(phase);
  }
  const dynamics::EndMotions ends = held(u.a, u.b);
  stepper.initialize(state, ends, 0.0);
  line::HermiteStaticOptions options = still_water_recovery();
  options.fluid = &water;
  auto energy = [&](const dynamics::HermiteLineState& x) { return stepper.kinetic_energy(x) + line.static_energy(x.q, options); };
  const double e0 = energy(state), swing = stepper.kinetic_energy(state);
  const double dt = 0.02;
  const int steps = 2000;  // 40 s, about 5 periods of the swing
  double first_half = 0.0, second_half = 0.0, lowest_crossing_lift = 0.0;
  const double z_static = s.q[6 * (line.node_count() / 2) + 2];
  for (int k = 0; k < steps; ++k) {
    const auto report = stepper.advance(state, k * dt, dt, ends, ends);
    ASSERT_TRUE(report.converged) << "step " << k;
    const double drift = std::abs(energy(state) - e0) / swing;
    (k < steps / 2 ? first_half : second_half) = std::max(k < steps / 2 ? first_half : second_half, drift);
    lowest_crossing_lift = std::max(lowest_crossing_lift, state.q[6 * (line.node_count() / 2) + 2] - z_static);
  }
  EXPECT_GT(lowest_crossing_lift, 0.01);  // the swing lifts the cable through the surface
  EXPECT_LT(std::max(first_half, second_half), 1e-3);
  EXPECT_LT(second_half, 2.0 * first_half + 1e-9);  // bounded: no growth over the run
  RecordProperty("energy_change_first_half", sci(first_half));
  RecordProperty("energy_change_second_half", sci(second_half));
}

}  // namespace
}  // namespace cabledyn
