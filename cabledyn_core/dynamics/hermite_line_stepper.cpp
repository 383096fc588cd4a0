#include "cabledyn_core/dynamics/hermite_line_stepper.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/line/hermite_friction.hpp"

namespace cabledyn::dynamics {
namespace {

// Subdivision triggers of a converged Hermite step (spec "Adaptive step subdivision").
constexpr double kChordChangeLimit = 0.20;      // of the element's unstretched length
constexpr double kTangentTurnLimitDeg = 15.0;
constexpr double kSmallestTangent = 0.01;       // |m| below: a singular parametrisation

// s, s' and s'' of a Rigid tangent m = s d from a state whose tangent is on its ray: s = |m|,
// s' = m'.u (d' is normal to d), s'' = m''.u + |m' - s' u|^2 / s (d''.d = -|d'|^2).
struct RayCoordinate {
  double s{1.0}, rate{0.0}, acceleration{0.0};
};
RayCoordinate ray_coordinate(const dynamics::HermiteLineState& state, int slot) {
  RayCoordinate out;
  const Eigen::Vector3d m = state.q.segment<3>(slot);
  out.s = m.norm();
  const Eigen::Vector3d u = m / out.s;
  out.rate = state.v.segment<3>(slot).dot(u);
  const Eigen::Vector3d turning = state.v.segment<3>(slot) - out.rate * u;
  out.acceleration = state.a.segment<3>(slot).dot(u) + turning.squaredNorm() / out.s;
  return out;
}

int tangent_slot(const line::HermiteLine& line, int end) { return end == 0 ? 3 : 6 * (line.node_count() - 1) + 3; }

}  // namespace

EndMotion quintic_motion(const EndMotion& start, const EndMotion& end, double T, double tau) {
  // p(s) on s = tau / T in [0, 1] with p, p', p'' matched at both ends (derivatives in tau).
  const double s = tau / T, s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  const double h0 = 1 - 10 * s3 + 15 * s4 - 6 * s5, h1 = s - 6 * s3 + 8 * s4 - 3 * s5;
  const double h2 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5), h3 = 10 * s3 - 15 * s4 + 6 * s5;
  const double h4 = -4 * s3 + 7 * s4 - 3 * s5, h5 = 0.5 * (s3 - 2 * s4 + s5);
  const double d0 = -30 * s2 + 60 * s3 - 30 * s4, d1 = 1 - 18 * s2 + 32 * s3 - 15 * s4;
  const double d2 = 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4), d3 = 30 * s2 - 60 * s3 + 30 * s4;
  const double d4 = -12 * s2 + 28 * s3 - 15 * s4, d5 = 0.5 * (3 * s2 - 8 * s3 + 5 * s4);
  const double e0 = -60 * s + 180 * s2 - 120 * s3, e1 = -36 * s + 96 * s2 - 60 * s3;
  const double e2 = 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3), e3 = 60 * s - 180 * s2 + 120 * s3;
  const double e4 = -24 * s + 84 * s2 - 60 * s3, e5 = 0.5 * (6 * s - 24 * s2 + 20 * s3);
  EndMotion out;
  out.position = h0 * start.position + T * h1 * start.velocity + T * T * h2 * start.acceleration +
                 h3 * end.position + T * h4 * end.velocity + T * T * h5 * end.acceleration;
  out.velocity = (d0 * start.position + T * d1 * start.velocity + T * T * d2 * start.acceleration +
                  d3 * end.position + T * d4 * end.velocity + T * T * d5 * end.acceleration) / T;
  out.acceleration = (e0 * start.position + T * e1 * start.velocity + T * T * e2 * start.acceleration +
                      e3 * end.position + T * e4 * end.velocity + T * T * e5 * end.acceleration) / (T * T);
  return out;
}

line::EndDirection quintic_direction(const line::EndDirection& start, const line::EndDirection& end, double T,
                                     double tau) {
  const EndMotion p = quintic_motion({start.direction, start.rate, start.acceleration},
                                     {end.direction, end.rate, end.acceleration}, T, tau);
  // d = p / |p|: d' = (p' - n' d) / n, d'' = (p'' - n'' d - 2 n' d') / n, n' = d.p',
  // n'' = d'.p' + d.p''.
  const double n = p.position.norm();
  line::EndDirection out;
  out.direction = p.position / n;
  const double n_rate = out.direction.dot(p.velocity);
  out.rate = (p.velocity - n_rate * out.direction) / n;
  const double n_acceleration = out.rate.dot(p.velocity) + out.direction.dot(p.acceleration);
  out.acceleration = (p.acceleration - n_acceleration * out.direction - 2.0 * n_rate * out.rate) / n;
  return out;
}

HermiteLineStepper::HermiteLineStepper(const line::HermiteLine& line, GeneralisedAlpha scheme,
                                       HermiteStepperSettings settings, const env::FluidField* fluid)
    : line_(line),
      scheme_(scheme),
      settings_(settings),
      dofs_(line.node_count(), true, true, settings.connections, line.name()),
      map_(dofs_.index().begin(), dofs_.index().end()),
      free_(dofs_.free_count()),
      tangent_(std::max(free_, 1), std::max(line.bandwidth(map_), 1), std::max(line.bandwidth(map_), 1)),
      lu_(std::max(free_, 1), std::max(line.bandwidth(map_), 1), std::max(line.bandwidth(map_), 1)) {
  if (settings_.max_substeps < 4 || settings_.max_substeps > 65536)
    throw InputError(line.name(), "recovery_max_substeps", "must be 4 to 65536",
                     std::to_string(settings_.max_substeps));
  const int n = line.dof_count();
  for (Eigen::VectorXd* v : {&g_, &inertia_, &mixed_a_, &trial_q_, &a_work_, &v_work_, &force_work_})
    v->setZero(n);
  g_free_.setZero(free_);
  correction_.setZero(free_);
  fluid_ = fluid;
  load_options_.fluid = fluid;
  // With a fluid the line has a free surface: the part above it loses its buoyancy.
  load_options_.buoyancy_recovery = fluid != nullptr;
  step_mass_.resize(line.element_count());
  tributary_.assign(line.node_count(), 0.0);
  const auto& elements = line.elements();
  for (int e = 0; e < line.element_count(); ++e) {
    tributary_[e] += 0.5 * elements[e].params.unstretched_length;
    tributary_[e + 1] += 0.5 * elements[e].params.unstretched_length;
  }
  free_scale_.assign(std::max(free_, 1), 1.0);
  for (int i = 0; i < n; ++i)
    if (map_[i] >= 0 && (i % 6) >= 3) free_scale_[map_[i]] = tributary_[i / 6];
  directions_.a.direction = dofs_.direction(0);
  directions_.b.direction = dofs_.direction(1);
}

void HermiteLineStepper::use_directions(const line::EndDirections* directions) {
  if (directions) {
    directions_ = *directions;
  } else {
    directions_ = {};
    directions_.a.direction = settings_.connections.a.direction;
    directions_.b.direction = settings_.connections.b.direction;
  }
  if (settings_.connections.a.restrained()) {
    dofs_.set_direction(0, directions_.a.direction);
    directions_.a.direction = dofs_.direction(0);
  }
  if (settings_.connections.b.restrained()) {
    dofs_.set_direction(1, directions_.b.direction);
    directions_.b.direction = dofs_.direction(1);
  }
}

void HermiteLineStepper::place_rigid_tangents(HermiteLineState& state, const HermiteLineState& committed, double dt,
                                              bool predictor, double a_weight) const {
  // m = s d(t+dt) with s on Newmark from the committed (s, s', s''), and the exact rates of d.
  const GeneralisedAlpha& sch = scheme_;
  for (int end = 0; end < 2; ++end) {
    if (dofs_.connection(end).kind != line::HermiteEndKind::kRigid) continue;
    const int slot = tangent_slot(line_, end);
    const line::EndDirection& d = end == 0 ? directions_.a : directions_.b;
    const RayCoordinate from = ray_coordinate(committed, slot);
    const double s = predictor ? from.s + dt * from.rate + dt * dt * a_weight * from.acceleration
                               : state.q.segment<3>(slot).dot(d.direction);
    const double acceleration = (s - from.s) / (sch.beta * dt * dt) - from.rate / (sch.beta * dt) -
                                (0.5 / sch.beta - 1.0) * from.acceleration;
    const double rate = from.rate + dt * ((1.0 - sch.gamma) * from.acceleration + sch.gamma * acceleration);
    state.q.segment<3>(slot) = s * d.direction;
    state.v.segment<3>(slot) = rate * d.direction + s * d.rate;
    state.a.segment<3>(slot) = acceleration * d.direction + 2.0 * rate * d.rate + s * d.acceleration;
  }
}

void HermiteLineStepper::set_ends(HermiteLineState& state, const EndMotions& ends) const {
  const int last = 6 * (line_.node_count() - 1);
  state.q.segment<3>(0) = ends.a.position;
  state.v.segment<3>(0) = ends.a.velocity;
  state.a.segment<3>(0) = ends.a.acceleration;
  state.q.segment<3>(last) = ends.b.position;
  state.v.segment<3>(last) = ends.b.velocity;
  state.a.segment<3>(last) = ends.b.acceleration;
}

void HermiteLineStepper::multiply_step_mass(const Eigen::VectorXd& x, Eigen::VectorXd& out) const {
  out.setZero();
  for (int e = 0; e < line_.element_count(); ++e) out.segment<12>(6 * e) += step_mass_[e] * x.segment<12>(6 * e);
}

void HermiteLineStepper::begin_step(const HermiteLineState& committed, double t) {
  // The consistent added mass is evaluated at the step start and held over the step.
  load_options_.time = t;
  line_.step_masses(committed.q, load_options_, step_mass_);
}

void HermiteLineStepper::initialize(HermiteLineState& state, const EndMotions& ends, double t,
                                    const line::EndDirections* directions) {
  const int n = line_.dof_count();
  if (state.q.size() != n) throw InputError(line_.name(), "state", "has the wrong size", std::to_string(state.q.size()));
  if (state.v.size() != n) state.v.setZero(n);
  state.a.setZero(n);
  state.force.setZero(n);
  set_ends(state, ends);
  use_directions(directions);
  dofs_.project(state.q);
  for (int end = 0; end < 2; ++end) {
    // A Rigid tangent's velocity s' d + s d' and the prescribed part 2 s' d' + s d'' of its
    // acceleration; the free s'' comes out of the solve below.
    if (dofs_.connection(end).kind != line::HermiteEndKind::kRigid) continue;
    const int slot = tangent_slot(line_, end);
    const line::EndDirection& d = end == 0 ? directions_.a : directions_.b;
    const double s = state.q.segment<3>(slot).norm();
    const double rate = state.v.segment<3>(slot).dot(d.direction);
    state.v.segment<3>(slot) = rate * d.direction + s * d.rate;
    state.a.segment<3>(slot) = 2.0 * rate * d.rate + s * d.acceleration;
  }
  load_options_.time = t;
  if (line_.has_friction() && state.friction_anchors.size() != 2 * line_.node_count())
    line::hermite_rest_anchors(line_, state.q, state.friction_anchors);
  load_options_.friction_anchors = line_.has_friction() ? &state.friction_anchors : nullptr;
  line_.evaluate_dynamic(state.q, state.v, load_options_, state.force, nullptr, dofs_, {});
  load_options_.friction_anchors = nullptr;
  begin_step(state, t);
  // M_ff a_f = -(r_f + M_fp a_p): the free accelerations balance the forces at t.
  mixed_a_ = state.a;
  multiply_step_mass(mixed_a_, inertia_);
  force_work_ = -(state.force + inertia_);
  dofs_.gather(force_work_, g_free_);
  tangent_.zero();
  for (int e = 0; e < line_.element_count(); ++e) dofs_.add_element_block(tangent_, step_mass_[e], e);
  factored_dt_ = 0.0;  // the factors below are the mass matrix's, not a step tangent's
  if (!lu_.factorize(tangent_).ok)
    throw ConvergenceError(line_.name(), "initial acceleration", "the mass matrix is singular", "");
  lu_.solve_in_place(g_free_);
  dofs_.add_scaled(g_free_, 1.0, state.a);
}

double HermiteLineStepper::force_scale(const HermiteLineState& committed, const Eigen::VectorXd& inertia) const {
  double scale = 1.0, stiffest = 0.0, reference = 0.0;
  for (const auto& element : line_.elements()) {
    scale = std::max(scale, std::abs(element.submerged_weight) * element.params.unstretched_length);
    stiffest = std::max(stiffest, element.params.axial_stiffness / element.params.unstretched_length);
    reference = std::max(reference, element.params.unstretched_length);
  }
  // An attachment's weight or buoyancy is a load of its node like an element's weight: without
  // it, a heavy clump passing its equilibrium would leave only the cable's small loads as the
  // scale, below the round-off of the clump's inertia.
  scale = std::max(scale, line_.attachments().largest_nodal_weight());
  for (int i = 0; i < line_.dof_count(); ++i) {
    if (map_[i] < 0 || (i % 6) >= 3) continue;
    scale = std::max({scale, std::abs(inertia[i]), std::abs(committed.force[i])});
    reference = std::max(reference, std::abs(committed.q[i]));
  }
  const double tolerance = settings_.newton.relative_tolerance;
  return std::max(scale, 16.0 * std::numeric_limits<double>::epsilon() * stiffest * reference / tolerance);
}

double HermiteLineStepper::residual_norm(const Eigen::VectorXd& reduced, double scale) const {
  double norm = 0.0;
  for (int k = 0; k < free_; ++k) norm = std::max(norm, std::abs(reduced[k]) / (scale * free_scale_[k]));
  return norm;
}

StepOutcome HermiteLineStepper::attempt(const HermiteLineState& committed, double t, double dt,
                                        const EndMotions& ends_next, bool constant_acceleration,
                                        HermiteLineState& next, bool start_on_previous_factor) {
  const GeneralisedAlpha& s = scheme_;
  const int n = line_.dof_count();
  StepOutcome outcome;
  // Predictor: constant acceleration q + dt v + dt^2/2 a, or Newmark (acceleration guess 0).
  const double a_weight = constant_acceleration ? 0.5 : 0.5 - s.beta;
  next.q = committed.q + dt * committed.v + (dt * dt * a_weight) * committed.a;
  next.v = committed.v;
  next.a = committed.a;
  set_ends(next, ends_next);
  place_rigid_tangents(next, committed, dt, true, a_weight);
  const line::TangentWeights weights{0.0, s.stiffness_weight(), s.damping_weight(dt)};
  const double mass_weight = s.mass_weight(dt);
  // A Rigid tangent's committed force enters the blend as its component along its own ray at
  // t (the generalised force on s then), not along the turned ray.
  double committed_ray_force[2] = {0.0, 0.0};
  for (int end = 0; end < 2; ++end) {
    if (dofs_.connection(end).kind != line::HermiteEndKind::kRigid) continue;
    const int slot = tangent_slot(line_, end);
    committed_ray_force[end] = committed.force.segment<3>(slot).dot(committed.q.segment<3>(slot).normalized());
  }

  // G(q) at the current next.q: the free part of the Newmark kinematics, the blended forces;
  // g_free_ gets its free coordinates.
  auto evaluate = [&](Eigen::VectorXd& q_next, bool with_tangent) {
    for (int i = 0; i < n; ++i) {
      if (map_[i] < 0 || dofs_.is_rigid_tangent(i)) continue;
      next.a[i] = (q_next[i] - committed.q[i]) / (s.beta * dt * dt) - committed.v[i] / (s.beta * dt) -
                  (0.5 / s.beta - 1.0) * committed.a[i];
      next.v[i] = committed.v[i] + dt * ((1.0 - s.gamma) * committed.a[i] + s.gamma * next.a[i]);
    }
    place_rigid_tangents(next, committed, dt, false, a_weight);
    if (with_tangent) {
      tangent_.zero();
      line::Mat12 block;
      for (int e = 0; e < line_.element_count(); ++e) {
        // The structural mass is configuration-independent: assembled with its weight here.
        block = mass_weight * step_mass_[e];
        dofs_.add_element_block(tangent_, block, e);
      }
    }
    load_options_.time = t + dt;  // the force blend's r(q_{n+1}, v_{n+1}, t_{n+1})
    if (settings_.force_blend) {
      line_.evaluate_dynamic(q_next, next.v, load_options_, next.force, with_tangent ? &tangent_ : nullptr,
                             dofs_, weights);
      g_ = (1.0 - s.alpha_f) * next.force + s.alpha_f * committed.force;
      for (int end = 0; end < 2; ++end) {
        if (dofs_.connection(end).kind != line::HermiteEndKind::kRigid) continue;
        const int slot = tangent_slot(line_, end);
        g_.segment<3>(slot) = (1.0 - s.alpha_f) * next.force.segment<3>(slot) +
                              (s.alpha_f * committed_ray_force[end]) * dofs_.direction(end);
      }
    } else {
      trial_q_ = (1.0 - s.alpha_f) * q_next + s.alpha_f * committed.q;
      v_work_ = (1.0 - s.alpha_f) * next.v + s.alpha_f * committed.v;
      // K at the blended state times d(q_alpha)/dq = 1 - alpha_f: the same weights.
      load_options_.time = t + (1.0 - s.alpha_f) * dt;
      line_.evaluate_dynamic(trial_q_, v_work_, load_options_, force_work_, with_tangent ? &tangent_ : nullptr,
                             dofs_, weights);
      g_ = force_work_;
    }
    mixed_a_ = (1.0 - s.alpha_m) * next.a + s.alpha_m * committed.a;
    multiply_step_mass(mixed_a_, inertia_);
    g_ += inertia_;
    dofs_.gather(g_, g_free_);
  };

  // Full Newton assembles the tangent at every iterate; on a reused factor (modified_newton
  // within the step, or the previous step's factor) it is assembled only when a fresh
  // factorisation is due.
  // Whether the next iterate's tangent is wanted: always in full Newton off the previous
  // step's factor; never on a reused factor (assembled only when a fresh one is due).
  auto wants_tangent = [&](bool on_previous_factor) { return !(settings_.modified_newton || on_previous_factor); };
  evaluate(next.q, wants_tangent(start_on_previous_factor));
  bool tangent_current = wants_tangent(start_on_previous_factor);
  outcome.force_scale = force_scale(committed, inertia_);
  double norm = residual_norm(g_free_, outcome.force_scale);
  auto converged = [&](double value) {
    if (value <= settings_.newton.relative_tolerance) return true;
    for (int k = 0; k < free_; ++k)
      if (std::abs(g_free_[k]) > settings_.newton.absolute_tolerance) return false;
    return true;
  };
  bool on_previous = start_on_previous_factor;  // iterating on the previous step's factor
  bool factor_usable = start_on_previous_factor;
  bool factor_fresh_here = false;               // the factor was built at the current iterate
  bool last_contracted = true;                  // the last update cut the residual to <= 1/4
  int previous_iterations = 0;
  last_attempt_factorisations_ = 0;
  for (outcome.iterations = 0; outcome.iterations < settings_.newton.max_iterations; ++outcome.iterations) {
    // On the previous step's factor the iterate must reach 0.3 of the tolerance (a reused
    // factor converges linearly; spec "Time integration").
    const bool met = converged(norm) &&
                     (!on_previous || norm <= 0.3 * settings_.newton.relative_tolerance || norm == 0.0);
    if (met) {
      // One correction beyond the tolerance with the last factorisation (spec: r_n enters
      // every later step, so a loose tolerance must not bias the response).
      // Without a factorisation of this step (the predictor already within tolerance), the
      // previous step's factors serve if they were built for the same dt and reuse across
      // steps is on (off, every step depends on its committed state alone: checkpoints).
      if (factor_usable || (settings_.reuse_factor_across_steps && factored_dt_ == dt && lu_.factorized())) {
        lu_.solve_in_place(g_free_);
        dofs_.add_scaled(g_free_, -1.0, next.q);
        evaluate(next.q, false);
        norm = residual_norm(g_free_, outcome.force_scale);
      }
      outcome.converged = true;
      outcome.residual_norm = norm;
      return outcome;
    }
    bool fresh;
    if (on_previous) fresh = previous_iterations >= 3 || !last_contracted;
    else if (settings_.modified_newton) fresh = !factor_usable || !last_contracted;
    else fresh = true;
    if (fresh) {
      on_previous = false;
      if (!tangent_current) evaluate(next.q, true);  // the same residual, now with its tangent
      if (!lu_.factorize(tangent_).ok) {
        factored_dt_ = 0.0;
        break;
      }
      factor_usable = true;
      factor_fresh_here = true;
      factored_dt_ = dt;
      ++factorisations_;
      ++last_attempt_factorisations_;
    } else {
      factor_fresh_here = false;
      if (on_previous) ++previous_iterations;
    }
    correction_ = g_free_;
    lu_.solve_in_place(correction_);
    // Backtracking: halve the step until the residual decreases.
    a_work_ = next.q;  // the iterate the search starts from
    double step = 1.0;
    bool accepted = false;
    const double before = norm;
    for (int backtrack = 0; backtrack <= settings_.newton.max_backtracks; ++backtrack) {
      next.q = a_work_;
      dofs_.add_scaled(correction_, -step, next.q);
      tangent_current = wants_tangent(on_previous);
      evaluate(next.q, tangent_current);
      const double trial = residual_norm(g_free_, outcome.force_scale);
      if (std::isfinite(trial) && trial < norm) {
        norm = trial;
        accepted = true;
        break;
      }
      step *= 0.5;
    }
    if (!accepted) {
      if (factor_fresh_here) break;
      // A stale factor that finds no descent: back to the iterate, on a fresh factor.
      next.q = a_work_;
      evaluate(next.q, true);
      tangent_current = true;
      norm = residual_norm(g_free_, outcome.force_scale);
      last_contracted = false;
      continue;
    }
    last_contracted = norm <= 0.25 * before;
  }
  outcome.residual_norm = norm;
  outcome.converged = false;
  return outcome;
}

StepOutcome HermiteLineStepper::step(const HermiteLineState& committed, double t, double dt,
                                     const EndMotions& ends_next, HermiteLineState& next,
                                     const line::EndDirections* directions_next) {
  require_positive(dt, line_.name(), "time step");
  use_directions(directions_next);
  // The friction springs hold the committed anchors through the step; the converged state maps
  // them (line/hermite_friction), so a rejected step leaves them as they were.
  const bool friction = line_.has_friction();
  if (friction && committed.friction_anchors.size() != 2 * line_.node_count())
    throw InputError(line_.name(), "friction anchors", "must number 2 per node",
                     std::to_string(committed.friction_anchors.size()));
  load_options_.friction_anchors = friction ? &committed.friction_anchors : nullptr;
  const StepOutcome outcome = solve_step(committed, t, dt, ends_next, next);
  load_options_.friction_anchors = nullptr;
  if (friction && outcome.converged) {
    next.friction_anchors = committed.friction_anchors;
    line::return_map_hermite_friction(line_, next.q, next.v, next.friction_anchors);
  }
  return outcome;
}

StepOutcome HermiteLineStepper::solve_step(const HermiteLineState& committed, double t, double dt,
                                           const EndMotions& ends_next, HermiteLineState& next) {
  if (!holding_interval_mass_) begin_step(committed, t);
  // The constant-acceleration predictor when the committed acceleration balances the committed
  // force over the translational free DOFs, ||M a_n + r_n|| <= 1/2 ||M a_n|| (force blend only).
  bool constant_acceleration = false;
  if (settings_.force_blend) {
    multiply_step_mass(committed.a, inertia_);
    double unbalanced = 0.0, inertial = 0.0;
    for (int i = 0; i < line_.dof_count(); ++i) {
      if (map_[i] < 0 || (i % 6) >= 3) continue;
      unbalanced += (inertia_[i] + committed.force[i]) * (inertia_[i] + committed.force[i]);
      inertial += inertia_[i] * inertia_[i];
    }
    constant_acceleration = unbalanced <= 0.25 * inertial;
  }
  // The previous step's factor on the constant-acceleration branch (spec "Time integration"),
  // unless the back-off says the reuse has stopped paying.
  bool reuse = false;
  if (backoff_left_ > 0) {
    --backoff_left_;
  } else {
    reuse = settings_.reuse_factor_across_steps && constant_acceleration && factored_dt_ == dt &&
            lu_.factorized();
  }
  int iterations = 0;
  if (constant_acceleration) {
    if (reuse) {
      const StepOutcome outcome = attempt(committed, t, dt, ends_next, true, next, true);
      iterations += outcome.iterations;
      if (outcome.converged) {
        // It saved nothing when it needed as many factorisations as the last fresh step: the
        // next 1, 2, 4, ... 32 steps (doubling while it keeps failing) factorise fresh.
        if (last_attempt_factorisations_ >= fresh_step_factorisations_) {
          consecutive_unprofitable_ = std::min(consecutive_unprofitable_ + 1, 6);
          backoff_left_ = std::min(1 << (consecutive_unprofitable_ - 1), 32);
        } else {
          consecutive_unprofitable_ = 0;
        }
        return outcome;
      }
      // A step that fails on the reused factor is re-solved on a fresh one.
    }
    StepOutcome outcome = attempt(committed, t, dt, ends_next, true, next, false);
    outcome.iterations += iterations;
    if (outcome.converged) {
      fresh_step_factorisations_ = last_attempt_factorisations_;
      return outcome;
    }
    iterations = outcome.iterations;
  }
  StepOutcome retry = attempt(committed, t, dt, ends_next, false, next, false);
  if (retry.converged) fresh_step_factorisations_ = last_attempt_factorisations_;
  retry.iterations += iterations;
  return retry;
}

bool HermiteLineStepper::needs_subdivision(const HermiteLineState& from, const HermiteLineState& to) const {
  const double cos_limit = std::cos(kTangentTurnLimitDeg * 3.14159265358979323846 / 180.0);
  for (int e = 0; e < line_.element_count(); ++e) {
    const Eigen::Vector3d chord_from = from.q.segment<3>(6 * e + 6) - from.q.segment<3>(6 * e);
    const Eigen::Vector3d chord_to = to.q.segment<3>(6 * e + 6) - to.q.segment<3>(6 * e);
    if ((chord_to - chord_from).norm() > kChordChangeLimit * line_.elements()[e].params.unstretched_length)
      return true;
  }
  for (int i = 0; i < line_.node_count(); ++i) {
    const Eigen::Vector3d m_from = from.q.segment<3>(6 * i + 3), m_to = to.q.segment<3>(6 * i + 3);
    if (m_to.norm() < kSmallestTangent) return true;
    if (m_from.dot(m_to) < cos_limit * m_from.norm() * m_to.norm()) return true;
  }
  return false;
}

HermiteAdvanceReport HermiteLineStepper::advance(HermiteLineState& state, double t, double dt,
                                                 const EndMotions& ends_start, const EndMotions& ends_next,
                                                 const line::EndDirections* directions_start,
                                                 const line::EndDirections* directions_next) {
  HermiteAdvanceReport report;
  // Workspace states of the stepper: assigning into them reuses their storage, so an
  // interval allocates nothing once the first one has sized them.
  HermiteLineState& next = next_work_;
  next = state;
  // The start-of-interval added mass is held over the interval, subdivided or not.
  begin_step(state, t);
  holding_interval_mass_ = true;
  struct Release {
    bool& flag;
    ~Release() { flag = false; }
  } release{holding_interval_mass_};
  StepOutcome outcome = step(state, t, dt, ends_next, next, directions_next);
  report.iterations = outcome.iterations;
  report.residual_norm = outcome.residual_norm;
  if (outcome.converged && !needs_subdivision(state, next)) {
    audit_tension(next, t + dt);
    state = next;
    report.converged = true;
    return report;
  }
  // Re-advance the interval from its start as n substeps with the ends on one quintic.
  for (int n = 4; n <= settings_.max_substeps; n *= 4) {
    HermiteLineState& current = substep_current_;
    HermiteLineState& trial = substep_trial_;
    current = state;
    trial = state;
    const double h = dt / n;
    bool completed = true;
    for (int k = 0; k < n && completed; ++k) {
      EndMotions ends{quintic_motion(ends_start.a, ends_next.a, dt, (k + 1) * h),
                      quintic_motion(ends_start.b, ends_next.b, dt, (k + 1) * h)};
      line::EndDirections directions;
      const line::EndDirections* directions_k = nullptr;
      if (directions_start && directions_next) {
        directions = {quintic_direction(directions_start->a, directions_next->a, dt, (k + 1) * h),
                      quintic_direction(directions_start->b, directions_next->b, dt, (k + 1) * h)};
        directions_k = &directions;
      }
      if (k + 1 == n) {  // land exactly on the targets
        ends = ends_next;
        directions_k = directions_next;
      }
      outcome = step(current, t + k * h, h, ends, trial, directions_k);
      report.iterations += outcome.iterations;
      report.residual_norm = outcome.residual_norm;
      completed = outcome.converged && !needs_subdivision(current, trial);
      if (completed) std::swap(current, trial);
    }
    if (completed) {
      audit_tension(current, t + dt);
      state = current;
      report.converged = true;
      report.substeps = n;
      ++subdivided_intervals_;
      largest_subdivision_ = std::max(largest_subdivision_, n);
      return report;
    }
  }
  return report;
}

void HermiteLineStepper::audit_tension(const HermiteLineState& state, double t) {
  if (settings_.tensile_safety == TensileSafety::kOff) return;
  const line::HermiteLine::TensileAudit audit = line_.tensile_audit(state.q, settings_.tensile_strain_tolerance);
  if (!audit.compressed) return;
  if (settings_.tensile_safety == TensileSafety::kError)
    throw AdmissibilityError(line_.name(), "element " + std::to_string(audit.centre_element + 1) + " at t = " + format_value(t),
                             "is in axial compression (tensile_safety): three-element mean force " +
                                 format_value(audit.mean_force) + " N below the threshold " +
                                 format_value(audit.threshold) + " N; the step is rejected",
                             format_value(audit.mean_force));
  if (!worst_tensile_.occurred || audit.mean_force - audit.threshold < worst_tensile_.mean_force - worst_tensile_.threshold)
    worst_tensile_ = {true, t, audit.centre_element, audit.mean_force, audit.threshold};
}

Eigen::Matrix<double, 6, 1> HermiteLineStepper::end_forces(const HermiteLineState& state) const {
  const int last = 6 * (line_.node_count() - 1);
  Eigen::Matrix<double, 6, 1> out;
  out << -state.force.segment<3>(0), -state.force.segment<3>(last);
  return out;
}

Eigen::Matrix<double, 6, 1> HermiteLineStepper::end_node_reaction(const HermiteLineState& state, int end) const {
  // r + M a on the end node's six DOFs: only the end element's mass reaches them, so one block
  // product (no line-sized work or allocation).
  const int element = end == 0 ? 0 : line_.element_count() - 1;
  const int node = end == 0 ? 0 : line_.node_count() - 1;
  const int row = end == 0 ? 0 : 6;
  const line::Vec12 inertia = step_mass_[element] * state.a.segment<12>(6 * element);
  return state.force.segment<6>(6 * node) + inertia.segment<6>(row);
}

Eigen::Matrix<double, 6, 1> HermiteLineStepper::end_reactions(const HermiteLineState& state, double t) const {
  line::HermiteStaticOptions options = load_options_;
  options.time = t;
  Eigen::Matrix<double, 6, 1> out;
  for (int end = 0; end < 2; ++end) {
    const int element = end == 0 ? 0 : line_.element_count() - 1;
    const int node = end == 0 ? 0 : line_.node_count() - 1;
    const line::Vec12 inertia = line_.element_step_mass(state.q, element, options) * state.a.segment<12>(6 * element);
    out.segment<3>(3 * end) = -(state.force.segment<3>(6 * node) + inertia.segment<3>(end == 0 ? 0 : 6));
  }
  return out;
}

Eigen::Matrix<double, 6, 1> HermiteLineStepper::end_moments(const HermiteLineState& state) const {
  Eigen::Matrix<double, 6, 1> out = Eigen::Matrix<double, 6, 1>::Zero();
  if (!settings_.connections.any_restrained()) return out;
  const int last = 6 * (line_.node_count() - 1);
  out << dofs_.connection_moment(Eigen::Vector3d(state.q.segment<3>(3)), end_node_reaction(state, 0).tail<3>(), 0),
      dofs_.connection_moment(Eigen::Vector3d(state.q.segment<3>(last + 3)), end_node_reaction(state, 1).tail<3>(), 1);
  return out;
}

double HermiteLineStepper::kinetic_energy(const HermiteLineState& state) const {
  Eigen::VectorXd momentum(line_.dof_count());
  line_.multiply_mass(state.v, momentum);
  return 0.5 * state.v.dot(momentum);
}

}  // namespace cabledyn::dynamics
