#include "cabledyn_core/model/coupled_derivatives.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/band_lu.hpp"
#include "cabledyn_core/math/band_matrix.hpp"

namespace cabledyn::model {

dynamics::EndLoads mass_condensed_end_loads(const line::TensionLine& line,
                                            const dynamics::TensionLineState& state,
                                            const env::FluidField* fluid, double t) {
  const int n = line.dof_count();
  const int interior = n - 6;
  const std::vector<int> all = line.all_dofs_map();
  const int width = line.bandwidth(all);

  std::vector<env::FluidSample> samples(static_cast<std::size_t>(line.node_count()));
  if (fluid != nullptr) line.sample_fluid(*fluid, state.q, t, samples);
  line::EvaluationOptions options;
  options.hydrodynamics = true;  // as the model's steppers
  options.time = t;
  if (line.has_friction()) options.friction = {line::FrictionMode::kStickSlip, &state.friction_anchors, nullptr};

  math::BandMatrix stiffness(n, width, width), damping(n, width, width), mass(n, width, width);
  Eigen::VectorXd residual(n);
  const line::LineKinematicsView kinematics{state.q, state.v, state.a};
  line.evaluate(kinematics, samples, options, residual, &stiffness, all, {0.0, 1.0, 0.0}, {});
  line.evaluate(kinematics, samples, options, residual, &damping, all, {0.0, 0.0, 1.0}, {});
  line.assemble_mass(state.q, samples, options.hydrodynamics, mass, all);

  const std::array<int, 6> ends{0, 1, 2, n - 3, n - 2, n - 1};
  const auto entry = [](const math::BandMatrix& m, int row, int col) {
    return m.in_band(row, col) ? m.get(row, col) : 0.0;
  };

  // X_cc - M_cf Y with Y = M_ff^-1 X_fc: the interior accelerations that cancel the
  // interior residual change X_fc of an end perturbation.
  math::BandLu lu(std::max(interior, 1), width, width);
  if (interior > 0) {
    math::BandMatrix m_ff(interior, width, width);
    for (int i = 0; i < interior; ++i)
      for (int j = std::max(0, i - width); j <= std::min(interior - 1, i + width); ++j)
        m_ff.set(i, j, mass.get(i + 3, j + 3));
    if (!lu.factorize(m_ff).ok)
      throw ConvergenceError(line.name(), "coupled-load derivatives",
                             "cannot eliminate the interior accelerations: the interior mass matrix is singular");
  }
  const auto condensed = [&](const math::BandMatrix& x) {
    Eigen::MatrixXd y(interior, 6);
    for (int c = 0; c < 6; ++c)
      for (int i = 0; i < interior; ++i) y(i, c) = entry(x, i + 3, ends[c]);
    if (interior > 0) lu.solve_in_place(y);
    Eigen::Matrix<double, 6, 6> result;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        double value = entry(x, ends[r], ends[c]);
        for (int i = 0; i < interior; ++i) value -= entry(mass, ends[r], i + 3) * y(i, c);
        result(r, c) = value;
      }
    return result;
  };

  dynamics::EndLoads loads;
  loads.force << -residual.segment<3>(0), -residual.segment<3>(n - 3);
  loads.d_dq = -condensed(stiffness);
  loads.d_dv = -condensed(damping);
  loads.d_da = -condensed(mass);
  return loads;
}

}  // namespace cabledyn::model
