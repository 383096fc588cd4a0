#include "cabledyn_core/line/hermite_line.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/line/hermite_friction.hpp"
#include "cabledyn_core/load/seabed_contact.hpp"
#include "cabledyn_core/math/gauss_legendre.hpp"

namespace cabledyn::line {
namespace {

// The element's parameters with EI scaled by the continuation factor.
// The element's vertical DOFs [r1z, m1z, r2z, m2z] among its 12.
constexpr std::array<int, 4> kVertical{2, 5, 8, 11};

void add_vertical(Vec12& into, const Eigen::Vector4d& load, double scale) {
  for (int i = 0; i < 4; ++i) into[kVertical[i]] += scale * load[i];
}

void add_vertical(Mat12& into, const Eigen::Matrix4d& block, double scale) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) into(kVertical[i], kVertical[j]) += scale * block(i, j);
}

HermiteElementParams scaled(const HermiteElementParams& params, double bending_factor) {
  HermiteElementParams out = params;
  out.bending_stiffness *= bending_factor;
  return out;
}

void validate_section(const std::string& line_name, int index, const HermiteSection& section) {
  const std::string object = line_name + ", section " + std::to_string(index + 1) + " (" +
                             section.type.name + ")";
  require_positive(section.length, object, "length");
  if (section.segments < 1)
    throw InputError(object, "NumSegs", "must be at least 1", std::to_string(section.segments));
  validate_line_type(object, section.type);
  require_positive(section.bending_stiffness, object, "EI");
  if (section.element_lengths.empty()) return;
  if (static_cast<int>(section.element_lengths.size()) != section.segments)
    throw InputError(object, "element lengths", "must number NumSegs",
                     std::to_string(section.element_lengths.size()));
  double sum = 0.0;
  for (double length : section.element_lengths) {
    require_positive(length, object, "element length");
    sum += length;
  }
  if (std::abs(sum - section.length) > 1e-9 * section.length)
    throw InputError(object, "element lengths", "must sum to the section length", format_value(sum));
}

void validate_order(const std::string& line_name, const char* option, int order) {
  if (order < 1 || order > 6)
    throw InputError(line_name, option, "must be 1 to 6", std::to_string(order));
}

}  // namespace

HermiteLine::HermiteLine(std::string name, const std::vector<HermiteSection>& sections,
                         const env::Environment& environment, HermiteQuadrature quadrature,
                         HermiteAttachmentSet attachments)
    : name_(std::move(name)),
      environment_(environment),
      sections_(sections),
      quadrature_(quadrature),
      attachment_set_(std::move(attachments)) {
  env::validate(environment_);
  if (sections.empty()) throw InputError(name_, "sections", "the line has no section");
  validate_order(name_, "axial_quadrature_order", quadrature.axial);
  validate_order(name_, "bending_quadrature_order", quadrature.bending);
  node_arc_length_.push_back(0.0);
  for (std::size_t s = 0; s < sections.size(); ++s) {
    const HermiteSection& section = sections[s];
    validate_section(name_, static_cast<int>(s), section);
    const TensionLineType& type = section.type;
    const double area = 0.25 * std::numbers::pi * type.diameter * type.diameter;
    HermiteElementData data;
    data.params.axial_stiffness = type.axial_stiffness;
    data.params.bending_stiffness = section.bending_stiffness;
    data.params.mass_per_length = type.mass_per_length;
    data.params.axial_quadrature_order = quadrature.axial;
    data.params.bending_quadrature_order = quadrature.bending;
    data.submerged_weight =
        (type.mass_per_length - environment_.water_density * area) * environment_.gravity;
    data.diameter = type.diameter;
    data.buoyancy_per_length = environment_.water_density * area * environment_.gravity;
    data.hydro = {type.diameter, type.cd_normal, type.cd_tangential, type.ca_normal, type.ca_tangential};
    data.section = static_cast<int>(s);
    for (int k = 0; k < section.segments; ++k) {
      const double element_length =
          section.element_lengths.empty() ? section.length / section.segments : section.element_lengths[k];
      data.params.unstretched_length = element_length;
      // A negative BA is a damping ratio: its coefficient depends on the element's length.
      data.params.axial_damping = resolve_axial_damping(type.axial_damping, element_length,
                                                        type.axial_stiffness, type.mass_per_length);
      elements_.push_back(data);
      total_length_ += element_length;
      node_arc_length_.push_back(total_length_);
    }
  }
  contact_k_.assign(node_count(), 0.0);
  contact_c_.assign(node_count(), 0.0);
  for (const HermiteElementData& element : elements_) element_mass_.push_back(hermite_element_mass(element.params));
  if (!attachment_set_.attachments.empty()) {
    attachments_ = HermiteAttachmentLoads(name_, attachment_set_, node_arc_length_, environment_);
    attachments_.add_masses(element_mass_);
    std::vector<double> lengths(elements_.size());
    for (std::size_t e = 0; e < elements_.size(); ++e) lengths[e] = elements_[e].params.unstretched_length;
    const std::vector<double> smeared = attachments_.smeared_weight(lengths);
    for (std::size_t e = 0; e < elements_.size(); ++e) elements_[e].submerged_weight += smeared[e];
  }
  if (environment_.has_seabed()) {
    for (int i = 0; i < node_count(); ++i) {
      const bool left = i > 0, right = i < element_count();
      contact_k_[i] = load::nodal_contact_stiffness(
          environment_.seabed_stiffness, left ? elements_[i - 1].diameter : 0.0,
          left ? elements_[i - 1].params.unstretched_length : 0.0,
          right ? elements_[i].diameter : 0.0,
          right ? elements_[i].params.unstretched_length : 0.0);
      contact_c_[i] = contact_k_[i] * environment_.seabed_damping / environment_.seabed_stiffness;
    }
  }
}

Eigen::VectorXd HermiteLine::straight_state(const Eigen::Vector3d& r_a,
                                            const Eigen::Vector3d& direction) const {
  const Eigen::Vector3d t = direction.normalized();
  Eigen::VectorXd q(dof_count());
  for (int i = 0; i < node_count(); ++i) {
    q.segment<3>(6 * i) = r_a + node_arc_length_[i] * t;
    q.segment<3>(6 * i + 3) = t;
  }
  return q;
}

int HermiteLine::bandwidth(std::span<const int> dof_map) const {
  int width = 0;
  for (int e = 0; e < element_count(); ++e)
    for (int r = 0; r < 12; ++r) {
      const int i = dof_map[6 * e + r];
      if (i < 0) continue;
      for (int c = 0; c < 12; ++c) {
        const int j = dof_map[6 * e + c];
        if (j >= 0) width = std::max(width, std::abs(i - j));
      }
    }
  return width;
}

std::vector<int> HermiteLine::dof_map_without(std::span<const int> prescribed) const {
  std::vector<int> map(dof_count(), 0);
  for (int dof : prescribed) {
    if (dof < 0 || dof >= dof_count())
      throw InputError(name_, "prescribed DOF", "is out of range", std::to_string(dof));
    map[dof] = -1;
  }
  int next = 0;
  for (int& entry : map)
    if (entry == 0) entry = next++;
  return map;
}

void HermiteLine::evaluate_static(const Eigen::VectorXd& q, const HermiteStaticOptions& options,
                                  Eigen::Ref<Eigen::VectorXd> residual, math::BandMatrix* tangent,
                                  const HermiteDofMap& dof_map) const {
  residual.setZero();
  if (tangent) tangent->zero();
  const Vec12 no_velocity = Vec12::Zero();
  for (int e = 0; e < element_count(); ++e) {
    const HermiteElementData& element = elements_[e];
    const Vec12 qe = element_dofs(q, e);
    const HermiteElementForces forces =
        evaluate_hermite_element(scaled(element.params, options.bending_factor), qe, no_velocity);
    const Eigen::Vector3d weight(0.0, 0.0, -options.load_factor * element.submerged_weight);
    Vec12 r = forces.internal_force - hermite_uniform_load(element.params.unstretched_length, weight);
    Mat12 block = forces.stiffness;
    if (options.buoyancy_recovery && element.buoyancy_per_length > 0.0) {
      // The buoyancy lost above the surface: a downward load, so f_ext loses it.
      const WaterlineRecovery recovery = waterline(qe, e, surface_at(qe, e, options));
      add_vertical(r, recovery.load, options.load_factor);
      add_vertical(block, recovery.stiffness, options.load_factor);
    }
    residual.segment<12>(6 * e) += r;
    if (tangent) dof_map.add_element_block(*tangent, block, e);
  }
  if (environment_.has_seabed()) {
    for (int i = 0; i < node_count(); ++i) {
      const Eigen::Vector3d x = q.segment<3>(6 * i);
      const load::SurfaceContact contact = load::evaluate_surface_contact(
          options.load_factor * contact_k_[i], 0.0, environment_.floor_at(x.x(), x.y()), x,
          Eigen::Vector3d::Zero());
      if (!contact.active) continue;
      residual.segment<3>(6 * i) -= contact.force;
      if (tangent) dof_map.add_position_block(*tangent, -contact.d_force_dq, i);
    }
  }
  attachments_.add_static(q, attachment_context(options), residual);
  dof_map.add_springs(q, 1.0, residual, tangent);
  if (options.nodal_loads) residual -= *options.nodal_loads;
}

void HermiteLine::evaluate_dynamic(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                   const HermiteStaticOptions& options,
                                   Eigen::Ref<Eigen::VectorXd> force, math::BandMatrix* tangent,
                                   const HermiteDofMap& dof_map, const TangentWeights& weights) const {
  force.setZero();
  Mat12 block;
  for (int e = 0; e < element_count(); ++e) {
    const HermiteElementData& element = elements_[e];
    const HermiteElementForces forces = evaluate_hermite_element(
        scaled(element.params, options.bending_factor), element_dofs(q, e), element_dofs(v, e));
    const Eigen::Vector3d weight(0.0, 0.0, -options.load_factor * element.submerged_weight);
    force.segment<12>(6 * e) +=
        forces.internal_force - hermite_uniform_load(element.params.unstretched_length, weight);
    if (tangent) block = weights.stiffness * forces.stiffness + weights.damping * forces.damping;
    const Vec12 qe = element_dofs(q, e);
    std::array<double, 3> surface{0.0, 0.0, 0.0};
    if (options.fluid) {
      const auto points = hermite_hydro_points(qe, element.params.unstretched_length);
      std::array<env::FluidSample, kHermiteHydroPoints> samples;
      for (int g = 0; g < kHermiteHydroPoints; ++g) {
        samples[g] = options.fluid->sample(points[g], options.time);
        surface[g] = samples[g].surface_z;
      }
      const HermiteHydroLoads hydro = evaluate_hermite_hydro(
          element.hydro, environment_.water_density, element.params.unstretched_length, qe, element_dofs(v, e), samples);
      force.segment<12>(6 * e) -= hydro.force;
      if (tangent) block -= weights.stiffness * hydro.d_force_dq + weights.damping * hydro.d_force_dv;
    }
    if (options.buoyancy_recovery && element.buoyancy_per_length > 0.0) {
      const WaterlineRecovery recovery = waterline(qe, e, surface);
      Vec12 lost = Vec12::Zero();
      add_vertical(lost, recovery.load, options.load_factor);
      force.segment<12>(6 * e) += lost;
      if (tangent) add_vertical(block, recovery.stiffness, weights.stiffness * options.load_factor);
    }
    if (tangent) dof_map.add_element_block(*tangent, block, e);
  }
  if (environment_.has_seabed()) {
    for (int i = 0; i < node_count(); ++i) {
      const Eigen::Vector3d x = q.segment<3>(6 * i);
      const load::SurfaceContact contact = load::evaluate_surface_contact(
          options.load_factor * contact_k_[i], contact_c_[i], environment_.floor_at(x.x(), x.y()), x,
          v.segment<3>(6 * i));
      if (!contact.active) continue;
      force.segment<3>(6 * i) -= contact.force;
      Eigen::Matrix3d contact_block =
          -(weights.stiffness * contact.d_force_dq + weights.damping * contact.d_force_dv);
      if (options.friction_anchors && has_friction()) {
        const HermiteNodeFriction friction = hermite_node_friction(
            *this, q, i, options.load_factor * contact_k_[i], contact, options.friction_anchors->segment<2>(2 * i));
        force.segment<2>(6 * i) -= friction.force;
        contact_block.topRows<2>() -= weights.stiffness * friction.d_force_dq + weights.damping * friction.d_force_dv;
      }
      if (tangent) dof_map.add_position_block(*tangent, contact_block, i);
    }
  }
  attachments_.add_dynamic(q, v, attachment_context(options), force, tangent, dof_map, weights);
  dof_map.add_springs(q, weights.stiffness, force, tangent);
  if (options.nodal_loads) force -= *options.nodal_loads;
}

AttachmentLoadContext HermiteLine::attachment_context(const HermiteStaticOptions& options) const {
  return {options.load_factor, options.buoyancy_recovery, options.fluid, options.time};
}

void HermiteLine::step_masses(const Eigen::VectorXd& q, const HermiteStaticOptions& options,
                              std::vector<Mat12>& into) const {
  into.resize(element_count());
  for (int e = 0; e < element_count(); ++e) into[e] = element_step_mass(q, e, options);
}

Mat12 HermiteLine::element_step_mass(const Eigen::VectorXd& q, int e, const HermiteStaticOptions& options) const {
  if (!options.fluid) return element_mass_[e];
  const HermiteElementData& element = elements_[e];
  const Vec12 qe = element_dofs(q, e);
  const auto points = hermite_hydro_points(qe, element.params.unstretched_length);
  std::array<env::FluidSample, kHermiteHydroPoints> samples;
  for (int g = 0; g < kHermiteHydroPoints; ++g) samples[g] = options.fluid->sample(points[g], options.time);
  return element_mass_[e] +
         hermite_added_mass(element.hydro, environment_.water_density, element.params.unstretched_length, qe, samples);
}

std::array<double, 3> HermiteLine::surface_at(const Vec12& qe, int e, const HermiteStaticOptions& options) const {
  std::array<double, 3> surface{0.0, 0.0, 0.0};
  if (!options.fluid) return surface;
  const auto points = hermite_hydro_points(qe, elements_[e].params.unstretched_length);
  for (int g = 0; g < kHermiteHydroPoints; ++g) surface[g] = options.fluid->sample(points[g], options.time).surface_z;
  return surface;
}

WaterlineRecovery HermiteLine::waterline(const Vec12& qe, int e, const std::array<double, 3>& surface) const {
  const HermiteElementData& element = elements_[e];
  const double L0 = element.params.unstretched_length;
  return hermite_waterline_recovery(hermite_height_above_surface(qe, L0, surface), L0, element.buoyancy_per_length,
                                    0.5 * element.diameter);
}

WaterlineRecovery HermiteLine::element_waterline(const Eigen::VectorXd& q, int e,
                                                 const HermiteStaticOptions& options) const {
  const Vec12 qe = element_dofs(q, e);
  return waterline(qe, e, surface_at(qe, e, options));
}

void HermiteLine::multiply_mass(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> out) const {
  out.setZero();
  for (int e = 0; e < element_count(); ++e) out.segment<12>(6 * e) += element_mass_[e] * x.segment<12>(6 * e);
}

double HermiteLine::static_energy(const Eigen::VectorXd& q, const HermiteStaticOptions& options,
                                  const HermiteDofMap* dof_map) const {
  double energy = 0.0;
  for (int e = 0; e < element_count(); ++e) {
    const HermiteElementData& element = elements_[e];
    const Vec12 qe = element_dofs(q, e);
    const Eigen::Vector3d weight(0.0, 0.0, -options.load_factor * element.submerged_weight);
    energy += hermite_element_energy(scaled(element.params, options.bending_factor), qe) -
              hermite_uniform_load(element.params.unstretched_length, weight).dot(qe);
    if (options.buoyancy_recovery && element.buoyancy_per_length > 0.0)
      energy += options.load_factor * waterline(qe, e, surface_at(qe, e, options)).energy;
  }
  if (environment_.has_seabed())
    for (int i = 0; i < node_count(); ++i) {
      const Eigen::Vector3d x = q.segment<3>(6 * i);
      energy += load::surface_contact_energy(options.load_factor * contact_k_[i],
                                             environment_.floor_at(x.x(), x.y()), x);
    }
  energy += attachments_.static_energy(q, attachment_context(options));
  if (options.nodal_loads) energy -= options.nodal_loads->dot(q);
  if (dof_map) energy += dof_map->spring_energy(q);
  return energy;
}

void HermiteLine::assemble_mass(math::BandMatrix& mass, const HermiteDofMap& dof_map) const {
  mass.zero();
  for (int e = 0; e < element_count(); ++e) dof_map.add_element_block(mass, element_mass_[e], e);
}

std::vector<double> HermiteLine::peak_curvature(const Eigen::VectorXd& q) const {
  std::vector<double> peaks(element_count());
  for (int e = 0; e < element_count(); ++e)
    peaks[e] = hermite_peak_curvature(element_dofs(q, e), elements_[e].params.unstretched_length).value;
  return peaks;
}

std::vector<double> HermiteLine::node_curvature(const Eigen::VectorXd& q) const {
  std::vector<double> curvature(node_count(), 0.0);
  for (int e = 0; e < element_count(); ++e) {
    const Vec12 qe = element_dofs(q, e);
    const double L0 = elements_[e].params.unstretched_length;
    const double start = std::sqrt(hermite_point(qe, 0.0, L0).curvature_squared());
    const double end = std::sqrt(hermite_point(qe, 1.0, L0).curvature_squared());
    curvature[e] = std::max(curvature[e], start);
    curvature[e + 1] = std::max(curvature[e + 1], end);
  }
  return curvature;
}

std::vector<double> HermiteLine::element_mean_axial_force(const Eigen::VectorXd& q) const {
  const math::GaussRule rule = math::gauss_legendre_unit(3);
  std::vector<double> force(element_count(), 0.0);
  for (int e = 0; e < element_count(); ++e) {
    const Vec12 qe = element_dofs(q, e);
    const HermiteElementParams& params = elements_[e].params;
    for (std::size_t g = 0; g < rule.size(); ++g)
      force[e] += rule.weights[g] * params.axial_stiffness *
                  hermite_point(qe, rule.nodes[g], params.unstretched_length).strain();
  }
  return force;
}

HermiteLine::TensileAudit HermiteLine::tensile_audit(const Eigen::VectorXd& q, double strain_tolerance) const {
  const std::vector<double> mean = element_mean_axial_force(q);
  TensileAudit audit;
  double worst_margin = HUGE_VAL;
  for (int e = 0; e < element_count(); ++e) {
    double force = 0.0, stiffness = 0.0, length = 0.0;
    for (int k = std::max(0, e - 1); k <= std::min(element_count() - 1, e + 1); ++k) {
      const double L0 = elements_[k].params.unstretched_length;
      force += mean[k] * L0;
      stiffness += elements_[k].params.axial_stiffness * L0;
      length += L0;
    }
    const double window_mean = force / length, threshold = -strain_tolerance * stiffness / length;
    if (window_mean - threshold < worst_margin) {
      worst_margin = window_mean - threshold;
      audit.centre_element = e;
      audit.mean_force = window_mean;
      audit.threshold = threshold;
    }
  }
  audit.compressed = worst_margin < 0.0;
  return audit;
}

}  // namespace cabledyn::line
