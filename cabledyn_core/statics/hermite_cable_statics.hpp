// Static equilibrium of a bending cable held at both ends ("continuation cable_statics"):
// spec "Static equilibrium / Hermite path", steps 1 to 4.
//   1. the exact EI = 0 seed from the multi-segment extensible catenary (signed weight, so
//      buoyant sections are included; the dry weight above the still waterline z = 0, the
//      sections split where the profile crosses it) through the endpoints, on the seabed or in
//      mid-water, solved in the chord's vertical plane;
//   2. continuation in lambda EI from a fraction whose bending length is below a quarter of the
//      shortest element up to 1, each stage an energy minimisation (statics/hermite_minimiser);
//   3. the polish on the deck mesh at the static tolerance, a residual floor accepted at 1e-6
//      (1e-5 on the seabed) and reported;
//   4. the physical-branch audit: stable (positive definite tangent), unfolded
//      (L0 kappa <= 0.7), clear of self-contact; element-mean compression reported.
// A route that fails on a deck mesh too coarse for the bending length is repeated on a refined
// mesh (or one graded toward a restrained end); with adaptive_mesh True a fragile state is split
// and polished (statics/hermite_adaptive_mesh); a compressed state is split before it is
// rejected (tensile_safety True); the fallback list (continuation in buoyancy for a
// net-buoyant line, mesh sequencing) follows a failing route, and `sequenced` runs the mesh
// sequencing first (statics/hermite_mesh, statics/hermite_static_route).
// Pinned, rotational-spring and Rigid ends (spec "End connections (Hermite lines)": the
// springs are part of the energy at full value in every stage, a Rigid tangent is on its ray
// from the seed on), still water with the buoyancy lost above z = 0 recovered
// (line/hermite_waterline) (docs/theory_hermite_cable.md lists what remains).
// ATTACHMENTS (line/hermite_attachments): the routes solve the line with every attachment's
// net weight smeared over the elements at its node, then a continuation in the point fraction
// carries the weights to their nodes, the audit run on the discrete loads.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/base/message_sink.hpp"
#include "cabledyn_core/line/hermite_line.hpp"

namespace cabledyn::statics {

/// cable_statics: the route tried first (docs/options.md).
enum class HermiteStaticsRoute {
  kContinuation,  ///< continuation in EI on the deck mesh (refined when too coarse), then the fallbacks
  kSequenced,     ///< mesh sequencing first, the continuation route as its fallback
};

struct HermiteCableStaticsSettings {
  HermiteStaticsRoute route{HermiteStaticsRoute::kContinuation};
  /// tensile_safety True: element-mean compression is split (step 4) and then rejected by name.
  bool reject_compression{false};
  double tensile_strain_tolerance{2e-6};
  /// The elements a splitting may reach, as a multiple of the element count it starts from.
  int split_element_budget_factor{4};
  /// adaptive_mesh True: a fragile state (statics/hermite_adaptive_mesh) has its fragile
  /// elements split and is polished again, up to adaptive_passes passes and the element budget;
  /// a mesh still fragile at that cap is reported (a note), not rejected.
  bool adaptive_mesh{false};
  int adaptive_passes{4};
  /// Step 3: a deck-mesh state compressed at a rotationally restrained end whose boundary layer
  /// is shorter than its element is solved again on the mesh graded toward that end. Switched
  /// off only by tests, to measure the deck mesh alone.
  bool grade_compressed_restrained_end{true};
  /// Verification hook: the continuation route (with its refinements) is treated as failed,
  /// so that the fallback list runs. Never set outside tests.
  bool skip_continuation_route_for_test{false};
  /// The dynamic relative tolerance; the static one is min(1e-6, this).
  double dynamic_tolerance{1e-8};
  /// Growth of lambda from one continuation stage to the next.
  double continuation_growth{10.0};
  int max_stage_iterations{400};
  /// END CONNECTIONS of the two ends, directions in global axes at the static pose.
  line::HermiteEndConnections connections;
};

struct HermiteCableStatics {
  /// The mesh q lives on when it is not the line's own (refined, graded, split or sequenced
  /// onto another mesh; spec step 3: the refined mesh is the line's mesh from then on); null:
  /// the line's own mesh.
  std::unique_ptr<line::HermiteLine> mesh;
  const line::HermiteLine& line_or(const line::HermiteLine& own) const { return mesh ? *mesh : own; }
  std::string route;                 ///< the route that gave the state, for the report
  std::vector<std::string> routes_failed;  ///< the routes tried before it and how each failed
  std::vector<std::string> notes;    ///< warnings of the accepted route (residual floor, ...)
  int split_passes{0};               ///< compression splitting passes (step 4)
  int adaptive_passes{0};            ///< adaptive_mesh splitting passes that were polished
  Eigen::VectorXd q;                 ///< the equilibrium, 6 n (of line_or(line))
  Eigen::Vector3d end_a_force;       ///< force the line exerts on its End A support, N
  Eigen::Vector3d end_b_force;       ///< force the line exerts on its End B support, N
  /// The connection moment the line exerts on the object holding End A / End B (N m; zero at a
  /// pinned end).
  Eigen::Vector3d end_a_moment{Eigen::Vector3d::Zero()};
  Eigen::Vector3d end_b_moment{Eigen::Vector3d::Zero()};
  std::vector<double> node_curvature;    ///< 1/m, larger one-sided value per node
  std::vector<double> element_mean_axial_force;  ///< N
  int stages{0};                     ///< continuation stages including the polish
  int iterations{0};                 ///< minimiser iterations summed over the stages
  double residual_norm{0.0};         ///< dimensionless per-DOF norm of the polish
  double accepted_tolerance{0.0};    ///< the tolerance the polish met
  double largest_fold{0.0};          ///< max L0 kappa over the elements
  double most_compressive_mean{0.0}; ///< min of the three-element mean axial force, N
  int grounded_nodes{0};             ///< nodes in contact with the seabed
  std::string seed;                  ///< the catenary regime of the seed
};

/// Solves the static equilibrium with both end positions held at r_a (End A) and r_b (End B)
/// and their tangents restrained as settings.connections say (pinned by default). The state
/// may live on another mesh than the line's (result.mesh), reported through messages.
/// Throws ConvergenceError naming the line, the stage (lambda) and the residual when no route
/// converges, AdmissibilityError naming the line when the audit rejects every route's state
/// (unstable, folded, self-contact) or, with reject_compression, the compression that
/// splitting does not relieve; the message lists the routes tried. Whatever the catenary seed
/// throws (a span the line cannot hang across) passes through with the line's name.
HermiteCableStatics solve_hermite_cable_statics(const line::HermiteLine& line,
                                                const Eigen::Vector3d& r_a,
                                                const Eigen::Vector3d& r_b,
                                                const HermiteCableStaticsSettings& settings = {},
                                                MessageSink* messages = nullptr);

/// Step 1 alone: the Hermite state of the catenary through r_a and r_b (positions at the node
/// arc lengths, tangents m = (1 + T/EA) t along the profile). seed_regime gets its name.
Eigen::VectorXd hermite_catenary_seed(const line::HermiteLine& line, const Eigen::Vector3d& r_a,
                                      const Eigen::Vector3d& r_b, std::string* seed_regime = nullptr);

}  // namespace cabledyn::statics
