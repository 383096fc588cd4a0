#include "cabledyn_core/line/tension_element.hpp"

#include <cmath>

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::line {

TensionElementForces evaluate_tension_element(const TensionElementParams& params,
                                              CompressionLaw law, const Vec6& q,
                                              const Vec6& v) {
  const double L0 = params.unstretched_length;
  const Eigen::Vector3d delta = q.segment<3>(3) - q.segment<3>(0);
  const double length = delta.norm();
  if (!(length > 1e-12 * L0))
    throw AdmissibilityError("tension element", "chord length",
                             "is zero: the two nodes coincide", format_value(length));

  TensionElementForces out;
  out.length = length;
  out.tangent = delta / length;
  out.strain = length / L0 - 1.0;
  const Eigen::Vector3d& t = out.tangent;

  const double ea_active =
      out.strain >= 0.0 ? params.axial_stiffness : law.stiffness_factor * params.axial_stiffness;
  out.elastic_tension = ea_active * out.strain;

  const Eigen::Vector3d dv = v.segment<3>(3) - v.segment<3>(0);
  const double damping_rate = params.axial_damping / L0;  // BA / L0
  // BA times the strain rate d(l/L0)/dt = (l' - (l/L0) L0') / L0: a length paid out at constant
  // strain carries no damping tension. L0' = 0 gives MoorDyn's BA/L0 t.(v_b - v_a).
  const double length_rate = params.unstretched_length_rate;
  out.damping_tension = damping_rate * (t.dot(dv) - out.strain * length_rate - length_rate);

  const double N = out.tension();
  const Eigen::Vector3d force_b = N * t;
  out.internal_force.segment<3>(0) = -force_b;
  out.internal_force.segment<3>(3) = force_b;

  // d(N t)/d r_b = (EA/L0 - BA L0'/L0^2) t t^T + (BA/(L0 l)) t dv^T P + (N/l) P,
  // with P = I - t t^T.
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - t * t.transpose();
  const Eigen::Matrix3d B = (ea_active / L0 - damping_rate * length_rate / L0) * t * t.transpose() +
                            (damping_rate / length) * t * (dv.transpose() * P) +
                            (N / length) * P;
  out.stiffness.block<3, 3>(0, 0) = B;
  out.stiffness.block<3, 3>(0, 3) = -B;
  out.stiffness.block<3, 3>(3, 0) = -B;
  out.stiffness.block<3, 3>(3, 3) = B;

  const Eigen::Matrix3d C = damping_rate * t * t.transpose();
  out.damping.block<3, 3>(0, 0) = C;
  out.damping.block<3, 3>(0, 3) = -C;
  out.damping.block<3, 3>(3, 0) = -C;
  out.damping.block<3, 3>(3, 3) = C;
  return out;
}

Mat6 tension_element_mass(const TensionElementParams& params) {
  const double m = params.mass_per_length * params.unstretched_length / 6.0;
  Mat6 mass = Mat6::Zero();
  for (int k = 0; k < 3; ++k) {
    mass(k, k) = 2.0 * m;
    mass(k + 3, k + 3) = 2.0 * m;
    mass(k, k + 3) = m;
    mass(k + 3, k) = m;
  }
  return mass;
}

double tension_element_energy(const TensionElementParams& params, CompressionLaw law,
                              const Vec6& q) {
  const double L0 = params.unstretched_length;
  const double strain = (q.segment<3>(3) - q.segment<3>(0)).norm() / L0 - 1.0;
  const double ea = strain >= 0.0 ? params.axial_stiffness
                                  : law.stiffness_factor * params.axial_stiffness;
  return 0.5 * ea * L0 * strain * strain;
}

double resolve_axial_damping(double ba_input, double unstretched_length,
                             double axial_stiffness, double mass_per_length) {
  if (ba_input >= 0.0) return ba_input;
  const double zeta = -ba_input;
  return zeta * unstretched_length * std::sqrt(axial_stiffness * mass_per_length);
}

}  // namespace cabledyn::line
