// One EI = 0 line: sections meshed into two-node tension elements (3 DOF per node), and the
// evaluation of its residual and tangent at a state. spec: "Kinematics and discretisation",
// "The EI = 0 tension element", "Hydrodynamic loads", "Seabed contact" (normal contact on a level
// floor or a bathymetry and the friction springs: line/tension_line_seabed.cpp, docs/seabed.md).
//
// Nodes are numbered from End A (node 0, the fairlead or top) to End B (the anchor); DOF
// 3 i + k is coordinate k of node i. Both end nodes are prescribed at this level: a fixed,
// coupled or vessel end by its motion, an end on a point or body by the junction solve that
// owns that object (docs/theory_ei0_line.md). The line returns the reactions at its ends.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/env/environment.hpp"
#include "cabledyn_core/env/fluid_field.hpp"
#include "cabledyn_core/line/tension_element.hpp"
#include "cabledyn_core/load/morison.hpp"
#include "cabledyn_core/load/seabed_friction.hpp"
#include "cabledyn_core/math/band_matrix.hpp"

namespace cabledyn::line {

/// Properties of a line type as the deck gives them (EI = 0).
struct TensionLineType {
  std::string name;
  double diameter{0.0};         ///< m, hydrodynamic and contact diameter
  double mass_per_length{0.0};  ///< rho_A, kg per unstretched m (dry)
  double axial_stiffness{0.0};  ///< EA, N
  double axial_damping{0.0};    ///< BA, N s; negative: -zeta, a target damping ratio
  double cd_normal{0.0}, cd_tangential{0.0}, ca_normal{0.0}, ca_tangential{0.0};
};

/// Dry mass per unstretched metre of an EQUIVALENT BUOYANCY row that gives the submerged
/// weight w (N/m, + down) and the diameter d: rho_A = w / g + rho A, A = pi d^2 / 4.
/// spec: "Buoyancy and wetting".
double dry_mass_from_submerged_weight(double submerged_weight, double diameter,
                                      double water_density, double gravity);

/// Throws InputError naming object and the column unless the line type's properties are in
/// range (Diam, MassDenInAir, EA positive; BA finite; Cd_n, Cd_t, Ca_n, Ca_t non-negative).
/// Shared by the EI = 0 and the Hermite lines.
void validate_line_type(const std::string& object, const TensionLineType& type);

/// A section: a run of one line type meshed into equal elements.
struct LineSection {
  TensionLineType type;
  double length{0.0};  ///< unstretched, m
  int segments{1};     ///< NumSegs
};

/// What one element of the mesh carries.
struct TensionElementData {
  TensionElementParams params;
  load::HydroCoefficients hydro;
  double submerged_weight{0.0};  ///< w = (rho_A - rho A) g, N per unstretched m (+ down)
  int section{0};
};

/// Position, velocity and acceleration of every node (3 n each).
struct LineKinematics {
  Eigen::VectorXd q, v, a;
};

/// A borrowed view of a state's three vectors, so evaluating a state copies nothing.
struct LineKinematicsView {
  const Eigen::VectorXd& q;
  const Eigen::VectorXd& v;
  const Eigen::VectorXd& a;
  LineKinematicsView(const Eigen::VectorXd& q_in, const Eigen::VectorXd& v_in,
                     const Eigen::VectorXd& a_in)
      : q(q_in), v(v_in), a(a_in) {}
  LineKinematicsView(const LineKinematics& state)  // NOLINT: implicit by design
      : q(state.q), v(state.v), a(state.a) {}
};

/// How an evaluation combines the operators into one tangent S = c_m M + c_q dR/dq + c_v dR/dv.
struct TangentWeights {
  double mass{0.0};
  double stiffness{1.0};
  double damping{0.0};
};

/// How seabed friction enters an evaluation (spec "Seabed contact"); applied only when the
/// line's environment has friction.
enum class FrictionMode {
  kNone,       ///< no friction force (statics without current, elastic checks)
  kStickSlip,  ///< the dynamic stick-slip springs to the state's anchors
  kCapped,     ///< the statics' smooth capped springs, displacement from a reference shape
  kMobilised,  ///< MAP++ / MoorPy: the full axial capacity mu_a N toward End B
};

struct FrictionEvaluation {
  FrictionMode mode{FrictionMode::kNone};
  /// Horizontal spring ends, (x, y) of every node (2 n): the anchors (kStickSlip) or the
  /// reference positions (kCapped). Unused by kNone and kMobilised.
  const Eigen::VectorXd* anchors{nullptr};
  /// kCapped only: one capacity per node (N) held fixed, which makes the law a potential force
  /// (the line-search base point of the statics); null: the capacity mu(d) N is live.
  const Eigen::VectorXd* frozen_capacity{nullptr};
};

/// The commanded unstretched length of a line's End-A element and its rate (CONTROL rows,
/// spec "Active line control"); not controlled: the element keeps its meshed length.
/// whole_line: the command is the whole line's unstretched length L and its rate instead (a
/// host's uniform pay-out, MoorDyn's SetLineUnstretchedLength/Vel): every element e is scaled
/// from its meshed length, L0_e = meshed_e (L / L_meshed), dL0_e/dt = meshed_e (dL/dt / L_meshed).
struct ElementLength {
  bool controlled{false};
  double length{0.0};  ///< L0, m (> 0 when controlled)
  double rate{0.0};    ///< dL0/dt, m/s
  bool whole_line{false};
};

struct EvaluationOptions {
  CompressionLaw law{CompressionLaw::tension_only()};
  /// Scales the external loads (weight, buoyancy, hydrodynamics) and the seabed stiffness:
  /// the load-continuation factor of the statics; 1 everywhere else.
  double load_factor{1.0};
  /// Include drag, added mass and fluid inertia (off for a vacuum or a pure elastic check).
  bool hydrodynamics{true};
  double time{0.0};
  FrictionEvaluation friction;
  /// When controlled: the End-A element is evaluated at this length and rate instead of the
  /// line's own (a step's alpha level, between the committed and the commanded length).
  ElementLength end_a_element{};
};

class TensionLine {
 public:
  /// Meshes the sections. Throws InputError naming the line, the section and the value if a
  /// length, segment count or property is out of range.
  TensionLine(std::string name, const std::vector<LineSection>& sections,
              const env::Environment& environment);

  const std::string& name() const noexcept { return name_; }
  int node_count() const noexcept { return static_cast<int>(elements_.size()) + 1; }
  int element_count() const noexcept { return static_cast<int>(elements_.size()); }
  int dof_count() const noexcept { return 3 * node_count(); }
  const std::vector<TensionElementData>& elements() const noexcept { return elements_; }
  const env::Environment& environment() const noexcept { return environment_; }
  double unstretched_length() const noexcept { return total_length_; }
  /// Largest |w| L0 of an element (N): the constant nodal load scale of the tolerances.
  double largest_element_weight() const noexcept { return largest_element_weight_; }
  /// Largest EA of the line's sections (N).
  double largest_axial_stiffness() const noexcept { return largest_axial_stiffness_; }
  /// Unstretched arc length of each node from End A.
  const std::vector<double>& node_arc_length() const noexcept { return node_arc_length_; }
  /// Seabed normal stiffness and damping of each node (N/m, N s/m), from kBot and cBot.
  const std::vector<double>& node_contact_stiffness() const noexcept { return contact_k_; }
  const std::vector<double>& node_contact_damping() const noexcept { return contact_c_; }

  /// The End-A element's meshed (base) unstretched length, m.
  double end_a_base_length() const noexcept { return end_a_base_length_; }
  /// The End-A element's current unstretched length and rate; controlled once set.
  ElementLength end_a_element() const noexcept;
  /// Sets the End-A element's unstretched length and its rate (CONTROL, spec "Active line
  /// control"). Its mass, weight, drag and added-mass length, the seabed contact shares of its
  /// two nodes, the node arc lengths and the line length follow; its BA keeps the resolution of
  /// the meshed length. Throws InputError naming the line and the value, and leaves the line
  /// unchanged, unless length is positive and finite and rate finite.
  void set_end_a_element(double length, double rate);
  /// The line's meshed unstretched length (the sum of its sections), m.
  double meshed_length() const noexcept { return meshed_length_; }
  /// The line's current command: the End-A element's (end_a_element()) or, once a whole-line
  /// command was set, the whole line's length and rate (whole_line).
  ElementLength commanded_length() const noexcept;
  /// Sets a command: set_end_a_element for an End-A one; for a whole-line one every element is
  /// scaled from its meshed length (ElementLength), with everything set_end_a_element lists
  /// following (BA keeps its resolution). Not controlled: a whole-line line goes back to its
  /// meshed lengths, any other is unchanged. Throws InputError
  /// naming the line and the value, and leaves the line unchanged, unless the length is
  /// positive and finite and the rate finite, or for a whole-line command on a line whose
  /// End-A element is already controlled (or the other way round).
  void set_commanded_length(const ElementLength& command);
  /// Sets EA of every element (a host's SetLineConstantEA): the tension law uses it from now
  /// on; BA keeps its resolution. Throws InputError naming the line unless positive and finite.
  void set_axial_stiffness(double axial_stiffness);
  /// The EA a host set (set_axial_stiffness), NaN while every element has its section's.
  double host_axial_stiffness() const noexcept { return host_axial_stiffness_; }
  /// Puts back each element's section EA (a restored state without a host EA).
  void reset_axial_stiffness();

  /// DOF map that keeps every DOF (identity): for end-reaction derivatives.
  std::vector<int> all_dofs_map() const;
  /// DOF map that removes the end nodes (prescribed) and numbers the rest node by node.
  std::vector<int> interior_dofs_map() const;
  /// Half-bandwidth of the assembled operator for a DOF map (5 node by node).
  int bandwidth(std::span<const int> dof_map) const;

  /// Residual R = M(q) a + f_int(q, v) - f_ext(q, v, t) of every DOF (3 n), with the loads
  /// sampled from fluid (one sample per node), and optionally the tangent
  /// S = weights.mass M + weights.stiffness dR/dq + weights.damping dR/dv assembled into
  /// tangent through dof_map (entries -1 are skipped). element_tension, if not empty, gets
  /// each element's reported tension (elastic plus damping, N).
  /// tangent is zeroed first. Performs no heap allocation.
  void evaluate(const LineKinematicsView& state, std::span<const env::FluidSample> fluid,
                const EvaluationOptions& options, Eigen::Ref<Eigen::VectorXd> residual,
                math::BandMatrix* tangent, std::span<const int> dof_map,
                const TangentWeights& weights, std::span<double> element_tension) const;

  /// Assembles the total mass M(q) = structural + added mass at the configuration q.
  void assemble_mass(const Eigen::VectorXd& q, std::span<const env::FluidSample> fluid,
                     bool hydrodynamics, math::BandMatrix& mass,
                     std::span<const int> dof_map) const;

  /// Potential energy of the static problem: strain energy, seabed penalty potential, the
  /// capped friction springs when their capacities are frozen (options.friction), and the
  /// potential of the constant loads (weight and buoyancy) plus frozen_force (e.g. a drag
  /// frozen at a line-search base point), all scaled as evaluate() scales them. Friction that
  /// is not a potential force (stick-slip, mobilised, live capped) is left out: pass it frozen.
  double static_energy(const Eigen::VectorXd& q, const EvaluationOptions& options,
                       const Eigen::VectorXd* frozen_force) const;

  /// True if the environment gives the line seabed friction.
  bool has_friction() const noexcept { return environment_.friction.active(); }
  /// Unit horizontal projection of node i's line axis, the chord through its neighbouring
  /// nodes (End A toward End B; one element at the ends); zero for a vertical axis.
  Eigen::Vector2d friction_axis(const Eigen::VectorXd& q, int node) const;
  /// The friction law's input at node i of a state: its stiffness scaled by load_factor, the
  /// normal reaction at the state, the coefficients and the axis.
  load::FrictionNode friction_node(const LineKinematicsView& state, int node,
                                   double load_factor = 1.0) const;
  /// Horizontal node positions (x, y) of q (2 n): the anchors of springs at rest.
  void horizontal_positions(const Eigen::VectorXd& q, Eigen::VectorXd& anchors) const;
  /// The friction force on every node (2 n, N) of a state under options (no derivatives).
  void friction_forces(const LineKinematicsView& state, const EvaluationOptions& options,
                       Eigen::VectorXd& force) const;
  /// Capacities mu(d) N of the capped springs at a state (one per node, N), d from the
  /// reference options.friction.anchors; for freezing at a line-search base point.
  void friction_capacities(const LineKinematicsView& state, const EvaluationOptions& options,
                           Eigen::VectorXd& capacity) const;
  /// Return mapping of the stick-slip anchors at a committed state (spec "Seabed contact"):
  /// sliding springs move their anchor to the capacity distance behind the node, nodes off the
  /// seabed take theirs along. anchors has 2 n entries. Allocates nothing.
  void return_map_friction(const LineKinematicsView& state, Eigen::VectorXd& anchors) const;

  /// Samples the fluid field at every node position of q at time t into samples.
  void sample_fluid(const env::FluidField& field, const Eigen::VectorXd& q, double t,
                    std::span<env::FluidSample> samples) const;

 private:
  /// Adds the seabed normal contact and friction of every node to residual and tangent.
  void add_seabed(const LineKinematicsView& state, const EvaluationOptions& options,
                  Eigen::Ref<Eigen::VectorXd> residual, math::BandMatrix* tangent,
                  std::span<const int> dof_map, const TangentWeights& weights) const;

  /// Seabed normal stiffness of node i from its elements' diameters and tributary lengths;
  /// with the End-A element at length_a (m).
  double contact_stiffness_of(int i, double length_a) const;
  /// Node i's contact stiffness in an evaluation (the End-A override moves nodes 0 and 1, a
  /// whole-line one every node).
  double contact_stiffness_in(int i, const EvaluationOptions& options) const;
  /// Node i's contact stiffness with every element at meshed length times scale.
  double scaled_contact_stiffness(int i, double scale) const;
  /// Recomputes the node arc lengths, the line length, the largest element weight and the
  /// contact shares of nodes first..last from the elements' current lengths.
  void update_length_dependents(int first_node, int last_node);

  std::string name_;
  env::Environment environment_;
  std::vector<TensionElementData> elements_;
  std::vector<double> node_arc_length_;
  std::vector<double> contact_k_;
  std::vector<double> contact_c_;
  double total_length_{0.0};
  double end_a_base_length_{0.0};
  bool end_a_controlled_{false};
  bool whole_line_controlled_{false};
  double whole_line_rate_{0.0};
  double meshed_length_{0.0};
  std::vector<double> meshed_element_length_;
  std::vector<double> section_axial_stiffness_;  // per element, as meshed
  double host_axial_stiffness_;                  // NaN: not set (initialised in the constructor)
  double largest_element_weight_{0.0};
  double largest_axial_stiffness_{0.0};
};

}  // namespace cabledyn::line
