// The Hermite cable as a beam, against closed forms: small-deflection Euler-Bernoulli cantilever
// and simply supported beams under uniform load, and the large-deflection cantilever under a tip
// dead load against the elastica (an independent shooting solution of EI theta'' = P cos theta,
// itself checked against Bisshopp & Drucker's published tip deflections), with the observed
// order of convergence in the element size. spec: "The cubic-Hermite bending element".
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn_core/line/hermite_line.hpp"
#include "cabledyn_core/statics/hermite_minimiser.hpp"

namespace cabledyn {
namespace {

using Eigen::Vector3d;

std::string scientific(double value) {
  std::ostringstream text;
  text << std::scientific << std::setprecision(3) << value;
  return text.str();
}

env::Environment vacuum_like() {
  env::Environment environment;  // no seabed: water_depth empty
  return environment;
}

line::HermiteLine beam(double length, int elements, double ei, double ea, double mass_per_length) {
  line::HermiteSection section;
  section.type.name = "beam";
  section.type.diameter = 0.01;  // a thin section: buoyancy negligible but accounted for below
  section.type.mass_per_length = mass_per_length;
  section.type.axial_stiffness = ea;
  section.bending_stiffness = ei;
  section.length = length;
  section.segments = elements;
  return line::HermiteLine("beam", {section}, vacuum_like());
}

// DOF numbers of node i: position coordinate k is 6 i + k, tangent coordinate k is 6 i + 3 + k.
int r_dof(int node, int k) { return 6 * node + k; }
int m_dof(int node, int k) { return 6 * node + 3 + k; }

// A clamp along +x at node 0: the position held and the tangent kept on the ray of e_x (its
// y and z coordinates held at zero, its magnitude free): the spec's Rigid end.
std::vector<int> clamp_at_start() {
  return {r_dof(0, 0), r_dof(0, 1), r_dof(0, 2), m_dof(0, 1), m_dof(0, 2)};
}

statics::HermiteMinimiserResult solve(const line::HermiteLine& line, Eigen::VectorXd& q,
                                      const std::vector<int>& held, const Eigen::VectorXd* loads,
                                      int load_steps) {
  const std::vector<int> map = line.dof_map_without(held);
  statics::HermiteMinimiserResult result;
  for (int step = 1; step <= load_steps; ++step) {
    Eigen::VectorXd scaled;
    line::HermiteStaticOptions options;
    options.load_factor = static_cast<double>(step) / load_steps;
    if (loads) {
      scaled = options.load_factor * *loads;
      options.nodal_loads = &scaled;
    }
    statics::HermiteMinimiserSettings settings;
    settings.tolerance = 1e-10;
    result = statics::minimise_hermite_energy(line, q, map, options, settings);
    if (!result.converged) return result;
  }
  return result;
}

TEST(HermiteBeam, CantileverUnderUniformLoadMatchesEulerBernoulli) {
  const double L = 10.0, ei = 1.0e8, ea = 1.0e10;
  const line::HermiteLine line = beam(L, 10, ei, ea, 1.0);
  const double w = line.elements()[0].submerged_weight;  // N/m, down
  Eigen::VectorXd q = line.straight_state(Vector3d::Zero(), Vector3d::UnitX());
  const auto result = solve(line, q, clamp_at_start(), nullptr, 1);
  ASSERT_TRUE(result.converged) << result.residual_norm;
  const double exact = w * std::pow(L, 4) / (8.0 * ei);
  const double tip = -q[r_dof(10, 2)];
  EXPECT_NEAR(tip, exact, 1e-4 * exact);
  // Every node, not only the tip: w(x) = w x^2 (6 L^2 - 4 L x + x^2) / (24 EI).
  for (int i = 1; i <= 10; ++i) {
    const double x = i;
    const double deflection = w * x * x * (6 * L * L - 4 * L * x + x * x) / (24.0 * ei);
    EXPECT_NEAR(-q[r_dof(i, 2)], deflection, 1e-4 * exact) << "node " << i;
  }
  RecordProperty("tip_relative_error", scientific(std::abs(tip - exact) / exact));
}

TEST(HermiteBeam, SimplySupportedBeamUnderUniformLoadMatchesEulerBernoulli) {
  const double L = 10.0, ei = 1.0e8, ea = 1.0e10;
  const line::HermiteLine line = beam(L, 10, ei, ea, 1.0);
  const double w = line.elements()[0].submerged_weight;
  Eigen::VectorXd q = line.straight_state(Vector3d::Zero(), Vector3d::UnitX());
  // A pin at node 0 and a roller at node 10 (free along the beam, so no membrane tension).
  const std::vector<int> held = {r_dof(0, 0), r_dof(0, 1), r_dof(0, 2), r_dof(10, 1), r_dof(10, 2)};
  const auto result = solve(line, q, held, nullptr, 1);
  ASSERT_TRUE(result.converged) << result.residual_norm;
  const double exact = 5.0 * w * std::pow(L, 4) / (384.0 * ei);
  EXPECT_NEAR(-q[r_dof(5, 2)], exact, 1e-4 * exact);
  // The end slopes are w L^3 / (24 EI).
  EXPECT_NEAR(-q[m_dof(0, 2)] / q[m_dof(0, 0)], w * std::pow(L, 3) / (24.0 * ei),
              1e-4 * w * std::pow(L, 3) / (24.0 * ei));
}

// The elastica of a cantilever clamped along +x with a dead load P down at its tip, for the
// continuum of the element's own energy 1/2 EA (lambda - 1)^2 + 1/2 EI kappa^2 per unstretched
// length (lambda = |r'|, kappa = theta' / lambda the geometric curvature). Its Euler-Lagrange
// equations, with the moment mu = EI theta' / lambda^2:
//   theta' = mu lambda^2 / EI,  mu' = lambda P cos theta,  x' = lambda cos theta,
//   z' = lambda sin theta,  lambda = (EA - P sin theta) / (EA - mu^2 / EI),
// theta(0) = 0, mu(L) = 0. Solved by shooting on mu(0) (bisection) with a 4th-order
// Runge-Kutta integration of 5000 steps (truncation ~1e-15); EA = infinity gives the inextensible elastica.
struct ElasticaTip {
  double deflection;  // downward tip displacement / L
  double x;           // tip abscissa / L
};

ElasticaTip elastica_tip(double alpha, double ea_over_ei = HUGE_VAL) {
  // Units: L = 1, EI = 1, P = alpha.
  const double P = alpha;
  auto stretch = [&](double theta, double mu) {
    if (std::isinf(ea_over_ei)) return 1.0;
    return (ea_over_ei - P * std::sin(theta)) / (ea_over_ei - mu * mu);
  };
  auto integrate = [&](double mu0, double& deflection, double& x) {
    const int steps = 5000;
    const double h = 1.0 / steps;
    Eigen::Vector4d y(0.0, mu0, 0.0, 0.0);  // theta, mu, z, x
    auto f = [&](const Eigen::Vector4d& s) {
      const double lambda = stretch(s[0], s[1]);
      return Eigen::Vector4d(s[1] * lambda * lambda, lambda * P * std::cos(s[0]),
                             lambda * std::sin(s[0]), lambda * std::cos(s[0]));
    };
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector4d k1 = f(y), k2 = f(y + 0.5 * h * k1), k3 = f(y + 0.5 * h * k2),
                            k4 = f(y + h * k3);
      y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    deflection = -y[2];
    x = y[3];
    return y[1];  // mu(1), zero at the solution
  };
  double lo = -alpha, hi = 0.0, deflection = 0.0, x = 0.0;
  for (int k = 0; k < 64; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (integrate(mid, deflection, x) > 0.0) hi = mid; else lo = mid;
  }
  integrate(0.5 * (lo + hi), deflection, x);
  return {deflection, x};
}

TEST(HermiteBeam, ElasticaReferenceReproducesBisshoppAndDrucker) {
  // Bisshopp & Drucker (1945), vertical tip deflection of the tip-loaded cantilever.
  EXPECT_NEAR(elastica_tip(1.0).deflection, 0.30172, 1e-5);
  EXPECT_NEAR(elastica_tip(2.0).deflection, 0.49346, 1e-5);
  EXPECT_NEAR(elastica_tip(10.0).deflection, 0.81061, 1e-5);
  // A finite EA lengthens the beam: the tip drops further, by O(P / EA).
  EXPECT_GT(elastica_tip(2.0, 1e4).deflection, elastica_tip(2.0).deflection);
  EXPECT_NEAR(elastica_tip(2.0, 1e9).deflection, elastica_tip(2.0).deflection, 1e-7);
}

constexpr double kEaOverEi = 1.0e4;

double hermite_tip_deflection(double alpha, int elements, double* tip_x) {
  const double L = 1.0, ei = 1.0, ea = kEaOverEi * ei / (L * L);
  // Weightless in effect: a tiny mass whose weight is removed by the buoyancy of the section.
  line::HermiteSection section;
  section.type.name = "elastica";
  section.type.diameter = 0.01;
  section.type.axial_stiffness = ea;
  section.bending_stiffness = ei;
  section.length = L;
  section.segments = elements;
  env::Environment environment = vacuum_like();
  section.type.mass_per_length = environment.water_density * 0.25 * M_PI * 0.01 * 0.01;
  const line::HermiteLine line("elastica", {section}, environment);
  Eigen::VectorXd q = line.straight_state(Vector3d::Zero(), Vector3d::UnitX());
  Eigen::VectorXd loads = Eigen::VectorXd::Zero(line.dof_count());
  loads[r_dof(elements, 2)] = -alpha * ei / (L * L);
  const auto result = solve(line, q, clamp_at_start(), &loads, 10);
  EXPECT_TRUE(result.converged) << "alpha " << alpha << ", " << elements << " elements: "
                                << result.residual_norm;
  if (tip_x) *tip_x = q[r_dof(elements, 0)];
  return -q[r_dof(elements, 2)];
}

TEST(HermiteBeam, LargeDeflectionCantileverMatchesTheElasticaWithFourthOrderConvergence) {
  // EA L^2 / EI = 1e4 (sqrt(EI/EA) = L/100, a slender beam). Much stiffer ratios on coarse
  // meshes are in the pre-asymptotic regime of membrane locking (docs/theory_hermite_cable.md).
  const double ea_over_ei = kEaOverEi;
  for (double alpha : {1.0, 2.0, 10.0}) {
    const ElasticaTip exact = elastica_tip(alpha, ea_over_ei);
    double tip_x = 0.0;
    const double tip10 = hermite_tip_deflection(alpha, 10, &tip_x);
    EXPECT_NEAR(tip10, exact.deflection, 1e-3 * exact.deflection) << "alpha " << alpha;
    EXPECT_NEAR(tip_x, exact.x, 1e-3) << "alpha " << alpha;
    std::vector<double> errors;
    for (int n : {4, 8, 16, 32})
      errors.push_back(std::abs(hermite_tip_deflection(alpha, n, nullptr) - exact.deflection));
    const double order_1 = std::log2(errors[0] / errors[1]);
    const double order_2 = std::log2(errors[1] / errors[2]);
    EXPECT_GT(order_1, 3.5) << "alpha " << alpha << " errors " << errors[0] << " " << errors[1];
    EXPECT_GT(order_2, 3.5) << "alpha " << alpha << " errors " << errors[1] << " " << errors[2] << " " << errors[3];
    const double order_3 = std::log2(errors[2] / errors[3]);
    EXPECT_GT(order_3, 3.5) << "alpha " << alpha << " errors " << errors[2] << " " << errors[3];
    RecordProperty("order_alpha_" + std::to_string(static_cast<int>(alpha)),
                   std::to_string(order_1) + " " + std::to_string(order_2) + " " + std::to_string(order_3));
    RecordProperty("relative_error_10_elements_alpha_" + std::to_string(static_cast<int>(alpha)),
                   scientific(std::abs(tip10 - exact.deflection) / exact.deflection));
  }
}

}  // namespace
}  // namespace cabledyn
