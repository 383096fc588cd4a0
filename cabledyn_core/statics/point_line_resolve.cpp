#include "cabledyn_core/statics/point_line_resolve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/band_lu.hpp"

namespace cabledyn::statics {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
constexpr double kArmijo = 1e-4;
constexpr double kCompressionBand = 1e-6;
constexpr int kWarmIterations = 40;
constexpr int kBacktracks = 30;

void sample(const line::TensionLine& line, const env::FluidField* current, const Eigen::VectorXd& q,
            std::vector<env::FluidSample>& samples) {
  samples.assign(line.node_count(), env::FluidSample{});
  if (current) line.sample_fluid(*current, q, 0.0, samples);
}

line::EvaluationOptions options_for(const env::FluidField* current, line::CompressionLaw law) {
  line::EvaluationOptions options;
  options.law = law;
  options.hydrodynamics = current != nullptr;
  return options;  // no friction: the warm re-solve is used only where statics has none
}

bool all_in_tension(const line::TensionLine& line, const Eigen::VectorXd& q) {
  for (int e = 0; e < line.element_count(); ++e) {
    const double length = (q.segment<3>(3 * e + 3) - q.segment<3>(3 * e)).norm();
    if (length / line.elements()[e].params.unstretched_length - 1.0 < -kCompressionBand) return false;
  }
  return true;
}

// Newton with the ends held, from q (ends already in place). True when converged to the
// static test of the line (1e-8 of the largest nodal load, or the round-off floor).
bool warm_newton(const line::TensionLine& line, const env::FluidField* current, Eigen::VectorXd& q) {
  const std::vector<int> map = line.interior_dofs_map();
  const int free = line.dof_count() - 6;
  const int width = line.bandwidth(map);
  math::BandMatrix tangent(free, width, width);
  math::BandLu lu(free, width, width);
  Eigen::VectorXd residual(line.dof_count());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(line.dof_count());
  std::vector<env::FluidSample> samples;
  const line::EvaluationOptions options = options_for(current, line::CompressionLaw::two_sided());
  double max_axial = 0.0, max_length = 0.0;
  for (const auto& element : line.elements()) {
    max_axial = std::max(max_axial, element.params.axial_stiffness / element.params.unstretched_length);
    max_length = std::max(max_length, element.params.unstretched_length);
  }
  const double scale = 0.5 * std::max(line.largest_element_weight(), 1e-300);
  const auto evaluate = [&](const Eigen::VectorXd& x, bool with_tangent) {
    sample(line, current, x, samples);
    line.evaluate({x, zero, zero}, samples, options, residual, with_tangent ? &tangent : nullptr, map,
                  {0.0, 1.0, 0.0}, {});
    return residual.segment(3, free).lpNorm<Eigen::Infinity>();
  };
  double norm = evaluate(q, true);
  for (int iteration = 0; iteration < kWarmIterations; ++iteration) {
    const double floor = 16.0 * kEpsilon * max_axial * std::max(q.lpNorm<Eigen::Infinity>(), max_length);
    // Tighter than the line's own 1e-8: the points balance to 1e-9 of the line forces.
    if (norm <= std::max(1e-10 * scale, floor)) return true;
    if (!lu.factorize(tangent).ok) return false;
    Eigen::VectorXd delta = -residual.segment(3, free);
    lu.solve_in_place(delta);
    const double merit = 0.5 * residual.segment(3, free).squaredNorm();
    double step = 1.0;
    bool accepted = false;
    Eigen::VectorXd trial = q;
    for (int backtrack = 0; backtrack <= kBacktracks; ++backtrack) {
      trial.segment(3, free) = q.segment(3, free) + step * delta;
      const double trial_norm = evaluate(trial, false);
      const double trial_merit = 0.5 * residual.segment(3, free).squaredNorm();
      if (std::isfinite(trial_merit) && trial_merit <= (1.0 - 2.0 * kArmijo * step) * merit) {
        q = trial;
        norm = trial_norm;
        accepted = true;
        break;
      }
      step *= 0.5;
    }
    if (!accepted) return norm <= 1e3 * floor;  // stalled inside the round-off band
    norm = evaluate(q, true);
  }
  return false;
}

}  // namespace

Eigen::VectorXd carry_onto_chord(const Eigen::VectorXd& q, const Eigen::Vector3d& end_a,
                                 const Eigen::Vector3d& end_b) {
  const int n = static_cast<int>(q.size() / 3);
  const Eigen::Vector3d old_a = q.segment<3>(0);
  const Eigen::Vector3d old_chord = q.segment<3>(3 * (n - 1)) - old_a;
  const Eigen::Vector3d new_chord = end_b - end_a;
  Eigen::VectorXd out(q.size());
  const double old_length = old_chord.norm(), new_length = new_chord.norm();
  if (old_length == 0.0 || new_length == 0.0) {
    for (int i = 0; i < n; ++i) out.segment<3>(3 * i) = end_a + (q.segment<3>(3 * i) - old_a);
    out.segment<3>(3 * (n - 1)) = end_b;
    return out;
  }
  const Eigen::Vector3d t0 = old_chord / old_length, t1 = new_chord / new_length;
  // Smallest rotation t0 -> t1 (Rodrigues); antiparallel chords turn about any normal.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d axis = t0.cross(t1);
  const double s = axis.norm(), c = t0.dot(t1);
  if (s > 1e-12) {
    Eigen::Matrix3d k;
    k << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
    rotation += k + k * k * ((1.0 - c) / (s * s));
  } else if (c < 0.0) {
    Eigen::Vector3d normal = t0.unitOrthogonal();
    rotation = 2.0 * normal * normal.transpose() - Eigen::Matrix3d::Identity();
  }
  const double stretch = new_length / old_length;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d turned = rotation * (q.segment<3>(3 * i) - old_a);
    const double along = t1.dot(turned);
    out.segment<3>(3 * i) = end_a + turned + (stretch - 1.0) * along * t1;
  }
  out.segment<3>(0) = end_a;
  out.segment<3>(3 * (n - 1)) = end_b;
  return out;
}

std::optional<Matrix6> condense_onto_ends(const math::BandMatrix& full) {
  const int n = full.size();
  const int free = n - 6;
  const int width = std::max(full.kl(), full.ku());
  const std::array<int, 6> ends{0, 1, 2, n - 3, n - 2, n - 1};
  const auto entry = [&](int i, int j) { return full.in_band(i, j) ? full.get(i, j) : 0.0; };
  Matrix6 result;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) result(r, c) = entry(ends[r], ends[c]);
  if (free <= 0) return result;
  math::BandMatrix interior(free, width, width);
  for (int i = 0; i < free; ++i)
    for (int j = std::max(0, i - width); j <= std::min(free - 1, i + width); ++j)
      interior.set(i, j, entry(i + 3, j + 3));
  math::BandLu lu(free, width, width);
  if (!lu.factorize(interior).ok) return std::nullopt;
  Eigen::MatrixXd y(free, 6);
  for (int c = 0; c < 6; ++c)
    for (int i = 0; i < free; ++i) y(i, c) = entry(i + 3, ends[c]);
  lu.solve_in_place(y);
  if (!y.allFinite()) return std::nullopt;
  for (int r = 0; r < 6; ++r) {
    // S_EF is non-zero only within the band of the end row.
    const int lo = std::max(0, ends[r] - width - 3), hi = std::min(free - 1, ends[r] + width - 3);
    for (int c = 0; c < 6; ++c) {
      double value = result(r, c);
      for (int i = lo; i <= hi; ++i) value -= entry(ends[r], i + 3) * y(i, c);
      result(r, c) = value;
    }
  }
  return result;
}

void line_end_statics_at(const line::TensionLine& line, const env::FluidField* current,
                         LineEndStatics& out) {
  const std::vector<int> all = line.all_dofs_map();
  const int width = line.bandwidth(all);
  const int n = line.dof_count();
  math::BandMatrix tangent(n, width, width);
  Eigen::VectorXd residual(n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  std::vector<env::FluidSample> samples;
  sample(line, current, out.q, samples);
  line.evaluate({out.q, zero, zero}, samples, options_for(current, line::CompressionLaw::tension_only()),
                residual, &tangent, all, {0.0, 1.0, 0.0}, {});
  out.end_force << -residual.segment<3>(0), -residual.segment<3>(n - 3);
  const std::optional<Matrix6> condensed = condense_onto_ends(tangent);
  out.stiffness_valid = condensed.has_value();
  out.stiffness = condensed ? *condensed : Matrix6::Zero();
}

LineEndStatics resolve_line_for_ends(const line::TensionLine& line, const Eigen::VectorXd* previous,
                                     const Eigen::Vector3d& end_a, const Eigen::Vector3d& end_b,
                                     const env::FluidField* current, MessageSink* messages) {
  LineEndStatics out;
  const bool springs_in_current = line.has_friction() && current != nullptr;
  if (previous && previous->size() == line.dof_count() && !springs_in_current) {
    Eigen::VectorXd q = carry_onto_chord(*previous, end_a, end_b);
    try {
      if (warm_newton(line, current, q) && all_in_tension(line, q)) {
        out.q = std::move(q);
        line_end_statics_at(line, current, out);
        return out;
      }
    } catch (const Error&) {
      // An iterate the element cannot evaluate: the cold solve below decides.
    }
  }
  out.cold = true;
  out.cold_result = solve_tension_line_statics(line, end_a, end_b, current, {}, messages);
  out.q = out.cold_result.q;
  line_end_statics_at(line, current, out);
  return out;
}

}  // namespace cabledyn::statics
