#include "cabledyn_core/object/point.hpp"

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::object {

void validate(const PointParams& params, const std::string& name) {
  require_non_negative(params.mass, name, "Mass");
  require_non_negative(params.volume, name, "Vol");
  require_non_negative(params.drag_area, name, "CdA");
  require_non_negative(params.added_mass_coefficient, name, "Ca");
}

double net_weight(const PointParams& params, const PointFluid& fluid) {
  return (params.mass - fluid.water_density * params.volume) * fluid.gravity;
}

namespace {

// Drag, fluid inertia and added mass of a wetted point in a fluid of density rho, added to load.
void add_wetted_hydro(const PointParams& params, double rho, const Eigen::Vector3d& velocity,
                      const env::FluidSample& sample, PointLoad& load) {
  const Eigen::Vector3d relative = sample.velocity - velocity;
  const double speed = relative.norm();
  load.force += 0.5 * rho * params.drag_area * speed * relative;
  // d(|u_r| u_r)/du_r = |u_r| I + u_r u_r^T / |u_r|, and du_r/dv = -I.
  if (speed > 0.0) {
    load.d_force_dv = -0.5 * rho * params.drag_area *
                      (speed * Eigen::Matrix3d::Identity() + relative * relative.transpose() / speed);
  }
  load.force += rho * params.volume * (1.0 + params.added_mass_coefficient) * sample.acceleration;
  load.added_mass = rho * params.volume * params.added_mass_coefficient;
}

}  // namespace

PointLoad evaluate_point_load(const PointParams& params, const PointFluid& fluid,
                              const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                              const env::FluidSample& sample) {
  PointLoad load;
  load.force.z() = -net_weight(params, fluid);
  if (!(position.z() < sample.surface_z)) return load;  // dry: weight and buoyancy only
  add_wetted_hydro(params, fluid.water_density, velocity, sample, load);
  return load;
}

PointLoad evaluate_host_point_load(const PointParams& params, const PointFluid& fluid,
                                   const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                   const env::FluidSample& sample, double host_density) {
  PointLoad load;
  load.force.z() = -net_weight(params, fluid);
  // The original's rule for host fields: wetted at or below the host's waterline.
  if (!(position.z() <= sample.surface_z)) return load;
  add_wetted_hydro(params, host_density, velocity, sample, load);
  return load;
}

}  // namespace cabledyn::object
