#include "cabledyn_core/object/vessel_rao.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/euler_angles.hpp"

namespace cabledyn::object {
namespace {

RaoValues blend(const RaoValues& a, const RaoValues& b, double w) {
  RaoValues out;
  for (int j = 0; j < 6; ++j) out[j] = (1.0 - w) * a[j] + w * b[j];
  return out;
}

// Second time derivative of the half-cosine ramp (env/ramp.hpp): (pi/Tr)^2 / 2 cos(pi t/Tr).
double ramp_second_rate(const env::Ramp& ramp, double t) {
  const double tr = ramp.duration();
  if (tr <= 0.0 || t <= 0.0 || t >= tr) return 0.0;
  const double w = std::numbers::pi / tr;
  return 0.5 * w * w * std::cos(w * t);
}

}  // namespace

RaoTable::RaoTable(std::vector<RaoBlock> blocks, std::string label) : blocks_(std::move(blocks)), label_(std::move(label)) {
  if (blocks_.empty()) throw InputError(label_, "", "has no HEADING block");
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const RaoBlock& block = blocks_[b];
    const std::string where = "HEADING " + format_value(block.heading_deg) + " (line " + std::to_string(block.line) + ")";
    if (!std::isfinite(block.heading_deg) || block.heading_deg < 0.0 || block.heading_deg > 360.0)
      throw InputError(label_, where, "heading must lie in [0, 360] deg", format_value(block.heading_deg));
    if (b > 0 && !(block.heading_deg > blocks_[b - 1].heading_deg))
      throw InputError(label_, where, "headings must increase strictly from block to block");
    if (block.periods.empty() || block.periods.size() != block.values.size())
      throw InputError(label_, where, "has no period rows");
    if (block.periods != blocks_.front().periods)
      throw InputError(label_, where, "must list the same periods as the first block");
    for (std::size_t k = 0; k < block.periods.size(); ++k) {
      if (!(block.periods[k] > 0.0) || !std::isfinite(block.periods[k]))
        throw InputError(label_, where, "periods must be finite and > 0", format_value(block.periods[k]));
      if (k > 0 && !(block.periods[k] > block.periods[k - 1]))
        throw InputError(label_, where, "periods must increase strictly", format_value(block.periods[k]));
      for (const std::complex<double>& value : block.values[k])
        if (!std::isfinite(value.real()) || !std::isfinite(value.imag()))
          throw InputError(label_, where, "has a non-finite RAO value");
    }
  }
}

RaoValues RaoTable::at_block(const RaoBlock& block, double period) const {
  const std::vector<double>& p = block.periods;
  if (period <= p.front()) return block.values.front();
  if (period >= p.back()) return block.values.back();
  const std::size_t k1 = static_cast<std::size_t>(std::upper_bound(p.begin(), p.end(), period) - p.begin());
  const double w = (period - p[k1 - 1]) / (p[k1] - p[k1 - 1]);
  return blend(block.values[k1 - 1], block.values[k1], w);
}

RaoValues RaoTable::at(double period, double heading_deg) const {
  double h = std::fmod(heading_deg, 360.0);
  if (h < 0.0) h += 360.0;
  const double first = blocks_.front().heading_deg, last = blocks_.back().heading_deg;
  const double tolerance = 1e-9 * 360.0;
  if (h < first - tolerance && h + 360.0 <= last + tolerance) h += 360.0;  // a table reaching 360
  if (h < first - tolerance || h > last + tolerance)
    throw InputError(label_, "heading", "lies outside the tabulated headings [" + format_value(first) + ", " +
                                            format_value(last) + "] deg (no interpolation across the wrap)",
                     format_value(heading_deg));
  h = std::clamp(h, first, last);
  if (blocks_.size() == 1) return at_block(blocks_.front(), period);
  std::size_t b1 = 1;
  while (b1 + 1 < blocks_.size() && blocks_[b1].heading_deg < h) ++b1;
  const RaoBlock &lo = blocks_[b1 - 1], &hi = blocks_[b1];
  const double w = std::clamp((h - lo.heading_deg) / (hi.heading_deg - lo.heading_deg), 0.0, 1.0);
  return blend(at_block(lo, period), at_block(hi, period), w);
}

RaoVesselMotion::RaoVesselMotion(const RaoTable& table, const std::vector<RaoWave>& waves,
                                 const Eigen::Vector3d& reference, env::Ramp ramp)
    : reference_(reference), ramp_(ramp) {
  for (const RaoWave& wave : waves) {
    if (wave.amplitude == 0.0) continue;
    const double epsilon =
        wave.wavenumber * (reference.x() * std::cos(wave.heading) + reference.y() * std::sin(wave.heading)) + wave.phase;
    const double period = 2 * std::numbers::pi / wave.omega;
    terms_.push_back({wave.amplitude, wave.omega, epsilon, table.at(period, math::radians_to_degrees(wave.heading))});
  }
}

void RaoVesselMotion::dofs(double t, Eigen::Matrix<double, 6, 1>& xi, Eigen::Matrix<double, 6, 1>& xi_dot,
                           Eigen::Matrix<double, 6, 1>& xi_ddot) const {
  Eigen::Matrix<double, 6, 1> s = Eigen::Matrix<double, 6, 1>::Zero(), sd = s, sdd = s;
  for (const Term& term : terms_) {
    const std::complex<double> e = std::polar(term.amplitude, term.omega * t - term.epsilon);
    for (int j = 0; j < 6; ++j) {
      const std::complex<double> z = term.rao[j] * e;
      s[j] += z.real();
      sd[j] -= term.omega * z.imag();              // Re(i omega z)
      sdd[j] -= term.omega * term.omega * z.real();  // Re(-omega^2 z)
    }
  }
  const double r = ramp_.value(t), rd = ramp_.rate(t), rdd = ramp_second_rate(ramp_, t);
  xi = r * s;
  xi_dot = rd * s + r * sd;
  xi_ddot = rdd * s + 2 * rd * sd + r * sdd;
}

RigidMotion RaoVesselMotion::at(double t) const {
  Eigen::Matrix<double, 6, 1> xi, xd, xdd;
  dofs(t, xi, xd, xdd);
  const math::AttitudeKinematics attitude = math::vessel_kinematics(
      {xi[3], xi[4], xi[5]}, {xd[3], xd[4], xd[5]}, {xdd[3], xdd[4], xdd[5]});
  RigidMotion m;
  m.position = reference_ + xi.head<3>();
  m.velocity = xd.head<3>();
  m.acceleration = xdd.head<3>();
  m.rotation = attitude.R_global_body;
  m.omega = attitude.omega_global;
  m.alpha = attitude.alpha_global;
  return m;
}

}  // namespace cabledyn::object
