// Unit: the EI = 0 element with a moving unstretched length (CONTROL, spec "Active line
// control"): the damping acts on the true strain rate d(l/L0)/dt, its exact tangents with a
// nonzero dL0/dt against central differences, and the line-level End-A length override.
#include <gtest/gtest.h>

#include <random>

#include "cabledyn_core/line/tension_element.hpp"
#include "support/finite_difference.hpp"
#include "support/line_fixtures.hpp"

namespace cabledyn::line {
namespace {

using test::central_difference;
using test::relative_max_error;

TensionElementParams paid_out_element(double rate) {
  TensionElementParams params{.unstretched_length = 10.0, .axial_stiffness = 7.5e8, .axial_damping = 3.0e7,
                              .mass_per_length = 120.0};
  params.unstretched_length_rate = rate;
  return params;
}

TEST(TensionElementLengthRate, PayingOutAtConstantStrainCarriesNoDampingTension) {
  // l = (1 + eps) L0 and l' = (1 + eps) L0': the strain does not change.
  const double eps = 2e-3, rate = 0.3;
  const TensionElementParams params = paid_out_element(rate);
  Vec6 q, v;
  q << 0, 0, 0, 0, 0, -(1.0 + eps) * 10.0;
  v << 0, 0, 0, 0, 0, -(1.0 + eps) * rate;
  const TensionElementForces out = evaluate_tension_element(params, CompressionLaw::tension_only(), q, v);
  EXPECT_NEAR(out.elastic_tension, 7.5e8 * eps, 1e-6);
  EXPECT_NEAR(out.damping_tension, 0.0, 1e-9 * out.elastic_tension);
  // Held ends while the length grows: the strain falls at -(l/L0) L0'/L0, BA times that.
  v.setZero();
  const TensionElementForces held = evaluate_tension_element(params, CompressionLaw::tension_only(), q, v);
  EXPECT_NEAR(held.damping_tension, -3.0e7 * (1.0 + eps) * rate / 10.0, 1e-6);
}

TEST(TensionElementLengthRate, TangentsMatchCentralDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (double rate : {-0.4, 0.25}) {
    const TensionElementParams params = paid_out_element(rate);
    for (double stretch : {1.002, 0.8}) {
      Eigen::Vector3d direction(unit(rng), unit(rng), unit(rng));
      direction.normalize();
      Vec6 q, v;
      q.segment<3>(0) = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 30.0;
      q.segment<3>(3) = q.segment<3>(0) + 10.0 * stretch * direction;
      for (int k = 0; k < 6; ++k) v[k] = unit(rng);
      const auto law = CompressionLaw::tension_only();
      const TensionElementForces out = evaluate_tension_element(params, law, q, v);
      const auto kq = central_difference<6, 6>(
          [&](const Vec6& x) { return Vec6(evaluate_tension_element(params, law, x, v).internal_force); }, q, 10.0);
      const auto kv = central_difference<6, 6>(
          [&](const Vec6& x) { return Vec6(evaluate_tension_element(params, law, q, x).internal_force); }, v, 1.0);
      EXPECT_LT(relative_max_error(out.stiffness, kq, 1.0), 1e-6) << "rate " << rate << " stretch " << stretch;
      EXPECT_LT(relative_max_error(out.damping, kv, 1.0), 1e-6);
    }
  }
}

TEST(TensionElementLengthRate, TheLineOverrideEvaluatesAsASetLength) {
  // Evaluating with options.end_a_element equals setting the line's End-A element: the same
  // residual, tangent and tensions (weight, drag and added-mass lengths, contact shares).
  env::Environment environment;
  environment.water_depth = 30.0;
  TensionLineType type = test::line_type(0.1, 150.0, 8e8, -0.5);
  type.cd_normal = 1.2;
  type.ca_normal = 1.0;
  const TensionLine base = test::single_section_line(type, 60.0, 6, environment);
  TensionLine set = base;
  set.set_end_a_element(13.5, -0.2);
  const dynamics::TensionLineState state = test::state_along(base, [](double s) {
    return Eigen::Vector3d(55.0 * s, 0.0, -30.0 * s * s);  // End B on the seabed
  });
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(base.dof_count(), -0.2, 0.3);
  const LineKinematicsView kinematics{state.q, v, state.a};
  std::vector<env::FluidSample> fluid(static_cast<std::size_t>(base.node_count()));
  const std::vector<int> all = base.all_dofs_map();
  const int width = base.bandwidth(all);
  const auto evaluate = [&](const TensionLine& line, EvaluationOptions options, Eigen::VectorXd& residual,
                            math::BandMatrix& tangent, std::vector<double>& tension) {
    residual.resize(line.dof_count());
    tension.resize(static_cast<std::size_t>(line.element_count()));
    line.evaluate(kinematics, fluid, options, residual, &tangent, all, {2.0, 1.0, 0.5}, tension);
  };
  EvaluationOptions override_options;
  override_options.end_a_element = {true, 13.5, -0.2};
  Eigen::VectorXd r_set, r_override;
  math::BandMatrix s_set(base.dof_count(), width, width), s_override(base.dof_count(), width, width);
  std::vector<double> t_set, t_override;
  evaluate(set, {}, r_set, s_set, t_set);
  evaluate(base, override_options, r_override, s_override, t_override);
  EXPECT_LT((r_set - r_override).lpNorm<Eigen::Infinity>(), 1e-9 * r_set.lpNorm<Eigen::Infinity>());
  for (int i = 0; i < base.dof_count(); ++i)
    for (int j = std::max(0, i - width); j <= std::min(base.dof_count() - 1, i + width); ++j)
      EXPECT_NEAR(s_set.get(i, j), s_override.get(i, j), 1e-9 * (1.0 + std::abs(s_set.get(i, j))));
  for (std::size_t e = 0; e < t_set.size(); ++e) EXPECT_NEAR(t_set[e], t_override[e], 1e-9 * std::abs(t_set[e]));
  // And it differs from the meshed line (the override acts).
  Eigen::VectorXd r_base;
  math::BandMatrix s_base(base.dof_count(), width, width);
  std::vector<double> t_base;
  evaluate(base, {}, r_base, s_base, t_base);
  EXPECT_GT((r_base - r_set).lpNorm<Eigen::Infinity>(), 1.0);
  // The set line's derived data: length, arc lengths, contact shares of nodes 0 and 1.
  EXPECT_DOUBLE_EQ(set.unstretched_length(), 63.5);
  EXPECT_DOUBLE_EQ(set.node_arc_length()[1], 13.5);
  EXPECT_DOUBLE_EQ(set.node_arc_length().back(), 63.5);
  EXPECT_NEAR(set.node_contact_stiffness()[0], environment.seabed_stiffness * 0.5 * 0.1 * 13.5, 1e-9);
  EXPECT_NEAR(set.node_contact_stiffness()[1], environment.seabed_stiffness * 0.5 * 0.1 * (13.5 + 10.0), 1e-9);
  EXPECT_DOUBLE_EQ(set.node_contact_stiffness()[2], base.node_contact_stiffness()[2]);
  EXPECT_DOUBLE_EQ(set.end_a_base_length(), 10.0);
}

}  // namespace
}  // namespace cabledyn::line
