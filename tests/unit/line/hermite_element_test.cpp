// Verification of the cubic-Hermite bending element against references independent of its
// closed form: automatic differentiation (first and second order) of an energy written here
// from the spec's formula, central finite differences of the element's own forces, the
// classical Hermite beam mass matrix, exact integrals of the shapes, and rigid-motion invariance.
#include "cabledyn_core/line/hermite_element.hpp"

#include <cmath>
#include <random>
#include <sstream>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <unsupported/Eigen/AutoDiff>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/gauss_legendre.hpp"

namespace cabledyn::line {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

HermiteElementParams cable_params() {
  HermiteElementParams p;
  p.unstretched_length = 2.5;
  p.axial_stiffness = 3.0e6;
  p.bending_stiffness = 1.2e4;
  p.axial_damping = 0.0;
  p.mass_per_length = 40.0;
  return p;
}

// The spec's element energy, written independently of the element code and templated so that
// automatic differentiation can take its derivatives: U = sum_g w L0 [1/2 EA (|a|-1)^2] over
// the axial rule plus sum_g w L0 [1/2 EI |a x b|^2 / |a|^6] over the bending rule.
template <typename T>
T reference_energy(const HermiteElementParams& p, const Eigen::Matrix<T, 12, 1>& q) {
  const double L = p.unstretched_length;
  auto shapes = [L](double x, int derivative, int i) {
    // H1 = 1 - 3x^2 + 2x^3, H2 = L (x - 2x^2 + x^3), H3 = 3x^2 - 2x^3, H4 = L (x^3 - x^2)
    const double c[4][4] = {{1, 0, -3, 2}, {0, L, -2 * L, L}, {0, 0, 3, -2}, {0, 0, -L, L}};
    double value = 0.0;
    for (int k = derivative; k < 4; ++k) {
      double factor = 1.0;
      for (int d = 0; d < derivative; ++d) factor *= static_cast<double>(k - d);
      value += c[i][k] * factor * std::pow(x, k - derivative);
    }
    return value;
  };
  auto derivative_of_r = [&](double x, int order) {
    Eigen::Matrix<T, 3, 1> out;
    for (int c = 0; c < 3; ++c) {
      out[c] = T(0.0);
      for (int i = 0; i < 4; ++i) out[c] += shapes(x, order, i) * q[3 * i + c];
      out[c] /= std::pow(L, order);
    }
    return out;
  };
  T energy = T(0.0);
  const math::GaussRule axial = math::gauss_legendre_unit(p.axial_quadrature_order);
  for (std::size_t g = 0; g < axial.size(); ++g) {
    const auto a = derivative_of_r(axial.nodes[g], 1);
    using std::sqrt;
    const T eps = sqrt(a.squaredNorm()) - 1.0;
    energy += axial.weights[g] * L * 0.5 * p.axial_stiffness * eps * eps;
  }
  const math::GaussRule bending = math::gauss_legendre_unit(p.bending_quadrature_order);
  for (std::size_t g = 0; g < bending.size(); ++g) {
    const auto a = derivative_of_r(bending.nodes[g], 1);
    const auto b = derivative_of_r(bending.nodes[g], 2);
    const Eigen::Matrix<T, 3, 1> c(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                   a[0] * b[1] - a[1] * b[0]);
    const T p2 = a.squaredNorm();
    energy += bending.weights[g] * L * 0.5 * p.bending_stiffness * c.squaredNorm() / (p2 * p2 * p2);
  }
  return energy;
}

using AD1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 12, 1>>;
using AD2 = Eigen::AutoDiffScalar<Eigen::Matrix<AD1, 12, 1>>;

Vec12 reference_gradient(const HermiteElementParams& p, const Vec12& q) {
  Eigen::Matrix<AD1, 12, 1> x;
  for (int i = 0; i < 12; ++i) x[i] = AD1(q[i], 12, i);
  return reference_energy<AD1>(p, x).derivatives();
}

Mat12 reference_hessian(const HermiteElementParams& p, const Vec12& q) {
  Eigen::Matrix<AD2, 12, 1> x;
  for (int i = 0; i < 12; ++i) {
    x[i].value() = AD1(q[i], 12, i);
    x[i].derivatives().setZero();
    for (int j = 0; j < 12; ++j) x[i].derivatives()[j] = AD1(i == j ? 1.0 : 0.0, Vec12::Zero());
  }
  const AD2 energy = reference_energy<AD2>(p, x);
  Mat12 hessian;
  for (int i = 0; i < 12; ++i) hessian.row(i) = energy.derivatives()[i].derivatives().transpose();
  return hessian;
}

// An element state: nodes on a planar or spatial curve with tangents of given stretch.
Vec12 state(const Vector3d& r1, const Vector3d& m1, const Vector3d& r2, const Vector3d& m2) {
  Vec12 q;
  q << r1, m1, r2, m2;
  return q;
}

// Random states from nearly straight to strongly bent (tangents turning up to ~100 degrees).
std::vector<Vec12> sample_states(const HermiteElementParams& p) {
  std::mt19937 gen(20261213);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec12> states;
  const double L = p.unstretched_length;
  for (double bend : {1e-7, 1e-3, 0.1, 0.5, 1.0, 1.8}) {
    for (int k = 0; k < 4; ++k) {
      const Vector3d axis = Vector3d(u(gen), u(gen), u(gen)).normalized();
      const Vector3d r1(u(gen), u(gen), u(gen));
      const Vector3d r2 = r1 + L * (1.0 + 0.01 * u(gen)) * axis;
      const Vector3d kick = Vector3d(u(gen), u(gen), u(gen)).cross(axis).normalized();
      const Vector3d m1 = (1.0 + 0.02 * u(gen)) * (axis + bend * kick).normalized();
      const Vector3d m2 = (1.0 + 0.02 * u(gen)) * (axis - 0.7 * bend * kick).normalized();
      states.push_back(state(r1, m1, r2, m2));
    }
  }
  return states;
}

TEST(HermiteElement, ShapesArePartitionOfUnityAndDerivativesMatchFiniteDifferences) {
  const double L = 1.7, h = 1e-6;
  for (double xi : {0.0, 0.13, 0.5, 0.77, 1.0}) {
    const HermiteShapes s = hermite_shapes(xi, L);
    EXPECT_NEAR(s.h[0] + s.h[2], 1.0, 1e-15);
    const HermiteShapes plus = hermite_shapes(xi + h, L), minus = hermite_shapes(xi - h, L);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(s.d1[i], (plus.h[i] - minus.h[i]) / (2 * h), 1e-8 * L);
      EXPECT_NEAR(s.d2[i], (plus.d1[i] - minus.d1[i]) / (2 * h), 1e-7 * L);
    }
  }
  // Interpolation: r(0) = r1, r(1) = r2, r_xi(0) = L m1, r_xi(1) = L m2.
  const HermiteShapes s0 = hermite_shapes(0.0, L), s1 = hermite_shapes(1.0, L);
  EXPECT_DOUBLE_EQ(s0.h[0], 1.0);
  EXPECT_DOUBLE_EQ(s1.h[2], 1.0);
  EXPECT_DOUBLE_EQ(s0.d1[1], L);
  EXPECT_DOUBLE_EQ(s1.d1[3], L);
}

TEST(HermiteElement, ForceIsTheAutomaticDerivativeOfTheSpecEnergy) {
  for (int axial_order : {4, 2, 6}) {
    HermiteElementParams p = cable_params();
    p.axial_quadrature_order = axial_order;
    p.bending_quadrature_order = axial_order == 2 ? 5 : 4;
    for (const Vec12& q : sample_states(p)) {
      const HermiteElementForces f = evaluate_hermite_element(p, q, Vec12::Zero());
      const Vec12 g = reference_gradient(p, q);
      EXPECT_NEAR(f.energy, reference_energy<double>(p, q), 1e-12 * std::max(1.0, std::abs(f.energy)));
      EXPECT_LE((f.internal_force - g).norm(), 1e-10 * std::max(1.0, g.norm()))
          << "orders " << p.axial_quadrature_order << "/" << p.bending_quadrature_order;
    }
  }
}

TEST(HermiteElement, TangentIsTheSecondAutomaticDerivativeAndSymmetric) {
  const HermiteElementParams p = cable_params();
  double worst = 0.0;
  for (const Vec12& q : sample_states(p)) {
    const HermiteElementForces f = evaluate_hermite_element(p, q, Vec12::Zero());
    const Mat12 h = reference_hessian(p, q);
    const double rel = (f.stiffness - h).norm() / h.norm();
    worst = std::max(worst, rel);
    EXPECT_LE((f.stiffness - f.stiffness.transpose()).norm(), 1e-13 * f.stiffness.norm());
  }
  EXPECT_LE(worst, 1e-8);
  std::ostringstream text;
  text << std::scientific << worst;
  RecordProperty("worst_relative_hessian_error", text.str());
}

TEST(HermiteElement, TangentMatchesCentralDifferencesOfTheForce) {
  HermiteElementParams p = cable_params();
  p.axial_damping = 5.0e3;  // the damping force's position Jacobian is part of K_q
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Vec12& q : sample_states(p)) {
    Vec12 v;
    for (int i = 0; i < 12; ++i) v[i] = u(gen);
    const HermiteElementForces f = evaluate_hermite_element(p, q, v);
    Mat12 kq, kv;
    for (int j = 0; j < 12; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(q[j]));
      Vec12 qp = q, qm = q, vp = v, vm = v;
      qp[j] += h;
      qm[j] -= h;
      vp[j] += h;
      vm[j] -= h;
      kq.col(j) = (evaluate_hermite_element(p, qp, v).internal_force -
                   evaluate_hermite_element(p, qm, v).internal_force) / (2 * h);
      kv.col(j) = (evaluate_hermite_element(p, q, vp).internal_force -
                   evaluate_hermite_element(p, q, vm).internal_force) / (2 * h);
    }
    EXPECT_LE((f.stiffness - kq).norm(), 1e-6 * f.stiffness.norm());
    EXPECT_LE((f.damping - kv).norm(), 1e-7 * std::max(1.0, f.damping.norm()));
  }
}

TEST(HermiteElement, RigidMotionChangesNoEnergyAndTheForcesAreSelfEquilibrated) {
  const HermiteElementParams p = cable_params();
  const Matrix3d R = Eigen::AngleAxisd(0.9, Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Vector3d shift(10, -3, 7);
  for (const Vec12& q : sample_states(p)) {
    Vec12 moved;
    moved << R * q.segment<3>(0) + shift, R * q.segment<3>(3), R * q.segment<3>(6) + shift,
        R * q.segment<3>(9);
    const HermiteElementForces f = evaluate_hermite_element(p, q, Vec12::Zero());
    const double scale = std::max(1.0, f.energy);
    EXPECT_NEAR(evaluate_hermite_element(p, moved, Vec12::Zero()).energy, f.energy, 1e-10 * scale);
    // Translation invariance: the position forces sum to zero. Rotation invariance: the moment
    // of all generalised forces (positions and tangents rotate alike) vanishes.
    const Vector3d net = f.internal_force.segment<3>(0) + f.internal_force.segment<3>(6);
    Vector3d moment = Vector3d::Zero();
    for (int i = 0; i < 4; ++i) moment += q.segment<3>(3 * i).cross(f.internal_force.segment<3>(3 * i));
    const double force_scale = std::max(1.0, f.internal_force.norm());
    EXPECT_LE(net.norm(), 1e-9 * force_scale);
    EXPECT_LE(moment.norm(), 1e-9 * force_scale * (1.0 + q.norm()));
  }
}

TEST(HermiteElement, UniformStretchHasTheAxialEnergyAndNoBending) {
  const HermiteElementParams p = cable_params();
  const double eps = 0.004, L = p.unstretched_length;
  const Vector3d t = Vector3d(1, 2, -2).normalized();
  const Vec12 q = state(Vector3d(1, 1, 1), (1 + eps) * t, Vector3d(1, 1, 1) + (1 + eps) * L * t, (1 + eps) * t);
  const HermiteElementForces f = evaluate_hermite_element(p, q, Vec12::Zero());
  EXPECT_NEAR(f.axial_energy, 0.5 * p.axial_stiffness * eps * eps * L, 1e-12 * f.axial_energy);
  EXPECT_NEAR(f.bending_energy, 0.0, 1e-20);
  // The end forces are the tension EA eps along t; the tangent DOFs carry no force.
  EXPECT_LE((f.internal_force.segment<3>(6) - p.axial_stiffness * eps * t).norm(), 1e-7);
  EXPECT_LE(f.internal_force.segment<3>(3).norm(), 1e-7);
}

TEST(HermiteElement, CircularArcBendingEnergyConvergesToTheClosedForm) {
  // An arc of radius R at unit stretch: U_b -> 1/2 EI L0 / R^2 as the element shortens.
  HermiteElementParams p = cable_params();
  const double R = 5.0;
  std::vector<double> errors;
  for (double angle : {0.4, 0.2, 0.1, 0.05}) {
    p.unstretched_length = R * angle;
    const Vec12 q = state(Vector3d(R, 0, 0), Vector3d(0, 1, 0),
                          Vector3d(R * std::cos(angle), R * std::sin(angle), 0),
                          Vector3d(-std::sin(angle), std::cos(angle), 0));
    const HermiteElementForces f = evaluate_hermite_element(p, q, Vec12::Zero());
    const double exact = 0.5 * p.bending_stiffness * p.unstretched_length / (R * R);
    errors.push_back(std::abs(f.bending_energy - exact) / exact);
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    EXPECT_GT(order, 3.9) << "refinement " << k;
  }
  EXPECT_LT(errors.back(), 1e-3);
}

TEST(HermiteElement, MassIsTheClassicalHermiteBeamMatrix) {
  HermiteElementParams p = cable_params();
  const double L = p.unstretched_length, m = p.mass_per_length * L / 420.0;
  Eigen::Matrix4d classical;
  classical << 156, 22 * L, 54, -13 * L, 22 * L, 4 * L * L, 13 * L, -3 * L * L, 54, 13 * L, 156,
      -22 * L, -13 * L, -3 * L * L, -22 * L, 4 * L * L;
  classical *= m;
  const Mat12 mass = hermite_element_mass(p);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d)
          EXPECT_NEAR(mass(3 * i + c, 3 * j + d), c == d ? classical(i, j) : 0.0,
                      1e-12 * classical.norm());
}

TEST(HermiteElement, UniformLoadIsTheExactIntegralOfTheShapes) {
  const double L = 3.2;
  const Vector3d f(0.5, -1.0, -300.0);
  const Vec12 load = hermite_uniform_load(L, f);
  // Reference: six-point Gauss integral of H_i f ds (exact for the cubic shapes).
  const math::GaussRule rule = math::gauss_legendre_unit(6);
  Vec12 reference = Vec12::Zero();
  for (std::size_t g = 0; g < rule.size(); ++g) {
    const HermiteShapes s = hermite_shapes(rule.nodes[g], L);
    for (int i = 0; i < 4; ++i) reference.segment<3>(3 * i) += rule.weights[g] * L * s.h[i] * f;
  }
  EXPECT_LE((load - reference).norm(), 1e-12 * reference.norm());
}

TEST(HermiteElement, DampingResistsStretchingAndIgnoresRigidMotion) {
  HermiteElementParams p = cable_params();
  p.axial_damping = 2.0e4;
  const double L = p.unstretched_length;
  const Vector3d t = Vector3d(0, 0.6, 0.8);
  const Vec12 q = state(Vector3d::Zero(), t, L * t, t);
  // A uniform stretch rate eps_dot: end-B velocity eps_dot L t, tangent rates eps_dot t.
  const double eps_dot = 0.03;
  const Vec12 stretching = state(Vector3d::Zero(), eps_dot * t, eps_dot * L * t, eps_dot * t);
  const HermiteElementForces f = evaluate_hermite_element(p, q, stretching);
  EXPECT_LE((f.internal_force.segment<3>(6) - p.axial_damping * eps_dot * t).norm(), 1e-9);
  EXPECT_LE((f.internal_force.segment<3>(0) + p.axial_damping * eps_dot * t).norm(), 1e-9);
  // Rigid translation and a small rigid rotation rate produce no damping force.
  const Vector3d vel(1.0, -2.0, 0.5), omega(0.0, 0.3, -0.1);
  const Vec12 rigid = state(vel, omega.cross(t), vel + omega.cross(L * t), omega.cross(t));
  EXPECT_LE(evaluate_hermite_element(p, q, rigid).internal_force.norm(), 1e-9);
}

TEST(HermiteElement, PeakCurvatureAndAxialExtremeAgreeWithDenseSampling) {
  const HermiteElementParams p = cable_params();
  for (const Vec12& q : sample_states(p)) {
    double dense_kappa = 0.0, dense_force = 0.0;
    for (int k = 0; k <= 20000; ++k) {
      const HermitePoint pt = hermite_point(q, k / 20000.0, p.unstretched_length);
      dense_kappa = std::max(dense_kappa, std::sqrt(pt.curvature_squared()));
      const double n = p.axial_stiffness * pt.strain();
      if (std::abs(n) > std::abs(dense_force)) dense_force = n;
    }
    const ElementExtreme kappa = hermite_peak_curvature(q, p.unstretched_length);
    const ElementExtreme force = hermite_extreme_axial_force(q, p.unstretched_length, p.axial_stiffness);
    EXPECT_NEAR(kappa.value, dense_kappa, 1e-4 * dense_kappa + 1e-12);
    EXPECT_NEAR(force.value, dense_force, 1e-4 * std::abs(dense_force) + 1e-9);
    EXPECT_NEAR(std::sqrt(hermite_point(q, kappa.xi, p.unstretched_length).curvature_squared()),
                kappa.value, 1e-12 * (1 + kappa.value));
  }
}

TEST(HermiteElement, ASingularTangentIsRefusedByName) {
  const HermiteElementParams p = cable_params();
  const Vec12 q = state(Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero());
  try {
    evaluate_hermite_element(p, q, Vec12::Zero());
    FAIL() << "no error";
  } catch (const AdmissibilityError& e) {
    EXPECT_NE(std::string(e.what()).find("Hermite element"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cabledyn::line
