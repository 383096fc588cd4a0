// One stage of the Hermite static solve: minimise the total potential energy of a bending
// cable over its free DOFs. spec: "Static equilibrium / Hermite path", step 2 (each stage a
// modified Newton iteration: the tangent shifted until a banded Cholesky factorisation
// succeeds, so every direction descends; Armijo on the energy; full Newton steps on the
// complete tangent close to equilibrium) and step 3's dimensionless per-DOF norm.
//
// The continuation in EI, the seed and the audit that call this stage are built on it.
#pragma once

#include <span>

#include <Eigen/Core>

#include "cabledyn_core/line/hermite_line.hpp"

namespace cabledyn::statics {

struct HermiteMinimiserSettings {
  /// Converged when every free translational residual is below tolerance x force scale and
  /// every free tangent residual below tolerance x force scale x the node's tributary length.
  double tolerance{1e-9};
  int max_iterations{200};
  int max_backtracks{30};     ///< Armijo halvings of one step
  double armijo_slope{1e-4};  ///< sufficient-decrease fraction of the directional derivative
};

struct HermiteMinimiserResult {
  bool converged{false};
  int iterations{0};
  int shifted_factorisations{0};  ///< iterations whose tangent needed a diagonal shift
  double residual_norm{0.0};      ///< the dimensionless per-DOF norm at the end
  double force_scale{0.0};        ///< N, the norm's force scale
};

/// Minimises line.static_energy (with dof_map's end springs) over dof_map's free coordinates;
/// the others keep the values they have in q (prescribed ends; a Rigid end's tangent moves
/// only along its ray, so q must start on it: HermiteDofMap::project). q is
/// updated in place with the last accepted iterate. Never throws on non-convergence (the
/// result says so); throws AdmissibilityError from the element on a singular tangent.
HermiteMinimiserResult minimise_hermite_energy(const line::HermiteLine& line, Eigen::VectorXd& q,
                                               const line::HermiteDofMap& dof_map,
                                               const line::HermiteStaticOptions& options,
                                               const HermiteMinimiserSettings& settings = {});

/// The dimensionless per-DOF residual norm of step 3 (see HermiteMinimiserSettings).
double hermite_residual_norm(const line::HermiteLine& line, const Eigen::VectorXd& residual,
                             const line::HermiteDofMap& dof_map, double force_scale);

/// Force scale of the norm: the largest of 1 N, the largest element weight |w| L0, the largest
/// prescribed nodal load, and the round-off floor 16 eps max(EA/L0) x_ref / tolerance of the
/// axial forces (x_ref the largest coordinate magnitude of q or element length), as the spec
/// bounds the dynamic force scale ("Time integration"), so that no tolerance is asked below
/// what a Newton step can resolve.
double hermite_force_scale(const line::HermiteLine& line, const line::HermiteStaticOptions& options,
                           const Eigen::VectorXd& q, double tolerance);

}  // namespace cabledyn::statics
