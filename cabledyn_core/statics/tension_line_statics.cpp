#include "cabledyn_core/statics/tension_line_statics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/load/seabed_contact.hpp"
#include "cabledyn_core/math/band_lu.hpp"
#include "cabledyn_core/math/band_matrix.hpp"
#include "cabledyn_core/statics/static_seeds.hpp"

namespace cabledyn::statics {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
constexpr double kArmijo = 1e-4;
constexpr double kCompressionBand = 1e-6;  // relative strain accepted as round-off
constexpr std::array<double, 4> kLoadStages{0.25, 0.5, 0.75, 1.0};

enum class Status { kConverged, kNotConverged };

class StaticSolver {
 public:
  StaticSolver(const line::TensionLine& line, const env::FluidField* current,
               const StaticSettings& settings, line::FrictionEvaluation friction)
      : line_(line),
        current_(current),
        settings_(settings),
        friction_(line.has_friction() ? friction : line::FrictionEvaluation{}),
        map_(line.interior_dofs_map()),
        free_(line.dof_count() - 6),
        width_(line.bandwidth(map_)),
        tangent_(std::max(free_, 1), width_, width_),
        lu_(std::max(free_, 1), width_, width_),
        residual_(line.dof_count()),
        dry_residual_(line.dof_count()),
        zero_(Eigen::VectorXd::Zero(line.dof_count())),
        samples_(line.node_count()) {
    for (const auto& element : line.elements()) {
      max_axial_ = std::max(max_axial_, element.params.axial_stiffness / element.params.unstretched_length);
      max_element_length_ = std::max(max_element_length_, element.params.unstretched_length);
      min_element_length_ = std::min(min_element_length_, element.params.unstretched_length);
    }
  }

  int iterations() const noexcept { return iterations_; }
  double last_norm() const noexcept { return last_norm_; }
  double last_scale() const noexcept { return last_scale_; }

  /// Largest nodal load (weight share) at full load, N.
  double largest_nodal_load() const { return std::max(line_.largest_element_weight(), 1e-300); }

  /// Newton at load factor lambda under a compression law, Armijo on 1/2 ||R||^2.
  Status newton(Eigen::VectorXd& q, line::CompressionLaw law, double lambda) {
    double norm = evaluate(q, law, lambda, true);
    for (int iteration = 0; iteration < settings_.max_iterations; ++iteration) {
      if (converged(q, lambda, norm)) return Status::kConverged;
      if (!lu_.factorize(tangent_).ok) return Status::kNotConverged;
      Eigen::VectorXd delta = -residual_.segment(3, free_);
      lu_.solve_in_place(delta);
      ++iterations_;
      const double merit = 0.5 * residual_.segment(3, free_).squaredNorm();
      double step = 1.0;
      bool accepted = false;
      Eigen::VectorXd trial = q;
      for (int backtrack = 0; backtrack <= settings_.max_backtracks; ++backtrack) {
        trial.segment(3, free_) = q.segment(3, free_) + step * delta;
        const double trial_norm = evaluate(trial, law, lambda, true);
        const double trial_merit = 0.5 * residual_.segment(3, free_).squaredNorm();
        if (std::isfinite(trial_merit) && trial_merit <= (1.0 - 2.0 * kArmijo * step) * merit) {
          q = trial;
          norm = trial_norm;
          accepted = true;
          break;
        }
        step *= 0.5;
      }
      if (!accepted) {
        norm = evaluate(q, law, lambda, true);
        return within_round_off(q, norm) ? Status::kConverged : Status::kNotConverged;
      }
    }
    return converged(q, lambda, norm) ? Status::kConverged : Status::kNotConverged;
  }

  /// Levenberg-Marquardt iteration whose line search descends the potential energy, with the
  /// hydrodynamic load frozen at each base point.
  Status levenberg_marquardt(Eigen::VectorXd& q, line::CompressionLaw law, double lambda) {
    const double shift_floor = 1e-12 * largest_nodal_load() / min_element_length_;
    double shift = std::max(1e-8 * max_axial_, shift_floor);
    double norm = evaluate(q, law, lambda, true);
    for (int iteration = 0; iteration < settings_.max_iterations; ++iteration) {
      if (converged(q, lambda, norm)) return Status::kConverged;
      // Loads that are not potential forces are frozen at the base point: the drag, the
      // mobilised friction, and the capacities of the capped friction springs (spec).
      line::EvaluationOptions options = potential_options(q, law, lambda);
      const Eigen::VectorXd frozen = nonpotential_force(q, lambda, options);
      const double energy = line_.static_energy(q, options, &frozen);
      // Round-off of the energy: its own size and that of the load potential it sums.
      const double energy_round_off =
          64.0 * kEpsilon *
          (std::abs(energy) + largest_nodal_load() * line_.element_count() * q.lpNorm<Eigen::Infinity>());
      const Eigen::VectorXd gradient = residual_.segment(3, free_);
      const math::BandMatrix base_tangent = tangent_;
      bool accepted = false;
      for (int attempt = 0; attempt < 40 && !accepted; ++attempt) {
        math::BandMatrix shifted = base_tangent;
        for (int i = 0; i < free_; ++i) shifted.add(i, i, shift);
        Eigen::VectorXd delta = -gradient;
        if (!lu_.factorize(shifted).ok) {
          shift *= 10.0;
          continue;
        }
        lu_.solve_in_place(delta);
        ++iterations_;
        const double slope = gradient.dot(delta);
        if (!(slope < 0.0)) {
          shift *= 10.0;
          continue;
        }
        double step = 1.0;
        Eigen::VectorXd trial = q;
        for (int backtrack = 0; backtrack <= settings_.max_backtracks; ++backtrack) {
          trial.segment(3, free_) = q.segment(3, free_) + step * delta;
          const double trial_energy = line_.static_energy(trial, options, &frozen);
          if (std::isfinite(trial_energy) && trial_energy <= energy + kArmijo * step * slope) {
            accepted = true;
            break;
          }
          // Close to an equilibrium, along directions of little stiffness (the nodes beside a
          // slack fold), the energy change of a step falls below the round-off of the energy
          // itself and the Armijo test cannot tell steps apart: a full step whose energy is the
          // same to round-off is then taken if it reduces the residual.
          if (backtrack == 0 && std::isfinite(trial_energy) &&
              std::abs(trial_energy - energy) <= energy_round_off) {
            const double trial_norm = evaluate(trial, law, lambda, false);
            if (trial_norm < norm) {
              accepted = true;
              break;
            }
          }
          step *= 0.5;
        }
        if (accepted) {
          q = trial;
          shift = std::max(shift / 3.0, shift_floor);
        } else {
          shift *= 10.0;
        }
      }
      if (!accepted) {
        norm = evaluate(q, law, lambda, true);
        return within_round_off(q, norm) ? Status::kConverged : Status::kNotConverged;
      }
      norm = evaluate(q, law, lambda, true);
    }
    // The budget spent inside the round-off floor: no step can do better (spec, step 5).
    if (converged(q, lambda, norm)) return Status::kConverged;
    return within_round_off(q, norm) ? Status::kConverged : Status::kNotConverged;
  }

  /// True if no element is compressed beyond the round-off band.
  bool all_in_tension(const Eigen::VectorXd& q) const {
    for (int e = 0; e < line_.element_count(); ++e) {
      const double length = (q.segment<3>(3 * e + 3) - q.segment<3>(3 * e)).norm();
      if (length / line_.elements()[e].params.unstretched_length - 1.0 < -kCompressionBand)
        return false;
    }
    return true;
  }

  /// The accepted state with its tensions and end forces under the tension-only law.
  StaticResult result(const Eigen::VectorXd& q, const std::string& seed, const std::string& stage) {
    StaticResult out;
    out.q = q;
    out.element_tension.resize(line_.element_count());
    out.seed = seed;
    out.stage = stage;
    out.iterations = iterations_;
    out.residual_norm = last_norm_;
    out.force_scale = last_scale_;
    sample(q);
    line_.evaluate({q, zero_, zero_}, samples_, options_for(line::CompressionLaw::tension_only(), 1.0),
                   residual_, nullptr, map_, {}, out.element_tension);
    const int last = line_.dof_count() - 3;
    out.end_force << -residual_.segment<3>(0), -residual_.segment<3>(last);
    if (line_.has_friction()) {
      // The dynamic springs start holding the static friction force: a = x + f_s / k.
      line_.friction_forces({q, zero_, zero_}, options_for(line::CompressionLaw::tension_only(), 1.0),
                            out.friction_force);
      line_.horizontal_positions(q, out.friction_anchors);
      for (int i = 0; i < line_.node_count(); ++i)
        out.friction_anchors.segment<2>(2 * i) += out.friction_force.segment<2>(2 * i) / line_.node_contact_stiffness()[i];
    }
    return out;
  }

 private:
  line::EvaluationOptions options_for(line::CompressionLaw law, double lambda) const {
    line::EvaluationOptions options;
    options.law = law;
    options.load_factor = lambda;
    options.hydrodynamics = current_ != nullptr;
    options.friction = friction_;
    return options;
  }

  // The options of the potential part at a base point q: no hydrodynamics, the capped springs
  // with their capacities frozen at q, no mobilised friction.
  line::EvaluationOptions potential_options(const Eigen::VectorXd& q, line::CompressionLaw law, double lambda) {
    line::EvaluationOptions options = options_for(law, lambda);
    options.hydrodynamics = false;
    if (friction_.mode == line::FrictionMode::kCapped) {
      line_.friction_capacities({q, zero_, zero_}, options, frozen_capacity_);
      options.friction.frozen_capacity = &frozen_capacity_;
    } else {
      options.friction = {};
    }
    return options;
  }

  void sample(const Eigen::VectorXd& q) {
    if (current_) {
      line_.sample_fluid(*current_, q, 0.0, samples_);
    } else {
      std::fill(samples_.begin(), samples_.end(), env::FluidSample{});
    }
  }

  double evaluate(const Eigen::VectorXd& q, line::CompressionLaw law, double lambda, bool with_tangent) {
    sample(q);
    line_.evaluate({q, zero_, zero_}, samples_, options_for(law, lambda), residual_,
                   with_tangent ? &tangent_ : nullptr, map_, {0.0, 1.0, 0.0}, {});
    return residual_.segment(3, free_).lpNorm<Eigen::Infinity>();
  }

  // The external loads at q that are not potential forces: the hydrodynamic force (drag of
  // the current and the dry-buoyancy recovery) and the mobilised friction; the residual of the
  // potential part (potential options) minus the full residual.
  Eigen::VectorXd nonpotential_force(const Eigen::VectorXd& q, double lambda,
                                     line::EvaluationOptions potential) {
    Eigen::VectorXd force = Eigen::VectorXd::Zero(line_.dof_count());
    if (!current_ && friction_.mode != line::FrictionMode::kMobilised) return force;
    potential.law = line::CompressionLaw::two_sided();
    line_.evaluate({q, zero_, zero_}, samples_, potential, dry_residual_, nullptr, map_, {}, {});
    sample(q);
    line::EvaluationOptions full = options_for(line::CompressionLaw::two_sided(), lambda);
    line_.evaluate({q, zero_, zero_}, samples_, full, residual_, nullptr, map_, {}, {});
    force = dry_residual_ - residual_;
    return force;
  }

  // s: the largest of the external load, the seabed reaction and the current drag (inf-norms).
  double force_scale(const Eigen::VectorXd& q, double lambda) {
    double scale = lambda * 0.5 * largest_nodal_load();
    if (line_.environment().has_seabed()) {
      for (int i = 1; i + 1 < line_.node_count(); ++i) {
        const Eigen::Vector3d x = q.segment<3>(3 * i);
        const auto contact = load::evaluate_surface_contact(
            lambda * line_.node_contact_stiffness()[i], 0.0,
            line_.environment().floor_at(x.x(), x.y()), x, Eigen::Vector3d::Zero());
        scale = std::max(scale, contact.normal_force);
      }
    }
    if (current_ || friction_.mode == line::FrictionMode::kMobilised) {
      const Eigen::VectorXd saved = residual_;
      const Eigen::VectorXd frozen = frozen_capacity_;
      const line::EvaluationOptions potential = potential_options(q, line::CompressionLaw::two_sided(), lambda);
      scale = std::max(scale, nonpotential_force(q, lambda, potential).segment(3, free_).lpNorm<Eigen::Infinity>());
      residual_ = saved;
      frozen_capacity_ = frozen;
    }
    return scale;
  }

  double round_off_floor(const Eigen::VectorXd& q) const {
    return 16.0 * kEpsilon * max_axial_ * std::max(q.lpNorm<Eigen::Infinity>(), max_element_length_);
  }

  bool converged(const Eigen::VectorXd& q, double lambda, double norm) {
    last_norm_ = norm;
    last_scale_ = force_scale(q, lambda);
    return norm < settings_.relative_tolerance * last_scale_ || norm < settings_.absolute_tolerance;
  }

  bool within_round_off(const Eigen::VectorXd& q, double norm) {
    last_norm_ = norm;
    return norm <= round_off_floor(q);
  }

  const line::TensionLine& line_;
  const env::FluidField* current_;
  StaticSettings settings_;
  line::FrictionEvaluation friction_;
  Eigen::VectorXd frozen_capacity_;
  std::vector<int> map_;
  int free_;
  int width_;
  math::BandMatrix tangent_;
  math::BandLu lu_;
  Eigen::VectorXd residual_, dry_residual_, zero_;
  std::vector<env::FluidSample> samples_;
  double max_axial_{0.0};
  double max_element_length_{0.0};
  double min_element_length_{std::numeric_limits<double>::infinity()};
  int iterations_{0};
  double last_norm_{0.0};
  double last_scale_{0.0};
};

// One law's solve at full load, with load continuation as its fallback.
template <class Solve>
bool solve_with_continuation(Eigen::VectorXd& q, const Eigen::VectorXd& seed, Solve&& solve,
                             std::string& stage, const std::string& name) {
  q = seed;
  if (solve(q, 1.0)) {
    stage = name;
    return true;
  }
  q = seed;
  for (double lambda : kLoadStages)
    if (!solve(q, lambda)) return false;
  stage = name + " with load continuation";
  return true;
}

}  // namespace

namespace {

// The steps 2 to 4 from one seed: the result, or nothing with the reasons added to notes.
std::optional<StaticResult> solve_from_seed(StaticSolver& solver, const line::TensionLine& line, const Seed& seed,
                                            double nodal_load, std::vector<std::string>& notes);

StaticResult solve_with_friction(const line::TensionLine& line, const Eigen::Vector3d& end_a,
                                 const Eigen::Vector3d& end_b, const env::FluidField* current,
                                 const StaticSettings& settings, MessageSink* messages,
                                 const line::FrictionEvaluation& friction, const Seed* first_seed) {
  std::vector<std::string> notes;
  std::vector<Seed> seeds;
  if (first_seed) seeds.push_back(*first_seed);
  for (Seed& seed : static_seeds(line, end_a, end_b, notes)) seeds.push_back(std::move(seed));
  StaticSolver solver(line, current, settings, friction);
  const double nodal_load = solver.largest_nodal_load();

  for (const Seed& seed : seeds) {
    try {
      if (auto result = solve_from_seed(solver, line, seed, nodal_load, notes)) return *result;
    } catch (const Error& error) {
      // An iterate the element cannot evaluate (two nodes on top of each other): this seed
      // fails, the next one is tried.
      notes.push_back(seed.name + ": " + error.what());
    }
  }

  std::string reason;
  for (const std::string& note : notes) reason += "; " + note;
  if (messages) messages->error(line.name() + ": no admissible static equilibrium" + reason);
  throw ConvergenceError(line.name(), "static equilibrium", "was not found" + reason);
}

std::optional<StaticResult> solve_from_seed(StaticSolver& solver, const line::TensionLine& line, const Seed& seed,
                                            double nodal_load, std::vector<std::string>& notes) {
  Eigen::VectorXd q;
  std::string stage;
  // Step 2: compression-capable Newton; a state with every element in tension is the
  // tension-only equilibrium. A compressed strut or arch is rejected.
  const auto two_sided = [&](Eigen::VectorXd& x, double lambda) {
    return solver.newton(x, line::CompressionLaw::two_sided(), lambda) == Status::kConverged;
  };
  if (solve_with_continuation(q, seed.q, two_sided, stage, "compression-capable Newton") &&
      solver.all_in_tension(q)) {
    return solver.result(q, seed.name, stage);
  }
  notes.push_back(seed.name + ": compression-capable Newton " +
                  (stage.empty() ? "did not converge" : "reached a compressed state"));

  // Step 3: tension-only stages, the compressed branch softened to r EA and then removed.
  const auto tension_only = [&](Eigen::VectorXd& x, double lambda) {
    for (const double fraction : {1e-3, 1e-7, 0.0}) {
      const line::CompressionLaw law{fraction * nodal_load / line.largest_axial_stiffness()};
      if (solver.levenberg_marquardt(x, law, lambda) != Status::kConverged && fraction == 0.0)
        return false;
    }
    return true;
  };
  stage.clear();
  if (solve_with_continuation(q, seed.q, tension_only, stage, "tension-only Levenberg-Marquardt")) {
    return solver.result(q, seed.name, stage);
  }
  notes.push_back(seed.name + ": tension-only stages did not converge (residual " +
                  format_value(solver.last_norm()) + " N against scale " +
                  format_value(solver.last_scale()) + " N)");
  return std::nullopt;
}

}  // namespace

StaticResult solve_tension_line_statics(const line::TensionLine& line, const Eigen::Vector3d& end_a,
                                        const Eigen::Vector3d& end_b, const env::FluidField* current,
                                        const StaticSettings& settings, MessageSink* messages) {
  for (int k = 0; k < 3; ++k) {
    require_finite(end_a[k], line.name(), "End A position");
    require_finite(end_b[k], line.name(), "End B position");
  }
  if (line.element_count() < 2)
    throw InputError(line.name(), "NumSegs", "must give at least 2 elements for a static solve",
                     std::to_string(line.element_count()));
  if (line.has_friction() && settings.mobilised_friction)
    return solve_with_friction(line, end_a, end_b, current, settings, messages,
                               {line::FrictionMode::kMobilised, nullptr, nullptr}, nullptr);
  if (!line.has_friction() || current == nullptr)
    return solve_with_friction(line, end_a, end_b, current, settings, messages, {}, nullptr);

  // In a current the springs hold the line from its still-water laid shape (spec): solve that
  // first, then the current with capped springs referenced to it, starting from it.
  const StaticResult still = solve_with_friction(line, end_a, end_b, nullptr, settings, messages, {}, nullptr);
  if (messages)
    messages->info(line.name() + ": still-water laid shape for the seabed friction from the " + still.seed + " seed");
  Eigen::VectorXd reference;
  line.horizontal_positions(still.q, reference);
  const Seed laid{"still-water equilibrium", still.q};
  StaticResult result = solve_with_friction(line, end_a, end_b, current, settings, messages,
                                            {line::FrictionMode::kCapped, &reference, nullptr}, &laid);
  result.friction_reference = still.q;
  return result;
}

}  // namespace cabledyn::statics
