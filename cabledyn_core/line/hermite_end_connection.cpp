#include "cabledyn_core/line/hermite_end_connection.hpp"

#include <cmath>

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::line {

RotationalSpring evaluate_rotational_spring(double stiffness, const Eigen::Vector3d& m,
                                            const Eigen::Vector3d& d, const char* name) {
  RotationalSpring out;
  const double length = m.norm();
  if (!(length > 0.0))
    throw AdmissibilityError(name, "rotational spring", "has a vanishing end tangent", format_value(length));
  const Eigen::Vector3d u = m / length;
  const Eigen::Vector3d p = d - u.dot(d) * u;  // d normal to u, |p| = sin theta
  const double sine = p.norm();
  const double cosine = u.dot(d);
  const double theta = std::atan2(sine, cosine);
  if (theta > 3.14159265358979323846 - 1e-6)
    throw AdmissibilityError(name, "rotational spring", "has its end tangent against its reference direction",
                             format_value(theta));
  // f = theta / sin theta and h = f'(theta) / sin theta, by their series near theta = 0.
  double f, h;
  if (theta < 1e-4) {
    const double t2 = theta * theta;
    f = 1.0 + t2 / 6.0 + 7.0 * t2 * t2 / 360.0;
    h = 1.0 / 3.0 + 2.0 * t2 / 15.0;
  } else {
    f = theta / sine;
    h = (sine - theta * cosine) / (sine * sine * sine);
  }
  out.angle = theta;
  out.energy = 0.5 * stiffness * theta * theta;
  // dtheta/dm = -p / (|m| sin theta), so dU/dm = -k f p / |m|.
  out.gradient = -stiffness * f * p / length;
  out.hessian = stiffness / (length * length) *
                (h * p * p.transpose() + f * (u * p.transpose() + p * u.transpose()) +
                 f * cosine * (Eigen::Matrix3d::Identity() - u * u.transpose()));
  return out;
}

}  // namespace cabledyn::line
