#include "cabledyn_core/line/hermite_waterline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cabledyn_core/math/gauss_legendre.hpp"
#include "cabledyn_core/math/root_finding.hpp"

namespace cabledyn::line {
namespace {

// Parts of theta in [0, pi] of the band rule, six Gauss points each.
constexpr int kBandPieces = 8;

// Real roots of c0 + c1 x + c2 x^2 strictly inside (0, 1), in the cancellation-free form.
int quadratic_roots_inside(double c0, double c1, double c2, std::array<double, 2>& out) {
  int count = 0;
  auto keep = [&](double x) {
    if (x > 0.0 && x < 1.0) out[count++] = x;
  };
  if (c2 == 0.0) {
    if (c1 != 0.0) keep(-c0 / c1);
  } else {
    const double disc = c1 * c1 - 4.0 * c2 * c0;
    if (disc < 0.0) return 0;
    const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
    if (q != 0.0) {
      keep(q / c2);
      keep(c0 / q);
    } else {
      keep(0.0);  // c1 = c0 = 0: a double root at 0, never inside
    }
  }
  if (count == 2 && out[0] > out[1]) std::swap(out[0], out[1]);
  if (count == 2 && out[0] == out[1]) count = 1;
  return count;
}

// The critical points of a cubic inside (0, 1), increasing.
int critical_points(const UnitCubic& f, std::array<double, 2>& out) {
  return quadratic_roots_inside(f.c[1], 2.0 * f.c[2], 3.0 * f.c[3], out);
}

void add_unique(UnitRoots& roots, double x) {
  if (roots.count > 0 && roots.xi[roots.count - 1] == x) return;
  if (roots.count < 3) roots.xi[roots.count++] = x;
}

// The shapes H1..H4 at xi (H2, H4 carrying L0) as a 4-vector on [r1z, m1z, r2z, m2z].
Eigen::Vector4d shapes(double xi, double L0) {
  const HermiteShapes s = hermite_shapes(xi, L0);
  return {s.h[0], s.h[1], s.h[2], s.h[3]};
}

UnitCubic shifted(const UnitCubic& f, double by) {
  UnitCubic out = f;
  out.c[0] -= by;
  return out;
}

}  // namespace

UnitRoots cubic_roots_in_unit(const UnitCubic& f) {
  UnitRoots roots;
  if (f.c[0] == 0.0 && f.c[1] == 0.0 && f.c[2] == 0.0 && f.c[3] == 0.0) return roots;
  std::array<double, 2> critical{};
  const int n_critical = critical_points(f, critical);
  std::array<double, 4> breaks{0.0, 0.0, 0.0, 0.0};
  int n_breaks = 0;
  breaks[n_breaks++] = 0.0;
  for (int k = 0; k < n_critical; ++k) breaks[n_breaks++] = critical[k];
  breaks[n_breaks++] = 1.0;
  auto value_and_slope = [&](double x) { return math::ValueAndSlope{f.value(x), f.slope(x)}; };
  for (int k = 0; k + 1 < n_breaks; ++k) {
    const double a = breaks[k], b = breaks[k + 1];
    const double fa = f.value(a), fb = f.value(b);
    if (fa == 0.0) add_unique(roots, a);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) {
      // Monotone on [a, b]: one root, to round-off.
      const math::RootResult root = math::find_bracketed_root(value_and_slope, a, b, std::nan(""));
      add_unique(roots, root.x);
    }
  }
  if (f.value(1.0) == 0.0) add_unique(roots, 1.0);
  return roots;
}

UnitCubic hermite_height_above_surface(const Vec12& q, double L0, const std::array<double, 3>& eta) {
  const double z1 = q[2], m1 = q[5], z2 = q[8], m2 = q[11];
  UnitCubic h;
  // z(xi) = H1 z1 + H2 m1z + H3 z2 + H4 m2z in powers of xi.
  h.c[0] = z1;
  h.c[1] = L0 * m1;
  h.c[2] = -3.0 * z1 - 2.0 * L0 * m1 + 3.0 * z2 - L0 * m2;
  h.c[3] = 2.0 * z1 + L0 * m1 - 2.0 * z2 + L0 * m2;
  // eta(xi): the Lagrange quadratic through the three Gauss points.
  const math::GaussRule rule = math::gauss_legendre_unit(3);
  for (int g = 0; g < 3; ++g) {
    const double xa = rule.nodes[(g + 1) % 3], xb = rule.nodes[(g + 2) % 3];
    const double scale = eta[g] / ((rule.nodes[g] - xa) * (rule.nodes[g] - xb));
    h.c[0] -= scale * xa * xb;
    h.c[1] += scale * (xa + xb);
    h.c[2] -= scale;
  }
  return h;
}

DryFraction dry_fraction(double h, double r) {
  if (r <= 0.0) return {h > 0.0 ? 1.0 : 0.0, 0.0, std::max(h, 0.0)};
  if (h >= r) return {1.0, 0.0, h};
  if (h <= -r) return {0.0, 0.0, 0.0};
  const double u = h / r, s = std::sqrt(1.0 - u * u), angle = std::acos(-u);
  return {(angle + u * s) / std::numbers::pi, 2.0 * s / (std::numbers::pi * r),
          r * (u * angle + s - s * s * s / 3.0) / std::numbers::pi};
}

WaterlineRecovery hermite_waterline_recovery(const UnitCubic& h, double L0, double buoyancy_per_length,
                                             double r) {
  WaterlineRecovery out;
  const double scale = buoyancy_per_length * L0;
  const bool band = r > 0.0;
  // An element wholly below the band (the usual case) loses nothing: its highest point is at
  // an end or an extreme.
  {
    std::array<double, 2> critical{};
    const int n_critical = critical_points(h, critical);
    double highest = std::max(h.value(0.0), h.value(1.0));
    for (int k = 0; k < n_critical; ++k) highest = std::max(highest, h.value(critical[k]));
    if (band ? highest <= -r : highest <= 0.0) return out;
  }
  // Pieces: the element ends and the band edges (the crossings for the sharp law).
  std::array<double, 8> breaks{};
  int n_breaks = 0;
  breaks[n_breaks++] = 0.0;
  breaks[n_breaks++] = 1.0;
  const UnitRoots upper = cubic_roots_in_unit(shifted(h, r));
  for (int k = 0; k < upper.count; ++k) breaks[n_breaks++] = upper.xi[k];
  out.crossings = upper.count;
  if (band) {
    const UnitRoots lower = cubic_roots_in_unit(shifted(h, -r));
    for (int k = 0; k < lower.count; ++k) breaks[n_breaks++] = lower.xi[k];
    out.crossings += lower.count;
  }
  std::sort(breaks.begin(), breaks.begin() + n_breaks);

  const math::GaussRule six = math::gauss_legendre_unit(6);
  const double gauss2 = 0.5 / std::sqrt(3.0);
  for (int k = 0; k + 1 < n_breaks; ++k) {
    const double a = breaks[k], b = breaks[k + 1];
    if (!(b > a)) continue;
    const double h_mid = h.value(0.5 * (a + b));
    const bool dry = band ? h_mid >= r : h_mid > 0.0;
    const bool wet = band ? h_mid <= -r : h_mid <= 0.0;
    if (wet) continue;
    if (dry) {
      // Two Gauss points integrate the cubic shapes and the cubic height exactly.
      for (const double sign : {-1.0, 1.0}) {
        const double xi = 0.5 * (a + b) + sign * gauss2 * (b - a), w = 0.5 * (b - a);
        out.load += scale * w * shapes(xi, L0);
        out.energy += scale * w * h.value(xi);
        out.dry_length += L0 * w;
      }
      continue;
    }
    // A band piece: composite six-point Gauss rules on kBandPieces parts of a parameter that
    // clusters the points at the band edges among its ends (xi = a + (b - a)(1 - cos phi)):
    // there D - 1 or D behaves as (distance)^(3/2), in phi as phi^3, smooth.
    const bool edge_a = a > 0.0, edge_b = b < 1.0;
    for (int part = 0; part < kBandPieces; ++part)
      for (std::size_t g = 0; g < six.size(); ++g) {
        const double t = (part + six.nodes[g]) / kBandPieces, wt = six.weights[g] / kBandPieces;
        double xi = 0.0, w = 0.0;  // the point and its weight d xi
        if (edge_a && edge_b) {
          const double phi = std::numbers::pi * t;
          xi = a + 0.5 * (b - a) * (1.0 - std::cos(phi));
          w = wt * std::numbers::pi * 0.5 * (b - a) * std::sin(phi);
        } else if (edge_a || edge_b) {
          const double phi = 0.5 * std::numbers::pi * t;
          const double from_edge = (b - a) * (1.0 - std::cos(phi));
          xi = edge_a ? a + from_edge : b - from_edge;
          w = wt * 0.5 * std::numbers::pi * (b - a) * std::sin(phi);
        } else {
          xi = a + (b - a) * t;
          w = wt * (b - a);
        }
        const DryFraction d = dry_fraction(h.value(xi), r);
        const Eigen::Vector4d n = shapes(xi, L0);
        out.load += scale * w * d.fraction * n;
        out.stiffness += (scale * w * d.slope) * (n * n.transpose());
        out.energy += scale * w * d.integral;
        out.dry_length += L0 * w * d.fraction;
      }
  }
  if (!band) {
    // The sharp waterline: the crossings' rates rho g A L0 N N^T / |z'| (spec), half at an end.
    for (int k = 0; k < upper.count; ++k) {
      const double xi = upper.xi[k], slope = std::abs(h.slope(xi));
      if (!(slope > 0.0)) continue;
      const double weight = (xi == 0.0 || xi == 1.0) ? 0.5 : 1.0;
      const Eigen::Vector4d n = shapes(xi, L0);
      out.stiffness += (weight * scale / slope) * (n * n.transpose());
    }
  }
  return out;
}

}  // namespace cabledyn::line
