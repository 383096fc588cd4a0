// Lumped attachments of a bending cable (ATTACHMENTS: buoyancy modules, clump weights), each a
// point load at the node nearest its arc length, not an object of its own (docs/deck_format.md
// "ATTACHMENTS", docs/theory_hermite_cable.md "Attachments").
//
// At its node an attachment adds: the net weight (M - rho V) g downward (above the free surface
// the weight M g alone); a constant translational mass M + Ca rho V, folded into the node's
// block of the element mass (so every user of the line's mass sees it); the fluid inertia
// rho V (1 + Ca) du/dt; and the drag 1/2 rho (CdA |w_n| w_n + CdAx |w_t| w_t) on the relative
// velocity w = u - v split on the node's tangent direction m / |m|. Above the surface it has
// no drag and no fluid inertia. No seabed contact of its own: the node's contact acts.
// The tangent has the drag's exact velocity derivative; the derivative through the tangent
// direction (and through the fluid's gradient) is omitted.
//
// The static solve starts from the same weights smeared over the one or two elements at each
// node (point_fraction 0) and carries them to the nodes by continuation (point_fraction -> 1),
// statics/hermite_cable_statics.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/env/environment.hpp"
#include "cabledyn_core/env/fluid_field.hpp"
#include "cabledyn_core/line/hermite_dof_map.hpp"
#include "cabledyn_core/line/hermite_element.hpp"
#include "cabledyn_core/line/tension_line.hpp"
#include "cabledyn_core/math/band_matrix.hpp"

namespace cabledyn::line {

/// One attachment (one row, or one member of a first:pitch:last series).
struct HermiteAttachment {
  double arc_length{0.0};  ///< unstretched arc length from End A, m
  double mass{0.0};        ///< dry mass, kg
  double volume{0.0};      ///< displaced volume, m^3
  double cda{0.0};         ///< drag area normal to the line, m^2
  double ca{0.0};          ///< added-mass coefficient on rho V, every direction
  double cdax{0.0};        ///< drag area along the line, m^2
};

/// A line's attachments and how their weights are applied.
struct HermiteAttachmentSet {
  std::vector<HermiteAttachment> attachments;
  /// The fraction of each net weight applied at its node; the rest is a uniform load over the
  /// element(s) at that node (the smeared start of the statics). 1: the discrete loads.
  double point_fraction{1.0};
};

/// The attachments that landed on one node, summed.
struct NodeAttachment {
  int node{0};
  double mass{0.0};            ///< dry mass M, kg
  double displaced_mass{0.0};  ///< rho V, kg
  double added_mass{0.0};      ///< Ca rho V, kg
  double inertia_mass{0.0};    ///< rho V (1 + Ca), kg: the fluid-inertia coefficient
  double drag_normal{0.0};     ///< 1/2 rho CdA, kg/m
  double drag_axial{0.0};      ///< 1/2 rho CdAx, kg/m
};

/// What an evaluation passes to the attachment loads (a slice of HermiteStaticOptions).
struct AttachmentLoadContext {
  double load_factor{1.0};
  /// The weight rule above the surface (HermiteStaticOptions::buoyancy_recovery): off, every
  /// attachment carries its net weight.
  bool surface_rule{false};
  const env::FluidField* fluid{nullptr};  ///< drag, fluid inertia, the surface; null: none
  double time{0.0};
};

class HermiteAttachmentLoads {
 public:
  HermiteAttachmentLoads() = default;
  /// Resolves each attachment to the node nearest its arc length. Throws InputError naming
  /// the line and the attachment for a non-finite or negative value, an arc beyond the line,
  /// an attachment that adds nothing, or a point_fraction outside [0, 1].
  HermiteAttachmentLoads(const std::string& line_name, const HermiteAttachmentSet& set,
                         const std::vector<double>& node_arc_length, const env::Environment& environment);

  bool empty() const noexcept { return nodes_.empty(); }
  const std::vector<NodeAttachment>& nodes() const noexcept { return nodes_; }
  /// The largest distance (m, unstretched arc) between an attachment and its node.
  double largest_offset() const noexcept { return largest_offset_; }
  double point_fraction() const noexcept { return point_fraction_; }
  /// Net weight of all attachments, (M - rho V) g summed (N, + down).
  double total_net_weight() const noexcept;
  /// The largest of any node's dry weight M g and buoyancy rho V g (N): a force scale.
  double largest_nodal_weight() const noexcept;

  /// The smeared part (1 - point_fraction) of each net weight per unit unstretched length of
  /// each element (N/m, + down), spread over the elements at its node by their lengths.
  std::vector<double> smeared_weight(const std::vector<double>& element_length) const;
  /// Adds M + Ca rho V to the node's translational block of one element mass at that node.
  void add_masses(std::vector<Mat12>& element_mass) const;

  /// The point weights (their point_fraction) as external loads: residual -= f_ext. Their
  /// tangent is zero (the surface switch is a step).
  void add_static(const Eigen::VectorXd& q, const AttachmentLoadContext& context,
                  Eigen::Ref<Eigen::VectorXd> residual) const;
  /// The potential of the point weights (J): M g z - rho V g min(z - surface, 0), scaled.
  double static_energy(const Eigen::VectorXd& q, const AttachmentLoadContext& context) const;
  /// The dynamic loads: force -= f_ext (weight, drag, fluid inertia); tangent (if not null)
  /// += weights.damping d(-f_ext)/dv through dof_map.
  void add_dynamic(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const AttachmentLoadContext& context,
                   Eigen::Ref<Eigen::VectorXd> force, math::BandMatrix* tangent, const HermiteDofMap& dof_map,
                   const TangentWeights& weights) const;

 private:
  double gravity_{0.0};
  double point_fraction_{1.0};
  double largest_offset_{0.0};
  std::vector<NodeAttachment> nodes_;
};

}  // namespace cabledyn::line
