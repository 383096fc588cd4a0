#include "cabledyn_core/statics/hermite_minimiser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cabledyn_core/math/band_cholesky.hpp"
#include "cabledyn_core/math/band_matrix.hpp"

namespace cabledyn::statics {
namespace {

double tributary_length(const line::HermiteLine& line, int node) {
  const auto& elements = line.elements();
  double length = 0.0;
  if (node > 0) length += 0.5 * elements[node - 1].params.unstretched_length;
  if (node < line.element_count()) length += 0.5 * elements[node].params.unstretched_length;
  return length;
}

}  // namespace

double hermite_force_scale(const line::HermiteLine& line, const line::HermiteStaticOptions& options,
                           const Eigen::VectorXd& q, double tolerance) {
  double scale = 1.0, stiffest = 0.0, reference = 0.0;
  for (const auto& element : line.elements()) {
    const double L0 = element.params.unstretched_length;
    scale = std::max(scale, std::abs(options.load_factor * element.submerged_weight) * L0);
    stiffest = std::max(stiffest, element.params.axial_stiffness / L0);
    reference = std::max(reference, L0);
  }
  if (options.nodal_loads) scale = std::max(scale, options.nodal_loads->cwiseAbs().maxCoeff());
  for (int i = 0; i < line.node_count(); ++i)
    reference = std::max(reference, q.segment<3>(6 * i).cwiseAbs().maxCoeff());
  // Round-off floor of the axial forces: EA/L0 times the rounding of a coordinate x_ref is the
  // smallest residual a Newton step can resolve, so the tolerance is not asked below it.
  const double round_off = 16.0 * std::numeric_limits<double>::epsilon() * stiffest * reference / tolerance;
  return std::max(scale, round_off);
}

double hermite_residual_norm(const line::HermiteLine& line, const Eigen::VectorXd& residual,
                             const line::HermiteDofMap& dof_map, double force_scale) {
  double norm = 0.0;
  const std::span<const int> index = dof_map.index();
  for (int i = 0; i < line.dof_count(); ++i) {
    if (index[i] < 0) continue;
    const bool tangent_dof = (i % 6) >= 3;
    const double scale = tangent_dof ? force_scale * tributary_length(line, i / 6) : force_scale;
    norm = std::max(norm, std::abs(dof_map.component(residual, i)) / scale);
  }
  return norm;
}

HermiteMinimiserResult minimise_hermite_energy(const line::HermiteLine& line, Eigen::VectorXd& q,
                                               const line::HermiteDofMap& dof_map,
                                               const line::HermiteStaticOptions& options,
                                               const HermiteMinimiserSettings& settings) {
  HermiteMinimiserResult result;
  const int n = dof_map.free_count();
  const int dofs = line.dof_count();
  result.force_scale = hermite_force_scale(line, options, q, settings.tolerance);
  Eigen::VectorXd residual(dofs), trial_residual(dofs), trial(dofs);
  if (n == 0) {
    line.evaluate_static(q, options, residual, nullptr, dof_map);
    result.converged = true;
    return result;
  }
  const int kd = std::max(line.bandwidth(dof_map.index()), 1);
  math::BandMatrix tangent(n, kd, kd);
  math::BandMatrix shifted(n, kd, kd);
  math::BandCholesky cholesky(n, kd);
  Eigen::VectorXd gradient(n), step(n);

  line.evaluate_static(q, options, residual, &tangent, dof_map);
  double norm = hermite_residual_norm(line, residual, dof_map, result.force_scale);
  double energy = line.static_energy(q, options, &dof_map);

  for (result.iterations = 0; result.iterations < settings.max_iterations; ++result.iterations) {
    result.residual_norm = norm;
    if (norm <= settings.tolerance) {
      result.converged = true;
      return result;
    }
    dof_map.gather(residual, gradient);

    // The tangent shifted by tau I until it is positive definite: a descent direction.
    double largest_diagonal = 0.0;
    for (int i = 0; i < n; ++i) largest_diagonal = std::max(largest_diagonal, std::abs(tangent.get(i, i)));
    double shift = 0.0;
    bool factored = false;
    for (int attempt = 0; attempt < 40 && !factored; ++attempt) {
      shifted = tangent;
      if (shift > 0.0)
        for (int i = 0; i < n; ++i) shifted.add(i, i, shift);
      factored = cholesky.factorize(shifted).positive_definite;
      if (!factored) shift = shift == 0.0 ? std::max(1e-8 * largest_diagonal, 1e-12) : 10.0 * shift;
    }
    if (!factored) return result;
    if (shift > 0.0) ++result.shifted_factorisations;
    step = -gradient;
    cholesky.solve_in_place(step);

    const double slope = gradient.dot(step);  // < 0: a descent direction
    double alpha = 1.0;
    bool accepted = false;
    for (int backtrack = 0; backtrack <= settings.max_backtracks; ++backtrack) {
      trial = q;
      dof_map.add_scaled(step, alpha, trial);
      line.evaluate_static(trial, options, trial_residual, nullptr, dof_map);
      const double trial_norm = hermite_residual_norm(line, trial_residual, dof_map, result.force_scale);
      const double trial_energy = line.static_energy(trial, options, &dof_map);
      // Near equilibrium the energy differences drown in round-off and the contact law is only
      // piecewise smooth: a full step on the unshifted tangent that halves the residual is
      // Newton's step and is taken as it is.
      const bool newton_step = alpha == 1.0 && shift == 0.0 && trial_norm <= 0.5 * norm;
      const bool sufficient_decrease = trial_energy <= energy + settings.armijo_slope * alpha * slope;
      if (std::isfinite(trial_energy) && (newton_step || sufficient_decrease)) {
        accepted = true;
        q = trial;
        energy = trial_energy;
        break;
      }
      alpha *= 0.5;
    }
    if (!accepted) return result;
    line.evaluate_static(q, options, residual, &tangent, dof_map);
    norm = hermite_residual_norm(line, residual, dof_map, result.force_scale);
  }
  result.residual_norm = norm;
  result.converged = norm <= settings.tolerance;
  return result;
}

}  // namespace cabledyn::statics
