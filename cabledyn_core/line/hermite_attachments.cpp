#include "cabledyn_core/line/hermite_attachments.hpp"

#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::line {
namespace {

std::string attachment_name(const std::string& line_name, std::size_t k, const HermiteAttachment& a) {
  return line_name + ", attachment " + std::to_string(k + 1) + " at arc " + format_value(a.arc_length) + " m";
}

// Whether node x is below the surface for the weight rule, and the fluid there (if any).
struct NodeFluid {
  bool submerged{true};       // for the weight: buoyancy acts
  bool wetted{false};         // for drag and fluid inertia: a fluid is given and x is below it
  env::FluidSample sample;
};

NodeFluid node_fluid(const Eigen::Vector3d& x, const AttachmentLoadContext& context) {
  NodeFluid out;
  double surface = 0.0;
  if (context.fluid) {
    out.sample = context.fluid->sample(x, context.time);
    surface = out.sample.surface_z;
    out.wetted = x.z() <= surface;
  }
  if (context.surface_rule) out.submerged = x.z() <= surface;
  return out;
}

}  // namespace

HermiteAttachmentLoads::HermiteAttachmentLoads(const std::string& line_name, const HermiteAttachmentSet& set,
                                               const std::vector<double>& node_arc_length,
                                               const env::Environment& environment)
    : gravity_(environment.gravity), point_fraction_(set.point_fraction) {
  if (!(set.point_fraction >= 0.0 && set.point_fraction <= 1.0))
    throw InputError(line_name, "attachment point fraction", "must lie in [0, 1]", format_value(set.point_fraction));
  const double length = node_arc_length.back();
  const double rho = environment.water_density;
  for (std::size_t k = 0; k < set.attachments.size(); ++k) {
    const HermiteAttachment& a = set.attachments[k];
    const std::string object = attachment_name(line_name, k, a);
    const std::pair<const char*, double> values[] = {{"arc length", a.arc_length}, {"Mass", a.mass},
                                                     {"Volume", a.volume},         {"CdA", a.cda},
                                                     {"Ca", a.ca},                 {"CdAx", a.cdax}};
    for (const auto& [quantity, value] : values) {
      require_finite(value, object, quantity);
      if (value < 0.0) throw InputError(object, quantity, "must be >= 0", format_value(value));
    }
    if (a.arc_length > length * (1.0 + 1e-9))
      throw InputError(object, "arc length", "lies beyond the line (unstretched length " + format_value(length) + " m)",
                       format_value(a.arc_length));
    if (a.mass == 0.0 && a.volume == 0.0 && a.cda == 0.0 && a.cdax == 0.0)
      throw InputError(object, "Mass, Volume, CdA and CdAx", "are all zero: the attachment would add nothing", "0");
    // The nearest node by unstretched arc (ties: the node nearer End A).
    const auto upper = std::lower_bound(node_arc_length.begin(), node_arc_length.end(), a.arc_length);
    int node = static_cast<int>(upper - node_arc_length.begin());
    if (node >= static_cast<int>(node_arc_length.size())) node = static_cast<int>(node_arc_length.size()) - 1;
    if (node > 0 && a.arc_length - node_arc_length[node - 1] <= node_arc_length[node] - a.arc_length) --node;
    largest_offset_ = std::max(largest_offset_, std::abs(node_arc_length[node] - a.arc_length));
    auto at = std::find_if(nodes_.begin(), nodes_.end(), [&](const NodeAttachment& n) { return n.node == node; });
    if (at == nodes_.end()) {
      nodes_.push_back({});
      at = nodes_.end() - 1;
      at->node = node;
    }
    at->mass += a.mass;
    at->displaced_mass += rho * a.volume;
    at->added_mass += a.ca * rho * a.volume;
    at->inertia_mass += (1.0 + a.ca) * rho * a.volume;
    at->drag_normal += 0.5 * rho * a.cda;
    at->drag_axial += 0.5 * rho * a.cdax;
  }
  std::sort(nodes_.begin(), nodes_.end(), [](const NodeAttachment& x, const NodeAttachment& y) { return x.node < y.node; });
}

double HermiteAttachmentLoads::total_net_weight() const noexcept {
  double total = 0.0;
  for (const NodeAttachment& n : nodes_) total += (n.mass - n.displaced_mass) * gravity_;
  return total;
}

double HermiteAttachmentLoads::largest_nodal_weight() const noexcept {
  double largest = 0.0;
  for (const NodeAttachment& n : nodes_) largest = std::max(largest, std::max(n.mass, n.displaced_mass) * gravity_);
  return largest;
}

std::vector<double> HermiteAttachmentLoads::smeared_weight(const std::vector<double>& element_length) const {
  const int elements = static_cast<int>(element_length.size());
  std::vector<double> out(elements, 0.0);
  if (point_fraction_ >= 1.0) return out;
  for (const NodeAttachment& n : nodes_) {
    const int left = n.node - 1, right = n.node;  // the elements ending and starting at the node
    double span = 0.0;
    if (left >= 0) span += element_length[left];
    if (right < elements) span += element_length[right];
    const double per_length = (1.0 - point_fraction_) * (n.mass - n.displaced_mass) * gravity_ / span;
    if (left >= 0) out[left] += per_length;
    if (right < elements) out[right] += per_length;
  }
  return out;
}

void HermiteAttachmentLoads::add_masses(std::vector<Mat12>& element_mass) const {
  const int elements = static_cast<int>(element_mass.size());
  for (const NodeAttachment& n : nodes_) {
    // The node is the start (a) of element n.node, or the end (b) of the last element.
    const int element = std::min(n.node, elements - 1);
    const int offset = n.node < elements ? 0 : 6;
    element_mass[element].block<3, 3>(offset, offset) += (n.mass + n.added_mass) * Eigen::Matrix3d::Identity();
  }
}

void HermiteAttachmentLoads::add_static(const Eigen::VectorXd& q, const AttachmentLoadContext& context,
                                        Eigen::Ref<Eigen::VectorXd> residual) const {
  const double scale = context.load_factor * point_fraction_ * gravity_;
  if (scale == 0.0) return;
  for (const NodeAttachment& n : nodes_) {
    const NodeFluid fluid = node_fluid(q.segment<3>(6 * n.node), context);
    const double weight = scale * (n.mass - (fluid.submerged ? n.displaced_mass : 0.0));
    residual[6 * n.node + 2] += weight;  // f_ext_z = -weight
  }
}

double HermiteAttachmentLoads::static_energy(const Eigen::VectorXd& q, const AttachmentLoadContext& context) const {
  const double scale = context.load_factor * point_fraction_ * gravity_;
  double energy = 0.0;
  for (const NodeAttachment& n : nodes_) {
    const Eigen::Vector3d x = q.segment<3>(6 * n.node);
    double buoyant_height = x.z();  // the height the buoyancy works over: z - surface below it
    if (context.surface_rule) {
      const double surface = context.fluid ? context.fluid->sample(x, context.time).surface_z : 0.0;
      buoyant_height = std::min(x.z() - surface, 0.0);
    }
    energy += scale * (n.mass * x.z() - n.displaced_mass * buoyant_height);
  }
  return energy;
}

void HermiteAttachmentLoads::add_dynamic(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                         const AttachmentLoadContext& context, Eigen::Ref<Eigen::VectorXd> force,
                                         math::BandMatrix* tangent, const HermiteDofMap& dof_map,
                                         const TangentWeights& weights) const {
  const double scale = context.load_factor * point_fraction_ * gravity_;
  for (const NodeAttachment& n : nodes_) {
    const int slot = 6 * n.node;
    const NodeFluid fluid = node_fluid(q.segment<3>(slot), context);
    force[slot + 2] += scale * (n.mass - (fluid.submerged ? n.displaced_mass : 0.0));
    if (!fluid.wetted) continue;
    const Eigen::Vector3d m = q.segment<3>(slot + 3);
    const Eigen::Vector3d t = m.norm() > 0.0 ? Eigen::Vector3d(m.normalized()) : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d w = fluid.sample.velocity - v.segment<3>(slot);
    const Eigen::Vector3d w_t = t.dot(w) * t, w_n = w - w_t;
    const double speed_n = w_n.norm(), speed_t = w_t.norm();
    const Eigen::Vector3d external = n.drag_normal * speed_n * w_n + n.drag_axial * speed_t * w_t +
                                     n.inertia_mass * fluid.sample.acceleration;
    force.segment<3>(slot) -= external;
    if (!tangent || weights.damping == 0.0) continue;
    // d(-f_ext)/dv = dF/dw: dn (|w_n| P + w_n w_n^T / |w_n|) + 2 da |w_t| t t^T.
    const Eigen::Matrix3d tt = t * t.transpose();
    Eigen::Matrix3d d_drag = 2.0 * n.drag_axial * speed_t * tt;
    if (speed_n > 0.0)
      d_drag += n.drag_normal * (speed_n * (Eigen::Matrix3d::Identity() - tt) + w_n * w_n.transpose() / speed_n);
    dof_map.add_position_block(*tangent, weights.damping * d_drag, n.node);
  }
}

}  // namespace cabledyn::line
