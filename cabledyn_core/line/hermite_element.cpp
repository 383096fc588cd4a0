#include "cabledyn_core/line/hermite_element.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/gauss_legendre.hpp"

namespace cabledyn::line {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// |r'| below this is a singular parametrisation: the curvature and the tangent are undefined.
constexpr double kSingularStretch = 1e-8;

void require_regular(double stretch, double xi) {
  if (!(stretch > kSingularStretch))
    throw AdmissibilityError("Hermite element", "|r'| at xi = " + format_value(xi),
                             "vanishes: the tangent and curvature are undefined",
                             format_value(stretch));
}

// Bending energy density psi = 1/2 EI g / p^3 with p = |a|^2, q = |b|^2, r = a.b and
// g = p q - r^2 = |a x b|^2; its gradient and Hessian in (a, b), written out in closed form.
struct BendingDensity {
  double value;
  Vector3d grad_a, grad_b;
  Matrix3d aa, ab, bb;  // ab(i, j) = d2 psi / (da_i db_j)
};

BendingDensity bending_density(double ei, const Vector3d& a, const Vector3d& b) {
  const double p = a.squaredNorm();
  const double q = b.squaredNorm();
  const double r = a.dot(b);
  const double g = p * q - r * r;
  const Matrix3d I = Matrix3d::Identity();
  const Vector3d g_a = 2.0 * q * a - 2.0 * r * b;
  const Vector3d g_b = 2.0 * p * b - 2.0 * r * a;
  const Matrix3d g_aa = 2.0 * q * I - 2.0 * b * b.transpose();
  const Matrix3d g_bb = 2.0 * p * I - 2.0 * a * a.transpose();
  const Matrix3d g_ab = 4.0 * a * b.transpose() - 2.0 * b * a.transpose() - 2.0 * r * I;
  const double p3 = 1.0 / (p * p * p);
  const double p4 = p3 / p;
  const double p5 = p4 / p;
  const double half_ei = 0.5 * ei;

  BendingDensity out;
  out.value = half_ei * g * p3;
  out.grad_a = half_ei * (p3 * g_a - 6.0 * g * p4 * a);
  out.grad_b = half_ei * (p3 * g_b);
  out.aa = half_ei * (p3 * g_aa - 6.0 * p4 * (g_a * a.transpose() + a * g_a.transpose()) +
                      48.0 * g * p5 * a * a.transpose() - 6.0 * g * p4 * I);
  out.ab = half_ei * (p3 * g_ab - 6.0 * p4 * a * g_b.transpose());
  out.bb = half_ei * (p3 * g_bb);
  return out;
}

}  // namespace

Eigen::Vector3d hermite_combine(const double (&weights)[4], const Vec12& x) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) out += weights[i] * x.segment<3>(3 * i);
  return out;
}

HermiteShapes hermite_shapes(double xi, double L0) {
  const double x2 = xi * xi, x3 = x2 * xi;
  HermiteShapes s{};
  s.h[0] = 1.0 - 3.0 * x2 + 2.0 * x3;
  s.h[1] = L0 * (xi - 2.0 * x2 + x3);
  s.h[2] = 3.0 * x2 - 2.0 * x3;
  s.h[3] = L0 * (x3 - x2);
  s.d1[0] = -6.0 * xi + 6.0 * x2;
  s.d1[1] = L0 * (1.0 - 4.0 * xi + 3.0 * x2);
  s.d1[2] = 6.0 * xi - 6.0 * x2;
  s.d1[3] = L0 * (3.0 * x2 - 2.0 * xi);
  s.d2[0] = -6.0 + 12.0 * xi;
  s.d2[1] = L0 * (-4.0 + 6.0 * xi);
  s.d2[2] = 6.0 - 12.0 * xi;
  s.d2[3] = L0 * (6.0 * xi - 2.0);
  return s;
}

double HermitePoint::curvature_squared() const {
  const double p = a.squaredNorm();
  return a.cross(b).squaredNorm() / (p * p * p);
}

HermitePoint hermite_point(const Vec12& q, double xi, double L0) {
  const HermiteShapes s = hermite_shapes(xi, L0);
  return {hermite_combine(s.h, q), hermite_combine(s.d1, q) / L0, hermite_combine(s.d2, q) / (L0 * L0)};
}

HermiteElementForces evaluate_hermite_element(const HermiteElementParams& params, const Vec12& q,
                                              const Vec12& v) {
  const double L0 = params.unstretched_length;
  const double ea = params.axial_stiffness;
  const double ba = params.axial_damping;
  HermiteElementForces out;

  // Axial energy 1/2 EA (|a| - 1)^2 and the Kelvin-Voigt damping on the axial rule.
  const math::GaussRule axial = math::gauss_legendre_unit(params.axial_quadrature_order);
  for (std::size_t g = 0; g < axial.size(); ++g) {
    const double xi = axial.nodes[g], w = axial.weights[g];
    const HermiteShapes s = hermite_shapes(xi, L0);
    const Vector3d r_xi = hermite_combine(s.d1, q);
    const Vector3d a = r_xi / L0;
    const double stretch = a.norm();
    require_regular(stretch, xi);
    const Vector3d t = a / stretch;
    const double eps = stretch - 1.0;
    const Matrix3d P = Matrix3d::Identity() - t * t.transpose();
    out.axial_energy += w * L0 * 0.5 * ea * eps * eps;
    // d psi / da = EA eps t; d2 psi / da2 = EA (t t^T + eps/|a| P).
    const Vector3d grad_a = ea * eps * t;
    const Matrix3d hess_a = ea * (t * t.transpose() + (eps / stretch) * P);

    // Damping: eps_dot = t . v_xi / L0, force on DOF i = BA eps_dot dH_i/dxi t (spec
    // "Axial damping"); d t / d r_xi = P / |r_xi|.
    const Vector3d v_xi = hermite_combine(s.d1, v);
    const double eps_dot = t.dot(v_xi) / L0;
    const double r_xi_norm = r_xi.norm();
    const Matrix3d damp_q =
        (ba / L0) * (t * (v_xi.transpose() * P) + t.dot(v_xi) * P) / r_xi_norm;
    const Matrix3d damp_v = (ba / L0) * t * t.transpose();

    for (int i = 0; i < 4; ++i) {
      // a = sum_i (dH_i/dxi / L0) q_i, and ds = L0 dxi: the L0 factors cancel in the force.
      out.internal_force.segment<3>(3 * i) += w * s.d1[i] * (grad_a + ba * eps_dot * t);
      for (int j = 0; j < 4; ++j) {
        const double dd = w * s.d1[i] * s.d1[j];
        out.stiffness.block<3, 3>(3 * i, 3 * j) += dd * (hess_a / L0 + damp_q);
        out.damping.block<3, 3>(3 * i, 3 * j) += dd * damp_v;
      }
    }
  }

  // Bending energy 1/2 EI kappa^2 on the bending rule.
  if (params.bending_stiffness > 0.0) {
    const math::GaussRule bending = math::gauss_legendre_unit(params.bending_quadrature_order);
    for (std::size_t g = 0; g < bending.size(); ++g) {
      const double xi = bending.nodes[g], w = bending.weights[g];
      const HermiteShapes s = hermite_shapes(xi, L0);
      const Vector3d a = hermite_combine(s.d1, q) / L0;
      const Vector3d b = hermite_combine(s.d2, q) / (L0 * L0);
      require_regular(a.norm(), xi);
      const BendingDensity d = bending_density(params.bending_stiffness, a, b);
      out.bending_energy += w * L0 * d.value;
      double alpha[4], beta[4];  // a = sum alpha_i q_i, b = sum beta_i q_i
      for (int i = 0; i < 4; ++i) {
        alpha[i] = s.d1[i] / L0;
        beta[i] = s.d2[i] / (L0 * L0);
      }
      const double wl = w * L0;
      for (int i = 0; i < 4; ++i) {
        out.internal_force.segment<3>(3 * i) += wl * (alpha[i] * d.grad_a + beta[i] * d.grad_b);
        for (int j = 0; j < 4; ++j)
          out.stiffness.block<3, 3>(3 * i, 3 * j) +=
              wl * (alpha[i] * alpha[j] * d.aa + alpha[i] * beta[j] * d.ab +
                    beta[i] * alpha[j] * d.ab.transpose() + beta[i] * beta[j] * d.bb);
      }
    }
  }
  out.energy = out.axial_energy + out.bending_energy;
  return out;
}

double hermite_element_energy(const HermiteElementParams& params, const Vec12& q) {
  const double L0 = params.unstretched_length;
  double energy = 0.0;
  const math::GaussRule axial = math::gauss_legendre_unit(params.axial_quadrature_order);
  for (std::size_t g = 0; g < axial.size(); ++g) {
    const HermitePoint p = hermite_point(q, axial.nodes[g], L0);
    const double eps = p.strain();
    energy += axial.weights[g] * L0 * 0.5 * params.axial_stiffness * eps * eps;
  }
  if (params.bending_stiffness > 0.0) {
    const math::GaussRule bending = math::gauss_legendre_unit(params.bending_quadrature_order);
    for (std::size_t g = 0; g < bending.size(); ++g) {
      const HermitePoint p = hermite_point(q, bending.nodes[g], L0);
      require_regular(p.a.norm(), bending.nodes[g]);
      energy += bending.weights[g] * L0 * 0.5 * params.bending_stiffness * p.curvature_squared();
    }
  }
  return energy;
}

Mat12 hermite_element_mass(const HermiteElementParams& params) {
  const double L0 = params.unstretched_length;
  const math::GaussRule rule = math::gauss_legendre_unit(4);
  Eigen::Matrix4d shape_mass = Eigen::Matrix4d::Zero();
  for (std::size_t g = 0; g < rule.size(); ++g) {
    const HermiteShapes s = hermite_shapes(rule.nodes[g], L0);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) shape_mass(i, j) += rule.weights[g] * s.h[i] * s.h[j];
  }
  shape_mass *= params.mass_per_length * L0;
  Mat12 mass = Mat12::Zero();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) mass.block<3, 3>(3 * i, 3 * j) = shape_mass(i, j) * Matrix3d::Identity();
  return mass;
}

Vec12 hermite_uniform_load(double L0, const Vector3d& f) {
  Vec12 load;
  load << 0.5 * L0 * f, (L0 * L0 / 12.0) * f, 0.5 * L0 * f, -(L0 * L0 / 12.0) * f;
  return load;
}

namespace {

// The spec's search for the extreme of value(xi) in the order `key` gives (std::abs: the
// largest magnitude; the identity: the maximum; negation: the minimum): 16 equal intervals,
// each bisected at least 5 and at most 12 times toward its better end, continuing while the
// midpoint departs from the linear interpolant of the bracket by more than
// `criterion(local maximum magnitude)`.
template <typename Value, typename Criterion, typename Key>
ElementExtreme search_extreme(Value value, Criterion criterion, Key key) {
  constexpr int kIntervals = 16, kMinBisections = 5, kMaxBisections = 12;
  ElementExtreme best{0.0, value(0.0)};
  auto consider = [&best, &key](double xi, double f) {
    if (key(f) > key(best.value)) best = {xi, f};
  };
  double left_xi = 0.0, left_f = best.value;
  for (int k = 1; k <= kIntervals; ++k) {
    const double right_xi0 = static_cast<double>(k) / kIntervals;
    const double right_f0 = value(right_xi0);
    consider(right_xi0, right_f0);
    double l = left_xi, r = right_xi0, fl = left_f, fr = right_f0;
    for (int n = 1; n <= kMaxBisections; ++n) {
      const double m = 0.5 * (l + r);
      const double fm = value(m);
      consider(m, fm);
      const double local = std::max({std::abs(fl), std::abs(fr), std::abs(fm)});
      const bool departs = std::abs(key(fm) - 0.5 * (key(fl) + key(fr))) > criterion(local);
      if (n >= kMinBisections && !departs) break;
      if (key(fl) > key(fr)) {
        r = m;
        fr = fm;
      } else {
        l = m;
        fl = fm;
      }
    }
    left_xi = right_xi0;
    left_f = right_f0;
  }
  return best;
}

const auto kMagnitude = [](double f) { return std::abs(f); };

}  // namespace

ElementExtreme hermite_peak_curvature(const Vec12& q, double L0) {
  return search_extreme(
      [&](double xi) {
        const HermitePoint p = hermite_point(q, xi, L0);
        require_regular(p.a.norm(), xi);
        return std::sqrt(p.curvature_squared());
      },
      [](double local) { return 0.05 * local; }, kMagnitude);
}

ElementExtreme hermite_extreme_axial_force(const Vec12& q, double L0, double ea) {
  return search_extreme(
      [&](double xi) { return ea * hermite_point(q, xi, L0).strain(); },
      [](double local) { return 0.02 * std::max(local, 1.0); }, kMagnitude);
}

AxialForceRange hermite_axial_force_range(const Vec12& q, double L0, double ea) {
  const auto force = [&](double xi) { return ea * hermite_point(q, xi, L0).strain(); };
  const auto criterion = [](double local) { return 0.02 * std::max(local, 1.0); };
  return {search_extreme(force, criterion, [](double f) { return -f; }),
          search_extreme(force, criterion, [](double f) { return f; })};
}

}  // namespace cabledyn::line
