// Linear (Airy) waves: one regular wave or a sum of components. spec: "Waves".
//
// For a component of amplitude a, angular frequency omega, phase phi and heading beta (the
// direction of travel, from +x toward +y) with wavenumber k from omega^2 = g k tanh(kh)
// (env/dispersion.hpp), theta = k (x cos beta + y sin beta) - omega t + phi and
//   eta   = a cos(theta)
//   u_h   =  a omega   cosh k(z'+h)/sinh kh cos(theta)   along (cos beta, sin beta, 0)
//   u_z   =  a omega   sinh k(z'+h)/sinh kh sin(theta)
//   du_h  =  a omega^2 cosh k(z'+h)/sinh kh sin(theta)   (time derivative at a fixed point)
//   du_z  = -a omega^2 sinh k(z'+h)/sinh kh cos(theta)
//   p_d/rho = g a cosh k(z'+h)/cosh kh cos(theta)         (linear dynamic pressure)
// A regular wave of height H and period T is one component, a = H/2, omega = 2 pi/T, phi = 0.
// Irregular seas sum components: the total elevation (plus an optional mean level) is summed
// first, and one Wheeler mapping against that total (env/wheeler.hpp) gives the z' at which
// every component is evaluated. Points above the instantaneous surface get zero kinematics;
// points below the seabed get the seabed values. The ratios are evaluated in exponential form,
// e.g. sinh k(z'+h)/sinh kh = (e^{k z'} - e^{-k(z'+2h)}) / (1 - e^{-2kh}), which neither
// overflows in deep water nor loses the exact zero of u_z at the bed.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/env/wave_field.hpp"
#include "cabledyn_core/env/wheeler.hpp"

namespace cabledyn::env {

/// One linear wave component (a row of a component table).
struct WaveComponent {
  double amplitude{0.0};  ///< a, m; finite, >= 0
  double omega{0.0};      ///< angular frequency, rad/s; finite, > 0
  double phase{0.0};      ///< phi, rad; finite
  double heading{0.0};    ///< beta, rad: direction of travel from +x toward +y; finite
};

/// A sum of linear wave components over a flat seabed at z = -depth.
class LinearWaveField final : public WaveField {
 public:
  /// Throws InputError naming the component (1-based) and quantity for a non-finite or
  /// out-of-range value, and naming depth or gravity unless they are finite and > 0.
  /// A single component whose amplitude reaches the depth (a >= h) is refused with an
  /// InputError: its trough would reach the seabed. mean_level (m) is a constant elevation
  /// offset (the omega = 0 term of a reduced record), ramped like the amplitudes.
  LinearWaveField(std::vector<WaveComponent> components, double depth, double gravity,
                  Stretching stretching = Stretching::kWheeler, double mean_level = 0.0);

  /// The regular Airy wave of height H (m), period T (s) and heading beta (rad).
  static LinearWaveField regular(double height, double period, double heading, double depth,
                                 double gravity, Stretching stretching = Stretching::kWheeler);

  WaveSample sample(const Eigen::Vector3d& x, double t, double amplitude_scale) const override;
  double elevation(double x, double y, double t) const override;
  double depth() const override { return depth_; }

  /// The unit-scale linear kinematics at horizontal position (x, y), time t, evaluated at the
  /// mapped coordinate z_mapped (m, clamped into [-h, 0] only if clamp is true), with no
  /// wet/dry decision: the profile formulas above as written. surface_z is the unscaled
  /// elevation. Used by sample() and by tests of the field equations.
  WaveSample evaluate_at_mapped(double x, double y, double z_mapped, double t) const;

  std::span<const WaveComponent> components() const noexcept { return components_; }
  /// Wavenumber k_i (rad/m) of component i (0-based).
  double wavenumber(std::size_t i) const { return terms_[i].k; }
  double gravity() const noexcept { return gravity_; }
  double mean_level() const noexcept { return mean_level_; }
  Stretching stretching() const noexcept { return stretching_; }

 private:
  // Per-component constants, precomputed so that a sample does only one sine/cosine pair and
  // one exponential per component (two for kh > 700).
  struct Term {
    double amplitude, omega, phase, k, kx, ky, cos_heading, sin_heading;
    double a_omega, a_omega2, g_amplitude;  // a omega, a omega^2, g a
    double exp_minus_2kh;       // e^{-2kh}
    double exp_minus_kh;        // e^{-kh}
    double inv_sinh_factor;     // 1 / (1 - e^{-2kh})
    double inv_cosh_factor;     // 1 / (1 + e^{-2kh})
    bool one_exponential;       // kh <= 700: e^{-kh} is a normal double
  };
  // Running sums of one sample's kinematics.
  struct KinematicSums {
    double uh_x{0.0}, uh_y{0.0}, uz{0.0}, ah_x{0.0}, ah_y{0.0}, az{0.0}, pd{0.0};
  };
  // Phases held on the stack per chunk of components (2 x 16 KB).
  static constexpr std::size_t kPhaseChunk = 2048;

  // cos and sin of theta_i for components [first, first + count); returns eta plus their
  // elevations, added in component order.
  double phases(std::size_t first, std::size_t count, double x, double y, double t, double eta,
                double* cos_theta, double* sin_theta) const;
  // Adds the kinematics of components [first, first + count) at z' to sums.
  void accumulate(std::size_t first, std::size_t count, double z_mapped, const double* cos_theta,
                  const double* sin_theta, KinematicSums& sums) const;
  static WaveSample finish(const KinematicSums& sums, double eta);

  std::vector<WaveComponent> components_;
  std::vector<Term> terms_;
  double depth_{0.0};
  double gravity_{0.0};
  Stretching stretching_{Stretching::kWheeler};
  double mean_level_{0.0};
};

}  // namespace cabledyn::env
