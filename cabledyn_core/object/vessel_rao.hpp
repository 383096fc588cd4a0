// A vessel's motion as the linear response to the deck sea through a displacement RAO table
// (option vesselRAO). spec: "Prescribed vessel motion" (RAO paragraph); docs/bodies_vessels.md.
//
// The table holds, per heading block, rows of period and six complex RAOs H_j = A_j e^{-i P_j}
// (surge, sway, heave in m/m; roll, pitch, yaw in rad/m here, the file's deg/m converted; P_j
// the phase lag behind the crest at vesselRef). H is interpolated linearly in period and in
// heading; a period outside the table takes the nearest; headings are taken modulo 360 deg and
// one outside [first, last] tabulated heading (e.g. 350 in a 0-345 table) is refused, never
// interpolated across the wrap. For components a_i, omega_i, phase phi_i, heading beta_i,
//   xi_j(t) = r(t) sum_i a_i Re(H_j(omega_i, beta_i) e^{i(omega_i t - eps_i)}),
//   eps_i = k_i (x_r cos beta_i + y_r sin beta_i) + phi_i,
// with r(t) the rampTime factor; velocities and accelerations are its exact derivatives.
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/env/ramp.hpp"
#include "cabledyn_core/object/rigid_motion.hpp"

namespace cabledyn::object {

using RaoValues = std::array<std::complex<double>, 6>;

/// One HEADING block: the heading (deg, as written) and per period the six complex RAOs.
struct RaoBlock {
  double heading_deg{0.0};
  std::vector<double> periods;  ///< s, strictly increasing
  std::vector<RaoValues> values;
  int line{0};
};

class RaoTable {
 public:
  /// Throws InputError (label, block line) for no block, an empty block, blocks with different
  /// periods, periods not strictly increasing or not positive, headings outside [0, 360] or
  /// not strictly increasing, or a non-finite value.
  explicit RaoTable(std::vector<RaoBlock> blocks, std::string label = "vesselRAO");
  /// The interpolated RAOs at a period (s) and heading (deg, any real). Throws InputError for
  /// a heading outside the tabulated span after reduction modulo 360.
  RaoValues at(double period, double heading_deg) const;

 private:
  RaoValues at_block(const RaoBlock& block, double period) const;
  std::vector<RaoBlock> blocks_;
  std::string label_;
};

/// One wave component as the RAO response needs it.
struct RaoWave {
  double amplitude{0.0};  ///< a_i, m
  double omega{0.0};      ///< rad/s
  double phase{0.0};      ///< phi_i, rad
  double heading{0.0};    ///< beta_i, rad (direction of travel)
  double wavenumber{0.0}; ///< k_i, rad/m
};

class RaoVesselMotion final : public RigidMotionSource {
 public:
  /// reference = vesselRef (m): the rotation centre and RAO origin.
  RaoVesselMotion(const RaoTable& table, const std::vector<RaoWave>& waves, const Eigen::Vector3d& reference,
                  env::Ramp ramp);
  RigidMotion at(double t) const override;
  /// The six DOF displacements (m, rad), their rates and second rates at t.
  void dofs(double t, Eigen::Matrix<double, 6, 1>& xi, Eigen::Matrix<double, 6, 1>& xi_dot,
            Eigen::Matrix<double, 6, 1>& xi_ddot) const;

 private:
  struct Term {
    double amplitude, omega, epsilon;
    RaoValues rao;
  };
  std::vector<Term> terms_;
  Eigen::Vector3d reference_;
  env::Ramp ramp_;
};

}  // namespace cabledyn::object
