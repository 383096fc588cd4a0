#include "cabledyn_core/dynamics/tension_line_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::dynamics {
namespace {

constexpr double kArmijo = 1e-4;

double band_inf_norm(const math::BandMatrix& matrix) {
  double norm = 0.0;
  for (int i = 0; i < matrix.size(); ++i) {
    double row = 0.0;
    for (int j = std::max(0, i - matrix.kl()); j <= std::min(matrix.size() - 1, i + matrix.ku()); ++j)
      row += std::abs(matrix.get(i, j));
    norm = std::max(norm, row);
  }
  return norm;
}

}  // namespace

line::ElementLength alpha_level_element(const line::TensionLine& line, const GeneralisedAlpha& s,
                                        const line::ElementLength& committed, const line::ElementLength& next) {
  if (!next.controlled) return {};
  // Not yet commanded: the line's own length (the End-A element's or, whole-line, the line's).
  line::ElementLength from = committed;
  if (!committed.controlled || committed.whole_line != next.whole_line)
    from = next.whole_line ? line::ElementLength{true, line.unstretched_length(), 0.0, true} : line.end_a_element();
  return {true, (1.0 - s.alpha_f) * next.length + s.alpha_f * from.length,
          (1.0 - s.alpha_f) * next.rate + s.alpha_f * from.rate, next.whole_line};
}

void assign_state(const TensionLineState& from, TensionLineState& to) {
  to.q = from.q;
  to.v = from.v;
  to.a = from.a;
  to.friction_anchors = from.friction_anchors;
  to.end_a_element = from.end_a_element;
}

EndMotions interpolate(const EndMotions& start, const EndMotions& end, double s) {
  const auto mix = [s](const EndMotion& a, const EndMotion& b) {
    return EndMotion{(1.0 - s) * a.position + s * b.position,
                     (1.0 - s) * a.velocity + s * b.velocity,
                     (1.0 - s) * a.acceleration + s * b.acceleration};
  };
  line::ElementLength element = end.end_a_element;
  if (start.end_a_element.controlled && end.end_a_element.controlled &&
      start.end_a_element.whole_line == end.end_a_element.whole_line) {
    element.length = (1.0 - s) * start.end_a_element.length + s * end.end_a_element.length;
    element.rate = (1.0 - s) * start.end_a_element.rate + s * end.end_a_element.rate;
  }
  return {mix(start.a, end.a), mix(start.b, end.b), element};
}

void require_converged(const AdvanceReport& report, const std::string& line_name, double t,
                       double dt) {
  if (report.converged) return;
  throw ConvergenceError(line_name, "dynamic step",
                         "from t = " + format_value(t) + " s to " + format_value(t + dt) +
                             " s did not converge, even halved down to dt/64 (residual " +
                             format_value(report.residual_norm) + " N against a force scale of " +
                             format_value(report.force_scale) + " N)");
}

TensionLineStepper::TensionLineStepper(const line::TensionLine& line, GeneralisedAlpha scheme,
                                       NewtonSettings settings, const env::FluidField* fluid,
                                       bool hydrodynamics)
    : line_(line),
      scheme_(scheme),
      settings_(settings),
      fluid_(fluid),
      hydrodynamics_(hydrodynamics),
      interior_map_(line.interior_dofs_map()),
      free_dofs_(line.dof_count() - 6),
      tangent_(std::max(free_dofs_, 1), line.bandwidth(interior_map_), line.bandwidth(interior_map_)),
      lu_(std::max(free_dofs_, 1), line.bandwidth(interior_map_), line.bandwidth(interior_map_)) {
  if (line.element_count() < 2)
    throw InputError(line.name(), "NumSegs", "must give at least 2 elements for a dynamic line",
                     std::to_string(line.element_count()));
  const int n = line.dof_count();
  alpha_.q.resize(n);
  alpha_.v.resize(n);
  alpha_.a.resize(n);
  for (Eigen::VectorXd* vector : {&q_next_, &v_next_, &a_next_, &residual_, &q_trial_})
    vector->resize(n);
  rhs_.resize(free_dofs_);
  delta_.resize(free_dofs_);
  fluid_samples_.resize(line.node_count());
  element_tension_.resize(line.element_count());
  for (auto& buffer : halving_buffers_) {
    buffer.q.resize(n);
    buffer.v.resize(n);
    buffer.a.resize(n);
    if (line.has_friction()) buffer.friction_anchors.resize(2 * line.node_count());
  }
}

line::FrictionEvaluation TensionLineStepper::friction_of(const Eigen::VectorXd& anchors) const {
  if (!line_.has_friction()) return {};
  return {line::FrictionMode::kStickSlip, &anchors, nullptr};
}

void TensionLineStepper::set_ends(const EndMotions& ends, TensionLineState& state) const {
  const int last = line_.dof_count() - 3;
  state.q.segment<3>(0) = ends.a.position;
  state.v.segment<3>(0) = ends.a.velocity;
  state.a.segment<3>(0) = ends.a.acceleration;
  state.q.segment<3>(last) = ends.b.position;
  state.v.segment<3>(last) = ends.b.velocity;
  state.a.segment<3>(last) = ends.b.acceleration;
}

void TensionLineStepper::sample_fluid(const Eigen::VectorXd& q, double t) {
  if (fluid_ != nullptr) {
    line_.sample_fluid(*fluid_, q, t, fluid_samples_);
  } else {
    std::fill(fluid_samples_.begin(), fluid_samples_.end(), env::FluidSample{});
  }
}

double TensionLineStepper::free_residual_norm() const {
  return free_dofs_ > 0 ? residual_.segment(3, free_dofs_).lpNorm<Eigen::Infinity>() : 0.0;
}

void TensionLineStepper::evaluate_residual(const line::LineKinematicsView& state,
                                           const Eigen::VectorXd& anchors,
                                           const line::ElementLength& end_a_element, double t,
                                           std::span<double> element_tension) {
  sample_fluid(state.q, t);
  line::EvaluationOptions options;
  options.hydrodynamics = hydrodynamics_;
  options.time = t;
  options.friction = friction_of(anchors);
  options.end_a_element = end_a_element;
  line_.evaluate(state, fluid_samples_, options, residual_, nullptr, interior_map_, {},
                 element_tension);
}

void TensionLineStepper::initialize(TensionLineState& state, const EndMotions& ends, double t) {
  set_ends(ends, state);
  state.end_a_element = ends.end_a_element;
  if (line_.has_friction()) {
    if (state.friction_anchors.size() == 0) line_.horizontal_positions(state.q, state.friction_anchors);
    if (state.friction_anchors.size() != 2 * line_.node_count())
      throw InputError(line_.name(), "friction anchors", "must give 2 values per node",
                       std::to_string(state.friction_anchors.size()));
  }
  state.a.segment(3, free_dofs_).setZero();
  // With a_f = 0, R_f = M_fp a_p - f_f, so M_ff a_f = f_f - M_fp a_p = -R_f.
  evaluate_residual({state.q, state.v, state.a}, state.friction_anchors, state.end_a_element, t, {});
  line_.assemble_mass(state.q, fluid_samples_, hydrodynamics_, tangent_, interior_map_);
  const math::LuOutcome outcome = lu_.factorize(tangent_);
  if (!outcome.ok)
    throw ConvergenceError(line_.name(), "initial acceleration",
                           "could not be solved: the mass matrix is singular");
  rhs_ = -residual_.segment(3, free_dofs_);
  lu_.solve_in_place(rhs_);
  state.a.segment(3, free_dofs_) = rhs_;
}

StepOutcome TensionLineStepper::step(const TensionLineState& committed, double t, double dt,
                                     const EndMotions& ends_next, TensionLineState& next) {
  const GeneralisedAlpha& s = scheme_;
  const int n = line_.dof_count();
  const int last = n - 3;
  const double t_alpha = t + (1.0 - s.alpha_f) * dt;
  line::EvaluationOptions options;
  options.hydrodynamics = hydrodynamics_;
  options.time = t_alpha;
  // The springs hold their committed anchors through the step (return mapping at its end).
  options.friction = friction_of(committed.friction_anchors);
  // A commanded End-A length enters at the alpha level like the positions: blended between
  // the committed length and the commanded one at t + dt, its rate like the velocities.
  options.end_a_element = alpha_level_element(line_, s, committed.end_a_element, ends_next.end_a_element);
  const line::TangentWeights weights{s.mass_weight(dt), s.stiffness_weight(), s.damping_weight(dt)};

  // The Newmark map from a trial q_{n+1} to the alpha-level state; prescribed ends take their
  // prescribed velocity and acceleration, not the map's.
  const auto evaluate_at = [&](const Eigen::VectorXd& q_end) {
    s.acceleration_into(q_end, committed.q, committed.v, committed.a, dt, a_next_);
    s.velocity_into(a_next_, committed.v, committed.a, dt, v_next_);
    v_next_.segment<3>(0) = ends_next.a.velocity;
    a_next_.segment<3>(0) = ends_next.a.acceleration;
    v_next_.segment<3>(last) = ends_next.b.velocity;
    a_next_.segment<3>(last) = ends_next.b.acceleration;
    alpha_.q = (1.0 - s.alpha_f) * q_end + s.alpha_f * committed.q;
    alpha_.v = (1.0 - s.alpha_f) * v_next_ + s.alpha_f * committed.v;
    alpha_.a = (1.0 - s.alpha_m) * a_next_ + s.alpha_m * committed.a;
    sample_fluid(alpha_.q, t_alpha);
    line_.evaluate(alpha_, fluid_samples_, options, residual_, &tangent_, interior_map_, weights, {});
    return free_residual_norm();
  };

  s.predictor_into(committed.q, committed.v, committed.a, dt, q_next_);
  q_next_.segment<3>(0) = ends_next.a.position;
  q_next_.segment<3>(last) = ends_next.b.position;

  StepOutcome outcome;
  double norm = evaluate_at(q_next_);
  outcome.force_scale = std::max(line_.largest_element_weight(), norm);
  const double tolerance =
      std::max(settings_.relative_tolerance * outcome.force_scale, settings_.absolute_tolerance);
  bool converged = norm <= tolerance;
  bool stalled = false;

  while (!converged && outcome.iterations < settings_.max_iterations) {
    ++outcome.iterations;
    if (!lu_.factorize(tangent_).ok) {
      stalled = true;
      break;
    }
    rhs_ = -residual_.segment(3, free_dofs_);
    lu_.solve_in_place(rhs_);
    delta_ = rhs_;

    const double merit = 0.5 * residual_.segment(3, free_dofs_).squaredNorm();
    double step_length = 1.0;
    bool accepted = false;
    for (int backtrack = 0; backtrack <= settings_.max_backtracks; ++backtrack) {
      q_trial_ = q_next_;
      q_trial_.segment(3, free_dofs_) += step_length * delta_;
      const double trial_norm = evaluate_at(q_trial_);
      const double trial_merit = 0.5 * residual_.segment(3, free_dofs_).squaredNorm();
      if (std::isfinite(trial_merit) && trial_merit <= (1.0 - 2.0 * kArmijo * step_length) * merit) {
        q_next_ = q_trial_;
        norm = trial_norm;
        accepted = true;
        break;
      }
      step_length *= 0.5;
    }
    if (!accepted) {
      stalled = true;
      break;
    }
    converged = norm <= tolerance;
  }

  if (!converged) {
    // The state and operator of q_next_ (the last accepted iterate) for the acceptance rules.
    norm = evaluate_at(q_next_);
    const double loose = std::min(2.0 * settings_.relative_tolerance,
                                  std::sqrt(std::numeric_limits<double>::epsilon()));
    if (norm <= loose * outcome.force_scale) {
      converged = outcome.near_tolerance = true;
    } else if (stalled && norm < 1e-4 * outcome.force_scale) {
      const double floor = std::numeric_limits<double>::epsilon() *
                           q_next_.lpNorm<Eigen::Infinity>() * band_inf_norm(tangent_);
      if (norm <= floor) converged = outcome.near_tolerance = true;
    }
  } else {
    evaluate_at(q_next_);  // the maps of the accepted iterate (cheap relative to a step)
  }

  next.q = q_next_;
  next.v = v_next_;
  next.a = a_next_;
  next.end_a_element = ends_next.end_a_element;
  if (line_.has_friction()) {
    next.friction_anchors = committed.friction_anchors;
    line_.return_map_friction({next.q, next.v, next.a}, next.friction_anchors);
  }
  outcome.converged = converged;
  outcome.residual_norm = norm;
  return outcome;
}

AdvanceReport TensionLineStepper::advance_interval(const TensionLineState& start, double t,
                                                   double dt, const EndMotions& ends_start,
                                                   const EndMotions& ends_next, int depth,
                                                   TensionLineState& result) {
  const StepOutcome outcome = step(start, t, dt, ends_next, result);
  AdvanceReport report{outcome.converged, outcome.iterations, depth, outcome.residual_norm,
                       outcome.force_scale};
  if (outcome.converged || depth == kMaxHalvingDepth) return report;

  const EndMotions middle = interpolate(ends_start, ends_next, 0.5);
  TensionLineState& half = halving_buffers_[depth + 1];
  const AdvanceReport first = advance_interval(start, t, 0.5 * dt, ends_start, middle, depth + 1, half);
  report.iterations += first.iterations;
  if (!first.converged) {
    report.converged = false;
    return report;
  }
  const AdvanceReport second =
      advance_interval(half, t + 0.5 * dt, 0.5 * dt, middle, ends_next, depth + 1, result);
  report.iterations += second.iterations;
  report.converged = second.converged;
  report.max_depth = std::max(first.max_depth, second.max_depth);
  report.residual_norm = second.residual_norm;
  return report;
}

AdvanceReport TensionLineStepper::advance(TensionLineState& state, double t, double dt,
                                          const EndMotions& ends_start,
                                          const EndMotions& ends_next) {
  if (line_.has_friction() && state.friction_anchors.size() != 2 * line_.node_count())
    throw InputError(line_.name(), "friction anchors", "must give 2 values per node (initialize() sets them)",
                     std::to_string(state.friction_anchors.size()));
  TensionLineState& result = halving_buffers_[0];
  AdvanceReport report = advance_interval(state, t, dt, ends_start, ends_next, 0, result);
  ++stats_.steps;
  if (report.max_depth > 0) ++stats_.subdivided_intervals;
  stats_.deepest_halving = std::max(stats_.deepest_halving, report.max_depth);
  if (!report.converged) {
    ++stats_.unconverged_intervals;
    // No partly subdivided state: re-run the full step and hand back its last iterate.
    const StepOutcome outcome = step(state, t, dt, ends_next, result);
    report.iterations += outcome.iterations;
    report.residual_norm = outcome.residual_norm;
    report.converged = false;
  }
  assign_state(result, state);
  return report;
}

Eigen::Matrix<double, 6, 1> TensionLineStepper::end_reactions(const TensionLineState& state,
                                                              double t) {
  evaluate_residual({state.q, state.v, state.a}, state.friction_anchors, state.end_a_element, t, {});
  Eigen::Matrix<double, 6, 1> reaction;
  reaction << -residual_.segment<3>(0), -residual_.segment<3>(line_.dof_count() - 3);
  return reaction;
}

void TensionLineStepper::tensions(const TensionLineState& state, double t,
                                  Eigen::Matrix<double, 6, 1>& end_force,
                                  std::vector<double>& element_tension) {
  alpha_.a.setZero();  // the line-end force leaves out the end nodes' inertia
  element_tension.resize(line_.element_count());
  evaluate_residual({state.q, state.v, alpha_.a}, state.friction_anchors, state.end_a_element, t, element_tension);
  end_force << -residual_.segment<3>(0), -residual_.segment<3>(line_.dof_count() - 3);
}

EndLoads TensionLineStepper::end_loads_with_derivatives(const TensionLineState& state, double t) {
  const int n = line_.dof_count();
  const std::vector<int> all = line_.all_dofs_map();
  const int width = line_.bandwidth(all);
  sample_fluid(state.q, t);
  line::EvaluationOptions options;
  options.hydrodynamics = hydrodynamics_;
  options.time = t;
  options.friction = friction_of(state.friction_anchors);
  options.end_a_element = state.end_a_element;

  math::BandMatrix stiffness(n, width, width), damping(n, width, width), mass(n, width, width);
  Eigen::VectorXd residual(n);
  const line::LineKinematicsView kinematics{state.q, state.v, state.a};
  line_.evaluate(kinematics, fluid_samples_, options, residual, &stiffness, all, {0.0, 1.0, 0.0}, {});
  line_.evaluate(kinematics, fluid_samples_, options, residual, &damping, all, {0.0, 0.0, 1.0}, {});
  line_.assemble_mass(state.q, fluid_samples_, hydrodynamics_, mass, all);

  const std::array<int, 6> ends{0, 1, 2, n - 3, n - 2, n - 1};
  const auto block = [&](const math::BandMatrix& full, int row, int col) {
    return full.in_band(row, col) ? full.get(row, col) : 0.0;
  };
  // X_cc - X_cf Y, with Y = F_ff^-1 F_fc from the operator F that condenses the interior.
  const auto condense = [&](const math::BandMatrix& full, const math::BandMatrix& condenser) {
    math::BandMatrix interior(free_dofs_, width, width);
    for (int i = 0; i < free_dofs_; ++i)
      for (int j = std::max(0, i - width); j <= std::min(free_dofs_ - 1, i + width); ++j)
        interior.set(i, j, condenser.get(i + 3, j + 3));
    math::BandLu lu(free_dofs_, width, width);
    if (!lu.factorize(interior).ok)
      throw ConvergenceError(line_.name(), "coupled-load derivatives",
                             "cannot condense the interior: its operator is singular");
    Eigen::MatrixXd y(free_dofs_, 6);
    for (int c = 0; c < 6; ++c)
      for (int i = 0; i < free_dofs_; ++i) y(i, c) = block(condenser, i + 3, ends[c]);
    lu.solve_in_place(y);
    Eigen::Matrix<double, 6, 6> result;
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) {
        double value = block(full, ends[r], ends[c]);
        for (int i = 0; i < free_dofs_; ++i) value -= block(full, ends[r], i + 3) * y(i, c);
        result(r, c) = value;
      }
    }
    return result;
  };

  EndLoads loads;
  loads.force << -residual.segment<3>(0), -residual.segment<3>(n - 3);
  loads.d_dq = -condense(stiffness, stiffness);
  // Velocity derivative with the interior following the end statically (the stiffness
  // condenses it): the damping alone may be singular on the interior (BA = 0, no drag).
  loads.d_dv = -condense(damping, stiffness);
  loads.d_da = -condense(mass, mass);
  return loads;
}

}  // namespace cabledyn::dynamics
