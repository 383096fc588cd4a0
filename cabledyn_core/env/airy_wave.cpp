#include "cabledyn_core/env/airy_wave.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/env/dispersion.hpp"
#include "cabledyn_core/env/vector_math.hpp"

namespace cabledyn::env {
namespace {

// Components with kh above this take both depth exponentials as written (e^{-kh} would not be
// a normal double); in 30 m of water that is waves shorter than about 0.27 m.
constexpr double kOneExponentialLimit = 700.0;

}  // namespace

LinearWaveField::LinearWaveField(std::vector<WaveComponent> components, double depth,
                                 double gravity, Stretching stretching, double mean_level)
    : components_(std::move(components)),
      depth_(depth),
      gravity_(gravity),
      stretching_(stretching),
      mean_level_(mean_level) {
  require_positive(depth, "linear wave field", "water depth");
  require_positive(gravity, "linear wave field", "gravity");
  require_finite(mean_level, "linear wave field", "mean level");
  terms_.reserve(components_.size());
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const WaveComponent& c = components_[i];
    const std::string object = "wave component " + std::to_string(i + 1);
    require_non_negative(c.amplitude, object, "amplitude");
    require_positive(c.omega, object, "angular frequency");
    require_finite(c.phase, object, "phase");
    require_finite(c.heading, object, "heading");
    Term term{};
    term.amplitude = c.amplitude;
    term.omega = c.omega;
    term.phase = c.phase;
    term.k = solve_wavenumber(c.omega, depth, gravity);
    term.cos_heading = std::cos(c.heading);
    term.sin_heading = std::sin(c.heading);
    term.kx = term.k * term.cos_heading;
    term.ky = term.k * term.sin_heading;
    term.exp_minus_2kh = std::exp(-2.0 * term.k * depth);
    term.exp_minus_kh = std::exp(-term.k * depth);
    term.one_exponential = term.k * depth <= kOneExponentialLimit;
    term.a_omega = c.amplitude * c.omega;
    term.a_omega2 = term.a_omega * c.omega;
    term.g_amplitude = gravity * c.amplitude;
    term.inv_sinh_factor = -1.0 / std::expm1(-2.0 * term.k * depth);
    term.inv_cosh_factor = 1.0 / (1.0 + term.exp_minus_2kh);
    terms_.push_back(term);
  }
  if (components_.size() == 1 && !(components_[0].amplitude + std::abs(mean_level) < depth))
    throw InputError("regular wave", "amplitude H/2",
                     "must be smaller than the water depth " + format_value(depth) +
                         " m (the trough would reach the seabed)",
                     format_value(components_[0].amplitude));
}

LinearWaveField LinearWaveField::regular(double height, double period, double heading,
                                         double depth, double gravity, Stretching stretching) {
  require_positive(height, "regular wave", "height H");
  require_positive(period, "regular wave", "period T");
  require_finite(heading, "regular wave", "direction");
  return LinearWaveField({WaveComponent{0.5 * height, 2.0 * std::numbers::pi / period, 0.0, heading}},
                         depth, gravity, stretching);
}

double LinearWaveField::elevation(double x, double y, double t) const {
  std::array<double, kPhaseChunk> cos_theta, sin_theta;
  double eta = mean_level_;
  for (std::size_t first = 0; first < terms_.size(); first += kPhaseChunk)
    eta = phases(first, std::min(kPhaseChunk, terms_.size() - first), x, y, t, eta, cos_theta.data(),
                 sin_theta.data());
  return eta;
}

void LinearWaveField::accumulate(std::size_t first, std::size_t count, double z_mapped,
                                 const double* cos_theta, const double* sin_theta,
                                 KinematicSums& sums) const {
  // The depth exponentials of a block of components at once (env/vector_math.hpp).
  constexpr std::size_t kBlock = 64;
  std::array<double, kBlock> decay;
  for (std::size_t j = 0; j < count; ++j) {
    if (j % kBlock == 0) {
      const std::size_t n = std::min(kBlock, count - j);
      for (std::size_t i = 0; i < n; ++i) decay[i] = -terms_[first + j + i].k * (z_mapped + depth_);
      exp_all(decay.data(), decay.data(), n);
    }
    const Term& term = terms_[first + j];
    double rising = 0.0, falling = 0.0;
    if (term.one_exponential) {
      // With s = z' + h >= 0 and E = e^{-k s}: e^{k z'} = e^{-kh} / E, e^{-k(z'+2h)} = e^{-kh} E,
      // one exponential instead of two; at the bed E = 1, both are e^{-kh} and u_z = 0 exactly.
      const double e = decay[j % kBlock];
      rising = term.exp_minus_kh / e;
      falling = term.exp_minus_kh * e;
    } else {
      // e^{-kh} is not a normal double: both exponentials as written (equal at the bed).
      rising = std::exp(term.k * z_mapped);
      falling = std::exp(-term.k * (z_mapped + 2.0 * depth_));
    }
    const double cosh_over_sinh = (rising + falling) * term.inv_sinh_factor;
    const double sinh_over_sinh = (rising - falling) * term.inv_sinh_factor;
    const double cosh_over_cosh = (rising + falling) * term.inv_cosh_factor;
    const double horizontal = term.a_omega * cosh_over_sinh * cos_theta[j];
    const double horizontal_rate = term.a_omega2 * cosh_over_sinh * sin_theta[j];
    sums.uh_x += horizontal * term.cos_heading;
    sums.uh_y += horizontal * term.sin_heading;
    sums.uz += term.a_omega * sinh_over_sinh * sin_theta[j];
    sums.ah_x += horizontal_rate * term.cos_heading;
    sums.ah_y += horizontal_rate * term.sin_heading;
    sums.az -= term.a_omega2 * sinh_over_sinh * cos_theta[j];
    sums.pd += term.g_amplitude * cosh_over_cosh * cos_theta[j];
  }
}

double LinearWaveField::phases(std::size_t first, std::size_t count, double x, double y, double t,
                               double eta, double* cos_theta, double* sin_theta) const {
  // The phases of a block of components, then their cos and sin at once (env/vector_math.hpp).
  constexpr std::size_t kBlock = 64;
  std::array<double, kBlock> theta;
  for (std::size_t j = 0; j < count; j += kBlock) {
    const std::size_t n = std::min(kBlock, count - j);
    for (std::size_t i = 0; i < n; ++i) {
      const Term& term = terms_[first + j + i];
      theta[i] = term.kx * x + term.ky * y - term.omega * t + term.phase;
    }
    cos_sin(theta.data(), cos_theta + j, sin_theta + j, n);
  }
  for (std::size_t j = 0; j < count; ++j) eta += terms_[first + j].amplitude * cos_theta[j];
  return eta;
}

WaveSample LinearWaveField::finish(const KinematicSums& sums, double eta) {
  WaveSample out;
  out.velocity = Eigen::Vector3d(sums.uh_x, sums.uh_y, sums.uz);
  out.acceleration = Eigen::Vector3d(sums.ah_x, sums.ah_y, sums.az);
  out.dynamic_pressure = sums.pd;
  out.surface_z = eta;
  out.wet = true;
  return out;
}

WaveSample LinearWaveField::evaluate_at_mapped(double x, double y, double z_mapped,
                                               double t) const {
  // Phases in stack chunks: nothing is allocated, whatever the component count.
  std::array<double, kPhaseChunk> cos_theta, sin_theta;
  KinematicSums sums;
  double eta = mean_level_;
  for (std::size_t first = 0; first < terms_.size(); first += kPhaseChunk) {
    const std::size_t count = std::min(kPhaseChunk, terms_.size() - first);
    eta = phases(first, count, x, y, t, eta, cos_theta.data(), sin_theta.data());
    accumulate(first, count, z_mapped, cos_theta.data(), sin_theta.data(), sums);
  }
  return finish(sums, eta);
}

WaveSample LinearWaveField::sample(const Eigen::Vector3d& x, double t,
                                   double amplitude_scale) const {
  // Total elevation first: the wet/dry decision and the one Wheeler mapping use it. A sea of
  // at most one chunk keeps the phases of this pass for the kinematics (one sin/cos per
  // component and sample); a larger one evaluates them again, chunk by chunk.
  std::array<double, kPhaseChunk> cos_theta, sin_theta;
  const bool one_chunk = terms_.size() <= kPhaseChunk;
  const double unscaled =
      one_chunk ? phases(0, terms_.size(), x.x(), x.y(), t, mean_level_, cos_theta.data(), sin_theta.data())
                : elevation(x.x(), x.y(), t);
  const double eta = amplitude_scale * unscaled;
  // The mapping (and the check that the trough stays above the bed, made for every point
  // since the whole column is then undefined) is made in both modes; without stretching the
  // point keeps its own elevation.
  const double stretched = wheeler_stretch(x.z(), eta, depth_);
  if (x.z() > eta) {
    WaveSample dry;
    dry.surface_z = eta;
    return dry;
  }
  const double z_mapped =
      stretching_ == Stretching::kWheeler ? std::clamp(stretched, -depth_, 0.0)
                                          : std::max(x.z(), -depth_);
  if (!one_chunk) {
    WaveSample out = evaluate_at_mapped(x.x(), x.y(), z_mapped, t);
    out.surface_z = eta;
    return out;
  }
  KinematicSums sums;
  accumulate(0, terms_.size(), z_mapped, cos_theta.data(), sin_theta.data(), sums);
  return finish(sums, eta);
}

}  // namespace cabledyn::env
