// One bending cable (EI > 0): sections meshed into cubic-Hermite elements with 6 DOFs per node
// [r, m], and the evaluation of its static residual, tangent, energy and mass at a state.
// spec: "The cubic-Hermite bending element", "Linear elasticity", "Seabed contact" (on the
// nodal position DOFs only), the consistent self-weight of "Static equilibrium / Hermite path",
// "Linear algebra" (kl = ku = 11), and the buoyancy lost above the free surface of
// "Buoyancy and wetting" (line/hermite_waterline).
//
// Nodes are numbered from End A (node 0) to End B; DOF 6 i + k is coordinate k of r_i and
// DOF 6 i + 3 + k coordinate k of m_i, so element e owns the contiguous DOFs 6e .. 6e + 11.
// Which DOFs are prescribed (positions of held ends, the constrained tangent coordinates of a
// Rigid end) is the caller's choice, expressed by the DOF map it passes.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/env/environment.hpp"
#include "cabledyn_core/env/fluid_field.hpp"
#include "cabledyn_core/line/hermite_attachments.hpp"
#include "cabledyn_core/line/hermite_dof_map.hpp"
#include "cabledyn_core/line/hermite_element.hpp"
#include "cabledyn_core/line/hermite_hydro.hpp"
#include "cabledyn_core/line/hermite_waterline.hpp"
#include "cabledyn_core/line/tension_line.hpp"
#include "cabledyn_core/math/band_matrix.hpp"

namespace cabledyn::line {

/// A section of a bending cable: a line type with its bending stiffness, meshed into equal
/// elements, or into the given element lengths (a refined, graded or split mesh made by the
/// static solve: statics/hermite_mesh).
struct HermiteSection {
  TensionLineType type;
  double bending_stiffness{0.0};  ///< EI, N m^2 (> 0 selects the Hermite path)
  double length{0.0};             ///< unstretched, m
  int segments{1};                ///< NumSegs
  /// Unstretched element lengths End A to End B (m); empty: `segments` equal elements.
  /// Otherwise there are `segments` of them, each > 0, summing to `length` (to 1e-9 relative).
  std::vector<double> element_lengths;
};

struct HermiteQuadrature {
  int axial{4};    ///< axial_quadrature_order, 1..6
  int bending{4};  ///< bending_quadrature_order, 1..6
};

/// What one element of the mesh carries.
struct HermiteElementData {
  HermiteElementParams params;
  double submerged_weight{0.0};  ///< w = (rho_A - rho A) g, N per unstretched m (+ down)
  double diameter{0.0};          ///< m
  double buoyancy_per_length{0.0};  ///< rho g A, N/m: what the part above the surface loses
  load::HydroCoefficients hydro;
  int section{0};
};

/// Options of a static evaluation.
struct HermiteStaticOptions {
  /// Scales the distributed weight and buoyancy and the seabed stiffness (load continuation).
  double load_factor{1.0};
  /// Scales every element's EI: the continuation parameter lambda of the static solve.
  double bending_factor{1.0};
  /// Prescribed nodal loads (6 n: force on r, generalised force on m), added to f_ext
  /// unscaled; null for none.
  const Eigen::VectorXd* nodal_loads{nullptr};
  /// The fluid of the dynamic loads (drag, fluid inertia), sampled at each element's three
  /// Gauss points at `time`; null: no hydrodynamic loads (vacuum-like, or a statics).
  const env::FluidField* fluid{nullptr};
  double time{0.0};
  /// The buoyancy lost above the free surface (spec "Buoyancy and wetting", Hermite; the
  /// circular-segment band |h| < D/2 of "Static equilibrium / Hermite path";
  /// line/hermite_waterline): the surface is the fluid's elevation at each element's three
  /// Gauss points (a quadratic over the element) when `fluid` is given, else the still
  /// waterline z = 0. Scaled by load_factor with the weight. Off: the submerged weight acts on
  /// the whole line (a beam problem, or a line known to be submerged).
  bool buoyancy_recovery{false};
  /// The committed anchors (2 n) of the dynamics' seabed friction springs (line/hermite_friction;
  /// spec "Seabed contact"); null: no friction (the statics without a current). Read by
  /// evaluate_dynamic only.
  const Eigen::VectorXd* friction_anchors{nullptr};
};

class HermiteLine {
 public:
  /// Meshes the sections and puts each attachment on its nearest node (line/hermite_attachments:
  /// its mass folded into the element masses, the smeared part of its weight into the elements'
  /// submerged_weight). Throws InputError naming the line, the section (or attachment) and the
  /// value if a length, segment count, stiffness, quadrature order or attachment is out of range.
  HermiteLine(std::string name, const std::vector<HermiteSection>& sections,
              const env::Environment& environment, HermiteQuadrature quadrature = {},
              HermiteAttachmentSet attachments = {});

  const std::string& name() const noexcept { return name_; }
  int node_count() const noexcept { return static_cast<int>(elements_.size()) + 1; }
  int element_count() const noexcept { return static_cast<int>(elements_.size()); }
  int dof_count() const noexcept { return 6 * node_count(); }
  const std::vector<HermiteElementData>& elements() const noexcept { return elements_; }
  const env::Environment& environment() const noexcept { return environment_; }
  /// The sections and quadrature the mesh was built from (a refined mesh is built from them).
  const std::vector<HermiteSection>& sections() const noexcept { return sections_; }
  HermiteQuadrature quadrature() const noexcept { return quadrature_; }
  double unstretched_length() const noexcept { return total_length_; }
  /// Each node's normal contact stiffness (N/m) and damping (N s/m); zero without a seabed.
  const std::vector<double>& node_contact_stiffness() const noexcept { return contact_k_; }
  const std::vector<double>& node_contact_damping() const noexcept { return contact_c_; }
  /// True if the environment gives the line seabed friction (line/hermite_friction).
  bool has_friction() const noexcept { return environment_.friction.active() && environment_.has_seabed(); }
  /// Unstretched arc length of each node from End A.
  const std::vector<double>& node_arc_length() const noexcept { return node_arc_length_; }
  /// The attachments as given (a remeshed line is built from them) and as resolved to nodes.
  const HermiteAttachmentSet& attachment_set() const noexcept { return attachment_set_; }
  const HermiteAttachmentLoads& attachments() const noexcept { return attachments_; }

  /// The 12 DOFs of element e gathered from a line vector.
  Vec12 element_dofs(const Eigen::VectorXd& x, int e) const { return x.segment<12>(6 * e); }

  /// The straight, unstretched state from r_a toward r_b (tangents along the chord, |m| = 1,
  /// node spacing the unstretched lengths): the start of a beam problem.
  Eigen::VectorXd straight_state(const Eigen::Vector3d& r_a, const Eigen::Vector3d& direction) const;

  /// Half-bandwidth of the operator for a DOF map (11 when numbered node by node).
  int bandwidth(std::span<const int> dof_map) const;
  /// DOF map numbering every DOF not listed in `prescribed` node by node (-1 for those).
  std::vector<int> dof_map_without(std::span<const int> prescribed) const;

  /// Static residual R = f_int(q) - f_ext(q) of every DOF (6 n), the external loads being the
  /// consistent submerged self-weight (with options.buoyancy_recovery, less the buoyancy of
  /// the part above the surface), the seabed contact on the nodal positions and the
  /// prescribed nodal loads; optionally the tangent K = dR/dq assembled into tangent through
  /// dof_map (entries -1 skipped, a Rigid end reduced; tangent is zeroed first). The
  /// rotational springs of dof_map's end connections are part of R and K.
  void evaluate_static(const Eigen::VectorXd& q, const HermiteStaticOptions& options,
                       Eigen::Ref<Eigen::VectorXd> residual, math::BandMatrix* tangent,
                       const HermiteDofMap& dof_map) const;

  /// Dynamic force r = f_int(q, v) - f_ext(q, v) of every DOF (6 n): the element elastic and
  /// damping forces, the consistent submerged self-weight (with options.buoyancy_recovery,
  /// less the buoyancy of the part above the surface), the drag and fluid inertia of the
  /// submerged Gauss points when options.fluid is given, the seabed contact with its damping
  /// and, with options.friction_anchors, the stick-slip friction on the nodal positions
  /// (line/hermite_friction), and the prescribed nodal loads. Optionally the tangent weights.stiffness K_q + weights.damping K_v through
  /// dof_map (tangent is not zeroed: the caller adds its mass term first). element_axial_force,
  /// if not empty, gets each element's mean axial force including damping (N).
  void evaluate_dynamic(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                        const HermiteStaticOptions& options, Eigen::Ref<Eigen::VectorXd> force,
                        math::BandMatrix* tangent, const HermiteDofMap& dof_map,
                        const TangentWeights& weights) const;

  /// Element masses for a step: the structural mass plus the consistent added mass at q with
  /// the fluid of options at options.time (structural only without a fluid). into gets one
  /// block per element (resized once).
  void step_masses(const Eigen::VectorXd& q, const HermiteStaticOptions& options,
                   std::vector<Mat12>& into) const;
  /// One element's block of step_masses.
  Mat12 element_step_mass(const Eigen::VectorXd& q, int e, const HermiteStaticOptions& options) const;
  /// The buoyancy recovery of element e at q with the surface that options give (its load on
  /// the element's vertical DOFs, tangent and potential, unscaled by load_factor).
  WaterlineRecovery element_waterline(const Eigen::VectorXd& q, int e, const HermiteStaticOptions& options) const;

  /// The consistent mass of element e (computed once, at meshing).
  const Mat12& element_mass(int e) const { return element_mass_[e]; }

  /// M x for the structural consistent mass (6 n), element by element.
  void multiply_mass(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> out) const;

  /// Potential energy of the static problem: strain energy plus the seabed penalty potential
  /// minus the work of the constant loads plus, with options.buoyancy_recovery, the potential
  /// of the buoyancy lost above the surface; scaled as evaluate_static() scales them.
  /// With dof_map, the energy of its end springs is included.
  double static_energy(const Eigen::VectorXd& q, const HermiteStaticOptions& options,
                       const HermiteDofMap* dof_map = nullptr) const;

  /// Structural consistent mass through dof_map.
  void assemble_mass(math::BandMatrix& mass, const HermiteDofMap& dof_map) const;

  /// Peak curvature (1/m) of each element by the spec's search.
  std::vector<double> peak_curvature(const Eigen::VectorXd& q) const;
  /// Curvature at each node (1/m): the larger of the one-sided values of its two elements
  /// (the Hermite centreline is C^1, its curvature may jump at a node).
  std::vector<double> node_curvature(const Eigen::VectorXd& q) const;
  /// The tensile audit of a state (spec "Linear elasticity", tensile audit): the element-mean
  /// axial force averaged over each element and its two neighbours weighted by length (one
  /// neighbour at a line end), against -tolerance x the same elements' length-weighted EA.
  struct TensileAudit {
    bool compressed{false};   ///< some three-element mean is below its threshold
    int centre_element{-1};   ///< 0-based centre of the worst mean
    double mean_force{0.0};   ///< the worst (least) three-element mean, N
    double threshold{0.0};    ///< -tolerance x EA of that window, N
  };
  TensileAudit tensile_audit(const Eigen::VectorXd& q, double strain_tolerance) const;

  /// Element-mean axial force of each element (N): the three-point Gauss mean of the signed
  /// resultant EA (|r'| - 1), the force that enters equilibrium (spec "Linear elasticity").
  std::vector<double> element_mean_axial_force(const Eigen::VectorXd& q) const;

 private:
  std::string name_;
  env::Environment environment_;
  std::vector<HermiteSection> sections_;
  HermiteQuadrature quadrature_;
  std::vector<HermiteElementData> elements_;
  std::vector<double> node_arc_length_;
  std::vector<double> contact_k_;
  std::vector<double> contact_c_;
  // The surface elevation at element e's three hydrodynamic Gauss points (still water: 0).
  std::array<double, 3> surface_at(const Vec12& qe, int e, const HermiteStaticOptions& options) const;
  WaterlineRecovery waterline(const Vec12& qe, int e, const std::array<double, 3>& surface) const;

  AttachmentLoadContext attachment_context(const HermiteStaticOptions& options) const;

  std::vector<Mat12> element_mass_;
  double total_length_{0.0};
  HermiteAttachmentSet attachment_set_;
  HermiteAttachmentLoads attachments_;
};

}  // namespace cabledyn::line
