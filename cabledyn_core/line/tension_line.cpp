#include "cabledyn_core/line/tension_line.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/load/seabed_contact.hpp"

namespace cabledyn::line {
namespace {

// A net-buoyant section is admissible here (a buoyant run of a line); the deck layer applies
// the deck's own rule for EI = 0 line types.
void validate_section(const std::string& line_name, int index, const LineSection& section) {
  const std::string object = line_name + ", section " + std::to_string(index + 1) + " (" +
                             section.type.name + ")";
  require_positive(section.length, object, "length");
  if (section.segments < 1)
    throw InputError(object, "NumSegs", "must be at least 1", std::to_string(section.segments));
  validate_line_type(object, section.type);
}

}  // namespace

void validate_line_type(const std::string& object, const TensionLineType& type) {
  require_positive(type.diameter, object, "Diam");
  require_positive(type.mass_per_length, object, "MassDenInAir");
  require_positive(type.axial_stiffness, object, "EA");
  require_finite(type.axial_damping, object, "BA");
  require_non_negative(type.cd_normal, object, "Cd_n");
  require_non_negative(type.cd_tangential, object, "Cd_t");
  require_non_negative(type.ca_normal, object, "Ca_n");
  require_non_negative(type.ca_tangential, object, "Ca_t");
}

double dry_mass_from_submerged_weight(double submerged_weight, double diameter,
                                      double water_density, double gravity) {
  return submerged_weight / gravity +
         water_density * 0.25 * std::numbers::pi * diameter * diameter;
}

TensionLine::TensionLine(std::string name, const std::vector<LineSection>& sections,
                         const env::Environment& environment)
    : name_(std::move(name)), environment_(environment) {
  env::validate(environment_);
  if (sections.empty()) throw InputError(name_, "sections", "the line has no section");
  node_arc_length_.push_back(0.0);
  for (std::size_t s = 0; s < sections.size(); ++s) {
    const LineSection& section = sections[s];
    validate_section(name_, static_cast<int>(s), section);
    const TensionLineType& type = section.type;
    const double element_length = section.length / section.segments;
    const double area = 0.25 * std::numbers::pi * type.diameter * type.diameter;
    TensionElementData data;
    data.params.unstretched_length = element_length;
    data.params.axial_stiffness = type.axial_stiffness;
    data.params.mass_per_length = type.mass_per_length;
    // A negative BA is resolved on the final element length (after meshing).
    data.params.axial_damping = resolve_axial_damping(type.axial_damping, element_length,
                                                      type.axial_stiffness,
                                                      type.mass_per_length);
    data.hydro = {type.diameter, type.cd_normal, type.cd_tangential, type.ca_normal,
                  type.ca_tangential};
    data.submerged_weight =
        (type.mass_per_length - environment_.water_density * area) * environment_.gravity;
    data.section = static_cast<int>(s);
    for (int k = 0; k < section.segments; ++k) {
      elements_.push_back(data);
      total_length_ += element_length;
      largest_element_weight_ = std::max(largest_element_weight_, std::abs(data.submerged_weight) * element_length);
      largest_axial_stiffness_ = std::max(largest_axial_stiffness_, data.params.axial_stiffness);
      node_arc_length_.push_back(total_length_);
    }
  }

  end_a_base_length_ = elements_.front().params.unstretched_length;
  meshed_length_ = total_length_;
  host_axial_stiffness_ = std::numeric_limits<double>::quiet_NaN();
  for (const TensionElementData& e : elements_) {
    meshed_element_length_.push_back(e.params.unstretched_length);
    section_axial_stiffness_.push_back(e.params.axial_stiffness);
  }
  const int nodes = node_count();
  contact_k_.assign(nodes, 0.0);
  contact_c_.assign(nodes, 0.0);
  if (environment_.has_seabed()) {
    const double ratio = environment_.seabed_damping / environment_.seabed_stiffness;
    for (int i = 0; i < nodes; ++i) {
      contact_k_[i] = contact_stiffness_of(i, end_a_base_length_);
      contact_c_[i] = contact_k_[i] * ratio;
    }
  }
}

double TensionLine::contact_stiffness_of(int i, double length_a) const {
  if (!environment_.has_seabed()) return 0.0;
  const bool has_left = i > 0, has_right = i < element_count();
  const auto length = [&](int e) { return e == 0 ? length_a : elements_[e].params.unstretched_length; };
  return load::nodal_contact_stiffness(environment_.seabed_stiffness,
                                       has_left ? elements_[i - 1].hydro.diameter : 0.0,
                                       has_left ? length(i - 1) : 0.0,
                                       has_right ? elements_[i].hydro.diameter : 0.0,
                                       has_right ? length(i) : 0.0);
}

double TensionLine::contact_stiffness_in(int i, const EvaluationOptions& options) const {
  const ElementLength& command = options.end_a_element;
  if (command.controlled && command.whole_line) return scaled_contact_stiffness(i, command.length / meshed_length_);
  if (i > 1 || !command.controlled) return contact_k_[i];
  return contact_stiffness_of(i, command.length);
}

double TensionLine::scaled_contact_stiffness(int i, double scale) const {
  if (!environment_.has_seabed()) return 0.0;
  const bool has_left = i > 0, has_right = i < element_count();
  return load::nodal_contact_stiffness(environment_.seabed_stiffness,
                                       has_left ? elements_[i - 1].hydro.diameter : 0.0,
                                       has_left ? meshed_element_length_[i - 1] * scale : 0.0,
                                       has_right ? elements_[i].hydro.diameter : 0.0,
                                       has_right ? meshed_element_length_[i] * scale : 0.0);
}

void TensionLine::update_length_dependents(int first_node, int last_node) {
  total_length_ = 0.0;
  largest_element_weight_ = 0.0;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const TensionElementData& element = elements_[e];
    total_length_ += element.params.unstretched_length;
    node_arc_length_[e + 1] = total_length_;
    largest_element_weight_ =
        std::max(largest_element_weight_, std::abs(element.submerged_weight) * element.params.unstretched_length);
  }
  if (!environment_.has_seabed()) return;
  const double ratio = environment_.seabed_damping / environment_.seabed_stiffness;
  for (int i = first_node; i <= std::min(last_node, node_count() - 1); ++i) {
    contact_k_[i] = contact_stiffness_of(i, elements_.front().params.unstretched_length);
    contact_c_[i] = contact_k_[i] * ratio;
  }
}

ElementLength TensionLine::commanded_length() const noexcept {
  if (whole_line_controlled_) return {true, total_length_, whole_line_rate_, true};
  return end_a_element();
}

void TensionLine::set_commanded_length(const ElementLength& command) {
  if (!command.controlled) {
    if (!whole_line_controlled_) return;
    // Back on the meshed lengths (a restored state from before a whole-line command).
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      elements_[e].params.unstretched_length = meshed_element_length_[e];
      elements_[e].params.unstretched_length_rate = 0.0;
    }
    whole_line_controlled_ = false;
    whole_line_rate_ = 0.0;
    update_length_dependents(0, node_count() - 1);
    return;
  }
  if (!command.whole_line) {
    if (whole_line_controlled_)
      throw InputError(name_, "End-A element unstretched length",
                       "cannot be commanded on a line whose whole length a host sets");
    set_end_a_element(command.length, command.rate);
    return;
  }
  if (end_a_controlled_)
    throw InputError(name_, "unstretched length", "cannot be set for the whole line: its End-A element is controlled (CONTROL)");
  if (!std::isfinite(command.length) || !(command.length > 0.0))
    throw InputError(name_, "unstretched length", "must be positive and finite (meshed " + format_value(meshed_length_) + " m)",
                     format_value(command.length));
  require_finite(command.rate, name_, "unstretched-length rate");
  // The same products as the evaluation override, so a set length and an override agree bit for bit.
  const double scale = command.length / meshed_length_, rate_scale = command.rate / meshed_length_;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    elements_[e].params.unstretched_length = meshed_element_length_[e] * scale;
    elements_[e].params.unstretched_length_rate = meshed_element_length_[e] * rate_scale;
  }
  whole_line_controlled_ = true;
  whole_line_rate_ = command.rate;
  update_length_dependents(0, node_count() - 1);
  total_length_ = command.length;  // the commanded value itself, not the sum's round-off
}

void TensionLine::set_axial_stiffness(double axial_stiffness) {
  if (!std::isfinite(axial_stiffness) || !(axial_stiffness > 0.0))
    throw InputError(name_, "EA", "must be positive and finite", format_value(axial_stiffness));
  for (TensionElementData& e : elements_) e.params.axial_stiffness = axial_stiffness;
  largest_axial_stiffness_ = axial_stiffness;
  host_axial_stiffness_ = axial_stiffness;
}

void TensionLine::reset_axial_stiffness() {
  largest_axial_stiffness_ = 0.0;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    elements_[e].params.axial_stiffness = section_axial_stiffness_[e];
    largest_axial_stiffness_ = std::max(largest_axial_stiffness_, section_axial_stiffness_[e]);
  }
  host_axial_stiffness_ = std::numeric_limits<double>::quiet_NaN();
}

ElementLength TensionLine::end_a_element() const noexcept {
  const TensionElementParams& params = elements_.front().params;
  return {end_a_controlled_, params.unstretched_length, params.unstretched_length_rate};
}

void TensionLine::set_end_a_element(double length, double rate) {
  if (whole_line_controlled_)
    throw InputError(name_, "End-A element unstretched length",
                     "cannot be commanded on a line whose whole length a host sets");
  if (!std::isfinite(length) || !(length > 0.0))
    throw InputError(name_, "End-A element unstretched length",
                     "must stay positive (meshed " + format_value(end_a_base_length_) +
                         " m): the commanded Delta L would make it non-positive",
                     format_value(length));
  require_finite(rate, name_, "End-A element unstretched-length rate");
  TensionElementData& element = elements_.front();
  const double change = length - element.params.unstretched_length;
  element.params.unstretched_length = length;
  element.params.unstretched_length_rate = rate;
  end_a_controlled_ = true;
  total_length_ += change;
  for (std::size_t i = 1; i < node_arc_length_.size(); ++i) node_arc_length_[i] += change;
  largest_element_weight_ = 0.0;
  for (const TensionElementData& e : elements_)
    largest_element_weight_ = std::max(largest_element_weight_, std::abs(e.submerged_weight) * e.params.unstretched_length);
  if (environment_.has_seabed()) {
    const double ratio = environment_.seabed_damping / environment_.seabed_stiffness;
    for (int i = 0; i < std::min(2, node_count()); ++i) {
      contact_k_[i] = contact_stiffness_of(i, length);
      contact_c_[i] = contact_k_[i] * ratio;
    }
  }
}

std::vector<int> TensionLine::all_dofs_map() const {
  std::vector<int> map(dof_count());
  for (int k = 0; k < dof_count(); ++k) map[k] = k;
  return map;
}

std::vector<int> TensionLine::interior_dofs_map() const {
  std::vector<int> map(dof_count(), -1);
  for (int k = 3; k < dof_count() - 3; ++k) map[k] = k - 3;
  return map;
}

int TensionLine::bandwidth(std::span<const int> dof_map) const {
  int width = 0;
  for (int e = 0; e < element_count(); ++e) {
    for (int r = 0; r < 6; ++r) {
      const int i = dof_map[3 * e + r];
      if (i < 0) continue;
      for (int c = 0; c < 6; ++c) {
        const int j = dof_map[3 * e + c];
        if (j >= 0) width = std::max(width, std::abs(i - j));
      }
    }
  }
  return width;
}

void TensionLine::evaluate(const LineKinematicsView& state, std::span<const env::FluidSample> fluid,
                           const EvaluationOptions& options,
                           Eigen::Ref<Eigen::VectorXd> residual, math::BandMatrix* tangent,
                           std::span<const int> dof_map, const TangentWeights& weights,
                           std::span<double> element_tension) const {
  residual.setZero();
  if (tangent) tangent->zero();
  const double lambda = options.load_factor;
  const load::FluidProperties fluid_properties{environment_.water_density, environment_.gravity};
  const bool hydro = options.hydrodynamics && !fluid.empty();

  // The End-A element at an overridden length (a controlled line's step, at its alpha level),
  // or every element scaled from its meshed length (a whole-line command).
  const ElementLength& command = options.end_a_element;
  const bool whole_line = command.controlled && command.whole_line;
  const double scale = whole_line ? command.length / meshed_length_ : 1.0;
  const double rate_scale = whole_line ? command.rate / meshed_length_ : 0.0;
  TensionElementData end_a = elements_.front();
  if (command.controlled && !whole_line) {
    end_a.params.unstretched_length = command.length;
    end_a.params.unstretched_length_rate = command.rate;
  }
  TensionElementData scaled;
  for (int e = 0; e < element_count(); ++e) {
    const TensionElementData* chosen = e == 0 ? &end_a : &elements_[e];
    if (whole_line) {
      scaled = elements_[e];
      scaled.params.unstretched_length = meshed_element_length_[e] * scale;
      scaled.params.unstretched_length_rate = meshed_element_length_[e] * rate_scale;
      chosen = &scaled;
    }
    const TensionElementData& element = *chosen;
    const Vec6 q = state.q.segment<6>(3 * e);
    const Vec6 v = state.v.segment<6>(3 * e);
    const Vec6 a = state.a.segment<6>(3 * e);
    const TensionElementForces forces = evaluate_tension_element(element.params, options.law, q, v);
    if (!element_tension.empty()) element_tension[e] = forces.tension();

    Mat6 mass = tension_element_mass(element.params);
    Mat6 kq = forces.stiffness;
    Mat6 kv = forces.damping;
    Vec6 r = forces.internal_force;

    // Submerged weight, constant and lumped half to each node (f_ext = -w L0 / 2 in z).
    const double half_weight = 0.5 * element.submerged_weight * element.params.unstretched_length;
    r[2] += lambda * half_weight;
    r[5] += lambda * half_weight;

    if (hydro) {
      load::ElementFluid element_fluid;
      for (int j = 0; j < 2; ++j) {
        const env::FluidSample& sample = fluid[e + j];
        element_fluid.velocity[j] = sample.velocity;
        element_fluid.acceleration[j] = sample.acceleration;
        element_fluid.surface_z[j] = sample.surface_z;
      }
      const load::ElementHydroLoads loads = load::evaluate_element_hydro(
          element.hydro, fluid_properties, element.params.unstretched_length, q, v, a,
          element_fluid);
      mass += loads.added_mass;
      r -= lambda * loads.force;
      kq += loads.d_added_mass_force_dq - lambda * loads.d_force_dq;
      kv -= lambda * loads.d_force_dv;
    }
    r += mass * a;
    residual.segment<6>(3 * e) += r;

    if (tangent) {
      const Mat6 s = weights.mass * mass + weights.stiffness * kq + weights.damping * kv;
      const std::array<int, 6> dofs{dof_map[3 * e], dof_map[3 * e + 1], dof_map[3 * e + 2],
                                    dof_map[3 * e + 3], dof_map[3 * e + 4], dof_map[3 * e + 5]};
      tangent->add_block(s, dofs);
    }
  }

  if (environment_.has_seabed()) add_seabed(state, options, residual, tangent, dof_map, weights);
}

void TensionLine::assemble_mass(const Eigen::VectorXd& q, std::span<const env::FluidSample> fluid,
                                bool hydrodynamics, math::BandMatrix& mass,
                                std::span<const int> dof_map) const {
  mass.zero();
  const load::FluidProperties fluid_properties{environment_.water_density, environment_.gravity};
  for (int e = 0; e < element_count(); ++e) {
    const TensionElementData& element = elements_[e];
    Mat6 m = tension_element_mass(element.params);
    if (hydrodynamics && !fluid.empty()) {
      load::ElementFluid element_fluid;
      element_fluid.surface_z = {fluid[e].surface_z, fluid[e + 1].surface_z};
      m += load::evaluate_element_hydro(element.hydro, fluid_properties,
                                        element.params.unstretched_length, q.segment<6>(3 * e),
                                        Vec6::Zero(), Vec6::Zero(), element_fluid)
               .added_mass;
    }
    const std::array<int, 6> dofs{dof_map[3 * e], dof_map[3 * e + 1], dof_map[3 * e + 2],
                                  dof_map[3 * e + 3], dof_map[3 * e + 4], dof_map[3 * e + 5]};
    mass.add_block(m, dofs);
  }
}

double TensionLine::static_energy(const Eigen::VectorXd& q, const EvaluationOptions& options,
                                  const Eigen::VectorXd* frozen_force) const {
  const double lambda = options.load_factor;
  double energy = 0.0;
  for (int e = 0; e < element_count(); ++e) {
    const TensionElementData& element = elements_[e];
    energy += tension_element_energy(element.params, options.law, q.segment<6>(3 * e));
    const double half_weight = 0.5 * element.submerged_weight * element.params.unstretched_length;
    energy += lambda * half_weight * (q[3 * e + 2] + q[3 * e + 5]);
  }
  if (environment_.has_seabed()) {
    for (int i = 0; i < node_count(); ++i) {
      const Eigen::Vector3d x = q.segment<3>(3 * i);
      energy += load::surface_contact_energy(lambda * contact_k_[i], environment_.floor_at(x.x(), x.y()), x);
    }
    const FrictionEvaluation& friction = options.friction;
    if (has_friction() && friction.mode == FrictionMode::kCapped && friction.frozen_capacity) {
      for (int i = 0; i < node_count(); ++i) {
        const Eigen::Vector2d d = q.segment<2>(3 * i) - friction.anchors->segment<2>(2 * i);
        energy += load::capped_friction_energy(lambda * contact_k_[i], (*friction.frozen_capacity)[i], d);
      }
    }
  }
  if (frozen_force) energy -= frozen_force->dot(q);
  return energy;
}

void TensionLine::sample_fluid(const env::FluidField& field, const Eigen::VectorXd& q, double t,
                               std::span<env::FluidSample> samples) const {
  for (int i = 0; i < node_count(); ++i) samples[i] = field.sample(q.segment<3>(3 * i), t);
}

}  // namespace cabledyn::line
