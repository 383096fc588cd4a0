#include "cabledyn_core/line/tension_line_node_loads.hpp"

#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/load/morison.hpp"
#include "cabledyn_core/load/seabed_contact.hpp"

namespace cabledyn::line {
namespace {

void add(std::vector<Eigen::Vector3d>& to, int element, const Vec6& force) {
  to[element] += force.head<3>();
  to[element + 1] += force.tail<3>();
}

// The node block rows of a 6x6 element matrix, summed over the columns.
void add_lumped(std::vector<Eigen::Matrix3d>& to, int element, const Mat6& m) {
  to[element] += m.block<3, 3>(0, 0) + m.block<3, 3>(0, 3);
  to[element + 1] += m.block<3, 3>(3, 0) + m.block<3, 3>(3, 3);
}

}  // namespace

NodeLoads evaluate_node_loads(const TensionLine& line, const LineKinematicsView& state,
                              std::span<const env::FluidSample> fluid, const EvaluationOptions& options) {
  const int nodes = line.node_count();
  if (!fluid.empty() && static_cast<int>(fluid.size()) != nodes)
    throw InputError(line.name(), "fluid samples", "must be one per node (" + std::to_string(nodes) + ")",
                     std::to_string(fluid.size()));
  NodeLoads out;
  for (auto* list : {&out.tension, &out.weight, &out.drag, &out.froude_krylov, &out.seabed, &out.net})
    list->assign(nodes, Eigen::Vector3d::Zero());
  out.mass.assign(nodes, Eigen::Matrix3d::Zero());

  const double lambda = options.load_factor;
  const env::Environment& environment = line.environment();
  const load::FluidProperties fluid_properties{environment.water_density, environment.gravity};
  const bool hydro = options.hydrodynamics && !fluid.empty();
  for (int e = 0; e < line.element_count(); ++e) {
    const TensionElementData& element = line.elements()[e];
    const Vec6 q = state.q.segment<6>(3 * e);
    const Vec6 v = state.v.segment<6>(3 * e);
    const Vec6 a = state.a.segment<6>(3 * e);
    add(out.tension, e, -evaluate_tension_element(element.params, options.law, q, v).internal_force);

    const double half_weight = 0.5 * element.submerged_weight * element.params.unstretched_length;
    out.weight[e].z() -= lambda * half_weight;
    out.weight[e + 1].z() -= lambda * half_weight;
    Mat6 mass = tension_element_mass(element.params);

    if (hydro) {
      load::ElementFluid full;
      for (int j = 0; j < 2; ++j) {
        full.velocity[j] = fluid[e + j].velocity;
        full.acceleration[j] = fluid[e + j].acceleration;
        full.surface_z[j] = fluid[e + j].surface_z;
      }
      // The Morison force is drag(u - v) + inertia(du/dt) + the dry part's buoyancy, each
      // term depending on its own inputs: evaluated without the fluid acceleration, and then
      // also without any velocity, the same kernel gives each term by difference.
      load::ElementFluid no_inertia = full;
      no_inertia.acceleration = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      load::ElementFluid still = no_inertia;
      still.velocity = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      const double l0 = element.params.unstretched_length;
      const load::ElementHydroLoads with_all =
          load::evaluate_element_hydro(element.hydro, fluid_properties, l0, q, v, a, full);
      const Vec6 without_inertia =
          load::evaluate_element_hydro(element.hydro, fluid_properties, l0, q, v, a, no_inertia).force;
      const Vec6 buoyancy_recovery =
          load::evaluate_element_hydro(element.hydro, fluid_properties, l0, q, Vec6::Zero(), a, still).force;
      add(out.weight, e, lambda * buoyancy_recovery);
      add(out.drag, e, lambda * (without_inertia - buoyancy_recovery));
      add(out.froude_krylov, e, lambda * (with_all.force - without_inertia));
      mass += with_all.added_mass;
    }
    add_lumped(out.mass, e, mass);
  }

  if (environment.has_seabed()) {
    for (int i = 0; i < nodes; ++i) {
      const Eigen::Vector3d x = state.q.segment<3>(3 * i);
      const load::SurfaceContact contact = load::evaluate_surface_contact(
          lambda * line.node_contact_stiffness()[i], line.node_contact_damping()[i],
          environment.floor_at(x.x(), x.y()), x, state.v.segment<3>(3 * i));
      if (contact.active) out.seabed[i] += contact.force;
    }
    Eigen::VectorXd friction;
    line.friction_forces(state, options, friction);
    for (int i = 0; i < nodes; ++i) out.seabed[i].head<2>() += friction.segment<2>(2 * i);
  }

  for (int i = 0; i < nodes; ++i)
    out.net[i] = out.tension[i] + out.weight[i] + out.drag[i] + out.froude_krylov[i] + out.seabed[i];
  return out;
}

}  // namespace cabledyn::line
