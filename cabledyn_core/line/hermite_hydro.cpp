#include "cabledyn_core/line/hermite_hydro.hpp"

#include <cmath>
#include <numbers>

#include "cabledyn_core/math/gauss_legendre.hpp"

namespace cabledyn::line {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

double area(const load::HydroCoefficients& c) { return 0.25 * std::numbers::pi * c.diameter * c.diameter; }

}  // namespace

std::array<Vector3d, kHermiteHydroPoints> hermite_hydro_points(const Vec12& q, double L0) {
  const math::GaussRule rule = math::gauss_legendre_unit(kHermiteHydroPoints);
  std::array<Vector3d, kHermiteHydroPoints> points;
  for (int g = 0; g < kHermiteHydroPoints; ++g) points[g] = hermite_combine(hermite_shapes(rule.nodes[g], L0).h, q);
  return points;
}

HermiteHydroLoads evaluate_hermite_hydro(const load::HydroCoefficients& c, double density, double L0,
                                         const Vec12& q, const Vec12& v,
                                         const std::array<env::FluidSample, kHermiteHydroPoints>& fluid) {
  HermiteHydroLoads out;
  const math::GaussRule rule = math::gauss_legendre_unit(kHermiteHydroPoints);
  const double rho_a = density * area(c);
  for (int g = 0; g < kHermiteHydroPoints; ++g) {
    const HermiteShapes s = hermite_shapes(rule.nodes[g], L0);
    const Vector3d position = hermite_combine(s.h, q);
    if (position.z() > fluid[g].surface_z) continue;  // a dry Gauss point carries no load
    const Vector3d r_xi = hermite_combine(s.d1, q);
    const double stretched = r_xi.norm();  // deformed length per unit xi
    const Vector3d t = r_xi / stretched;
    const Matrix3d P = Matrix3d::Identity() - t * t.transpose();
    const Vector3d relative = fluid[g].velocity - hermite_combine(s.h, v);
    const load::DragPerLength drag = load::drag_per_length(c, density, relative, t);
    // Fluid inertia rho A [(1 + Ca_n) I + (Ca_t - Ca_n) t t^T] u_dot per deformed length.
    const Vector3d& u_dot = fluid[g].acceleration;
    const Vector3d inertia = rho_a * ((1.0 + c.ca_normal) * u_dot + (c.ca_tangential - c.ca_normal) * t.dot(u_dot) * t);
    const Vector3d f = drag.force + inertia;
    // d(f l)/d r_xi with t = r_xi / l, l = |r_xi|: (df/dt) P + f t^T.
    const Matrix3d d_inertia_dt =
        rho_a * (c.ca_tangential - c.ca_normal) * (t.dot(u_dot) * Matrix3d::Identity() + t * u_dot.transpose());
    const Matrix3d d_dr_xi = (drag.d_d_tangent + d_inertia_dt) * P + f * t.transpose();
    const double w = rule.weights[g];
    for (int i = 0; i < 4; ++i) {
      out.force.segment<3>(3 * i) += w * s.h[i] * stretched * f;
      for (int j = 0; j < 4; ++j) {
        out.d_force_dq.block<3, 3>(3 * i, 3 * j) += (w * s.h[i] * s.d1[j]) * d_dr_xi;
        // v(xi) = sum h_j v_j enters the relative velocity with a minus sign.
        out.d_force_dv.block<3, 3>(3 * i, 3 * j) -= (w * s.h[i] * s.h[j] * stretched) * drag.d_d_relative_velocity;
      }
    }
  }
  return out;
}

Mat12 hermite_added_mass(const load::HydroCoefficients& c, double density, double L0, const Vec12& q,
                         const std::array<env::FluidSample, kHermiteHydroPoints>& fluid) {
  Mat12 mass = Mat12::Zero();
  const math::GaussRule rule = math::gauss_legendre_unit(kHermiteHydroPoints);
  const double rho_a = density * area(c);
  for (int g = 0; g < kHermiteHydroPoints; ++g) {
    const HermiteShapes s = hermite_shapes(rule.nodes[g], L0);
    if (hermite_combine(s.h, q).z() > fluid[g].surface_z) continue;
    const Vector3d r_xi = hermite_combine(s.d1, q);
    const double stretched = r_xi.norm();
    const Vector3d t = r_xi / stretched;
    const Matrix3d m_a = rho_a * (c.ca_normal * (Matrix3d::Identity() - t * t.transpose()) +
                                  c.ca_tangential * t * t.transpose());
    const double w = rule.weights[g];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) mass.block<3, 3>(3 * i, 3 * j) += (w * s.h[i] * s.h[j] * stretched) * m_a;
  }
  return mass;
}

}  // namespace cabledyn::line
