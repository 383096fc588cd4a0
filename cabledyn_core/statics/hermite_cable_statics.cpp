// The routes of the Hermite statics (spec "Static equilibrium / Hermite path"): the
// continuation route on the deck mesh, its repetition on a refined or graded mesh (step 3),
// the fallback list (continuation in buoyancy, mesh sequencing), and the splitting of a
// compressed state before it is rejected (step 4). One attempt on one mesh is
// statics/hermite_static_route; the meshes are statics/hermite_mesh.
#include "cabledyn_core/statics/hermite_cable_statics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/statics/hermite_adaptive_mesh.hpp"
#include "cabledyn_core/statics/hermite_mesh.hpp"
#include "cabledyn_core/statics/hermite_static_route.hpp"

namespace cabledyn::statics {
namespace {

using Eigen::Vector3d;
using detail::RouteAttempt;
using detail::RouteFailure;
using detail::RouteStart;

// The continuation's iteration budget on a refined mesh: this divided by its element count
// (spec step 1: a solve that converges there does so within it).
constexpr double kIterationBudget = 2e6;
// A coarse level of the mesh sequencing keeps its elements within one bending length.
constexpr double kCoarsestElement = 1.0;
constexpr int kMaxSequenceLevels = 12;
// Buoyancy continuation: the first step of the net-buoyancy fraction and the smallest one.
constexpr double kBuoyancyStep = 0.25;
constexpr double kSmallestBuoyancyStep = 1.0 / 64.0;
// The graded mesh's first element, as a fraction of the boundary layer sqrt(EI/T).
constexpr double kGradedFirstElement = 0.5;
// Step 4: the compression band's fraction of the peak tension, and the splitting passes.
constexpr double kPeakTensionFraction = 1e-3;
constexpr int kSplitPasses = 2;

std::string elements_text(const line::HermiteLine& line) {
  return std::to_string(line.element_count()) + " elements";
}

bool net_buoyant(const line::HermiteLine& line) {
  for (const auto& element : line.elements())
    if (element.submerged_weight < 0.0) return true;
  return false;
}

// The sections with the net buoyancy of every buoyant section scaled by fraction (its mass
// per length moved toward the displaced mass): the family of the continuation in buoyancy.
std::vector<line::HermiteSection> buoyancy_scaled(const line::HermiteLine& line, double fraction) {
  std::vector<line::HermiteSection> sections = line.sections();
  const env::Environment& environment = line.environment();
  for (line::HermiteSection& section : sections) {
    const double area = 0.25 * std::numbers::pi * section.type.diameter * section.type.diameter;
    const double displaced = environment.water_density * area;
    if (section.type.mass_per_length < displaced)
      section.type.mass_per_length = displaced + fraction * (section.type.mass_per_length - displaced);
  }
  return sections;
}

// The route solver of one line: it keeps the trail of what was tried for the final message.
class RouteSolver {
 public:
  RouteSolver(const line::HermiteLine& line, const Vector3d& r_a, const Vector3d& r_b,
              const HermiteCableStaticsSettings& settings)
      : line_(line), r_a_(r_a), r_b_(r_b), settings_(settings) {}

  /// The continuation route on the deck mesh, then on a graded or refined mesh (step 3).
  std::optional<HermiteCableStatics> continuation_routes() {
    if (settings_.skip_continuation_route_for_test) {
      trail_.push_back("continuation: skipped (test hook)");
      return std::nullopt;
    }
    RouteAttempt main = attempt(line_, "continuation on the deck mesh", {});
    if (main.solution) {
      // A restrained end whose boundary layer is shorter than its element also shows as a
      // compression at that end (spec step 3): the mesh graded toward it, if that converges.
      for (int end = 0; end < 2; ++end) {
        const double layer = boundary_layer(line_, end);
        const int element = end == 0 ? 0 : line_.element_count() - 1;
        const double length = line_.elements()[element].params.unstretched_length;
        double mean = 0.0;
        if (!settings_.grade_compressed_restrained_end || !(layer < length) ||
            !compressed_at(*main.solution, element, mean))
          continue;
        const std::string side = end == 0 ? "A" : "B";
        trail_.push_back("continuation on the deck mesh (" + elements_text(line_) + "): compressed at End " + side +
                         " (element-mean axial force " + format_value(mean) + " N), whose boundary layer " +
                         format_value(layer) + " m is shorter than its " + format_value(length) + " m element");
        auto graded = line_on(line_, graded_sections(line_.sections(), end, kGradedFirstElement * layer));
        const std::string route = "continuation on a mesh graded toward End " + side;
        RouteAttempt next = attempt(*graded, route, {});
        if (next.solution) return finish(std::move(next), std::move(graded), route);
      }
      return finish(std::move(main), nullptr, "continuation on the deck mesh");
    }
    const RouteFailure failure = main.failure;
    // A restrained end whose boundary layer is shorter than its element (a polish that does
    // not converge): the mesh graded toward that end.
    if (failure == RouteFailure::kPolish || failure == RouteFailure::kContinuation)
      for (int end = 0; end < 2; ++end) {
        const double layer = boundary_layer(line_, end);
        const int element = end == 0 ? 0 : line_.element_count() - 1;
        if (!(layer < line_.elements()[element].params.unstretched_length)) continue;
        auto graded = line_on(line_, graded_sections(line_.sections(), end, kGradedFirstElement * layer));
        const std::string route = std::string("continuation on a mesh graded toward End ") + (end == 0 ? "A" : "B");
        RouteAttempt next = attempt(*graded, route, {});
        if (next.solution) return finish(std::move(next), std::move(graded), route);
      }
    // A deck mesh too coarse for the bending length: refined by powers of two until the
    // elements are at most half of it, then coarser powers down to twice the deck mesh when
    // the continuation runs out of its budget.
    const bool coarse_symptom = failure == RouteFailure::kContinuation || failure == RouteFailure::kPolish ||
                                failure == RouteFailure::kFold || failure == RouteFailure::kBudget;
    const int factor = refinement_factor(line_);
    if (coarse_symptom && factor > 1)
      for (int f = factor; f >= 2; f /= 2) {
        auto refined = line_on(line_, refined_sections(line_.sections(), f));
        RouteStart start;
        start.iteration_budget = static_cast<long>(kIterationBudget / refined->element_count());
        const std::string route = "continuation on the deck mesh refined " + std::to_string(f) + " times";
        RouteAttempt next = attempt(*refined, route, start);
        if (next.solution) return finish(std::move(next), std::move(refined), route);
        if (next.failure != RouteFailure::kBudget) break;
      }
    return std::nullopt;
  }

  /// The fallback list: the continuation in buoyancy for a net-buoyant line, then the mesh
  /// sequencing.
  std::optional<HermiteCableStatics> fallbacks() {
    if (net_buoyant(line_)) {
      RouteAttempt buoyant = buoyancy_continuation(line_);
      if (buoyant.solution) return finish(std::move(buoyant), nullptr, "continuation in buoyancy");
    }
    return sequenced();
  }

  /// Mesh sequencing: the equilibrium selected on a coarse mesh that keeps the section
  /// interfaces, prolonged through the Hermite interpolant and polished on each finer level
  /// and finally on the deck mesh.
  std::optional<HermiteCableStatics> sequenced() {
    std::vector<std::vector<line::HermiteSection>> levels{line_.sections()};
    while (static_cast<int>(levels.size()) < kMaxSequenceLevels) {
      std::vector<line::HermiteSection> coarser = coarsened_sections(levels.back());
      if (total_segments(coarser) == total_segments(levels.back())) break;
      const auto candidate = line_on(line_, coarser);
      if (!within_bending_length(*candidate)) break;
      levels.push_back(std::move(coarser));
    }
    std::unique_ptr<line::HermiteLine> level = line_on(line_, levels.back());
    const int coarse_elements = level->element_count();
    const std::string coarse = "mesh sequencing, coarse level";
    RouteAttempt current = attempt(*level, coarse, {});
    if (!current.solution && net_buoyant(*level)) current = buoyancy_continuation(*level);
    if (!current.solution) return std::nullopt;
    int total_iterations = current.iterations, total_stages = current.solution->stages;
    for (int k = static_cast<int>(levels.size()) - 2; k >= 0; --k) {
      std::unique_ptr<line::HermiteLine> finer = line_on(line_, levels[k]);
      const Eigen::VectorXd start_state = prolong_state(*level, current.solution->q, *finer);
      RouteStart start;
      start.state = &start_state;
      current = attempt(*finer, "mesh sequencing, polish on " + elements_text(*finer), start);
      if (!current.solution) return std::nullopt;
      total_iterations += current.iterations;
      total_stages += current.solution->stages;
      level = std::move(finer);
    }
    current.solution->iterations = total_iterations;
    current.solution->stages = total_stages;
    current.solution->seed = "catenary, mesh-sequenced from " + std::to_string(coarse_elements) + " elements";
    return finish(std::move(current), nullptr, "mesh sequencing (" + std::to_string(levels.size()) + " levels)");
  }

  /// Step 4 with tensile_safety True: the elements of a compressed three-element window (and
  /// their neighbours) split and the state polished again, at most two passes; then the
  /// compression is named. The element budget is relative to the mesh the splitting starts on.
  HermiteCableStatics split_compression(HermiteCableStatics solved) {
    const int budget = settings_.split_element_budget_factor * solved.line_or(line_).element_count();
    int previous_worst = -1;
    for (int pass = 0;; ++pass) {
      const line::HermiteLine& mesh = solved.line_or(line_);
      const std::vector<double>& force = solved.element_mean_axial_force;
      const std::vector<double> means = detail::three_element_means(mesh, force);
      const double peak = std::max(0.0, *std::max_element(force.begin(), force.end()));
      std::vector<int> compressed;
      int worst = -1;
      double worst_margin = 0.0, worst_band = 0.0;
      for (int e = 0; e < mesh.element_count(); ++e) {
        const double band = std::min(settings_.tensile_strain_tolerance * mesh.elements()[e].params.axial_stiffness,
                                     kPeakTensionFraction * peak);
        if (!(means[e] < -band)) continue;
        compressed.push_back(e);
        if (worst < 0 || means[e] + band < worst_margin) {
          worst = e;
          worst_margin = means[e] + band;
          worst_band = band;
        }
      }
      if (compressed.empty()) {
        solved.split_passes = pass;
        return solved;
      }
      const bool at_end = worst == 0 || worst == mesh.element_count() - 1;
      const std::string where = "element " + std::to_string(worst + 1) + " of " + elements_text(mesh) +
                                ": three-element mean axial force " + format_value(means[worst]) +
                                " N below the band -" + format_value(worst_band) + " N";
      if (at_end && pass > 0 && previous_worst >= 0)
        throw AdmissibilityError(line_.name(), "static equilibrium",
                                 "is compressed at " + where + ", the reaction of a held " +
                                     (worst == 0 ? "End A" : "End B") +
                                     " that no splitting changes (tensile_safety True)",
                                 format_value(means[worst]));
      if (pass == kSplitPasses)
        throw AdmissibilityError(line_.name(), "static equilibrium",
                                 "is compressed at " + where + " after " + std::to_string(kSplitPasses) +
                                     " splitting passes (tensile_safety True)",
                                 format_value(means[worst]));
      std::vector<int> split;
      for (int e : compressed)
        for (int k = std::max(0, e - 1); k <= std::min(mesh.element_count() - 1, e + 1); ++k) split.push_back(k);
      std::sort(split.begin(), split.end());
      split.erase(std::unique(split.begin(), split.end()), split.end());
      if (mesh.element_count() + static_cast<int>(split.size()) > budget)
        throw AdmissibilityError(line_.name(), "static equilibrium",
                                 "is compressed at " + where + "; splitting would pass the element budget of " +
                                     std::to_string(budget) + " (tensile_safety True)",
                                 format_value(means[worst]));
      auto finer = line_on(line_, split_sections(mesh, split));
      const Eigen::VectorXd start_state = prolong_state(mesh, solved.q, *finer);
      RouteStart start;
      start.state = &start_state;
      RouteAttempt next = attempt(*finer, "polish on the split mesh", start);
      if (!next.solution)
        throw AdmissibilityError(line_.name(), "static equilibrium",
                                 "is compressed at " + where + " and the polish on the split mesh of " +
                                     elements_text(*finer) + " did not converge (tensile_safety True): " + next.reason,
                                 format_value(means[worst]));
      const std::string route = solved.route + ", split";
      std::vector<std::string> notes = std::move(solved.notes);
      solved = finish(std::move(next), std::move(finer), route);
      solved.notes.insert(solved.notes.begin(), notes.begin(), notes.end());
      previous_worst = at_end ? worst : -1;
    }
  }

  /// adaptive_mesh True: the fragile elements split and the state polished again, pass after
  /// pass, until the mesh is no longer fragile; at the cap (adaptive_passes, the element
  /// budget, or a polish that fails) the last accepted state stays and a note says what is
  /// still fragile.
  HermiteCableStatics adaptive_refine(HermiteCableStatics solved) {
    const int budget = settings_.split_element_budget_factor * line_.element_count();
    const std::string base_route = solved.route;
    for (int pass = 0;; ++pass) {
      const line::HermiteLine& mesh = solved.line_or(line_);
      const MeshFragility fragile = diagnose_mesh_fragility(mesh, solved.q);
      if (!fragile.fragile()) return solved;
      const std::vector<int> split = elements_of_fragile_sections(mesh, fragile);
      std::string cap;
      if (pass == settings_.adaptive_passes) cap = std::to_string(pass) + " refinement passes";
      else if (mesh.element_count() + static_cast<int>(split.size()) > budget)
        cap = "the element budget of " + std::to_string(budget);
      std::unique_ptr<line::HermiteLine> finer;
      RouteAttempt next;
      if (cap.empty()) {
        finer = line_on(line_, split_sections(mesh, split));
        const Eigen::VectorXd start_state = prolong_state(mesh, solved.q, *finer);
        RouteStart start;
        start.state = &start_state;
        next = attempt(*finer, "polish on the adaptively refined mesh", start);
        if (!next.solution) cap = "a polish on " + elements_text(*finer) + " that did not converge";
      }
      if (!cap.empty()) {
        solved.notes.push_back(line_.name() + ": adaptive_mesh stopped at " + cap + " with the mesh of " +
                               elements_text(mesh) + " still fragile: " + std::to_string(fragile.turning_elements) +
                               " element(s) turning by more than L0 kappa = " + format_value(kFragileTurn) +
                               " (largest " + format_value(fragile.largest_turn) + "), " +
                               std::to_string(fragile.contact_islands) + " seabed contact run(s) of fewer than " +
                               std::to_string(kResolvedContactRun) + " nodes");
        return solved;
      }
      const int passes = pass + 1;
      const std::string route = base_route + ", adaptively refined (" + std::to_string(passes) +
                                (passes == 1 ? " pass)" : " passes)");
      std::vector<std::string> notes = std::move(solved.notes);
      solved = finish(std::move(next), std::move(finer), route);
      solved.notes.insert(solved.notes.begin(), notes.begin(), notes.end());
      solved.adaptive_passes = passes;
    }
  }

  /// Rethrows the first route's error with the trail of the routes tried.
  [[noreturn]] void throw_failure() const {
    std::string trail;
    for (const std::string& entry : trail_) trail += (trail.empty() ? "" : "; ") + entry;
    try {
      if (first_error_) std::rethrow_exception(first_error_);
    } catch (const Error& error) {
      const std::string reason = error.reason() + " (routes tried: " + trail + ")";
      if (error.kind() == ErrorKind::kAdmissibility)
        throw AdmissibilityError(error.object(), error.quantity(), reason, error.value());
      throw ConvergenceError(error.object(), error.quantity(), reason, error.value());
    }
    throw ConvergenceError(line_.name(), "static equilibrium", "no route converged (routes tried: " + trail + ")");
  }

 private:
  RouteAttempt attempt(const line::HermiteLine& mesh, const std::string& route, const RouteStart& start) {
    RouteAttempt result = detail::run_route(mesh, r_a_, r_b_, settings_, start);
    if (!result.solution) {
      trail_.push_back(route + " (" + elements_text(mesh) + "): " + detail::failure_name(result.failure));
      if (!first_error_) first_error_ = result.error;
    }
    return result;
  }

  HermiteCableStatics finish(RouteAttempt done, std::unique_ptr<line::HermiteLine> mesh, std::string route) {
    HermiteCableStatics out = std::move(*done.solution);
    out.mesh = std::move(mesh);
    out.route = std::move(route);
    out.routes_failed = trail_;
    return out;
  }

  // Whether the end element's own mean axial force is below the step-4 band
  // -min(tensile_strain_tolerance EA, 1e-3 peak tension); mean gets it. The element's own,
  // not the three-element mean of step 4: an end window has only two elements, and an end
  // element under-resolving its boundary layer dips alone (-2.8 kN beside +7 kN neighbours on
  // the lazy wave clamped at its anchor, docs/theory_hermite_cable.md).
  bool compressed_at(const HermiteCableStatics& solved, int element, double& mean) const {
    const std::vector<double>& force = solved.element_mean_axial_force;
    const double peak = std::max(0.0, *std::max_element(force.begin(), force.end()));
    const double band = std::min(settings_.tensile_strain_tolerance * line_.elements()[element].params.axial_stiffness,
                                 kPeakTensionFraction * peak);
    mean = force[static_cast<std::size_t>(element)];
    return mean < -band;
  }

  // sqrt(EI/T) at an end, with T from the catenary seed's stretch there.
  double boundary_layer(const line::HermiteLine& line, int end) const {
    const line::HermiteEndConnection& connection = end == 0 ? settings_.connections.a : settings_.connections.b;
    if (!connection.restrained()) return HUGE_VAL;
    const Eigen::VectorXd seed = hermite_catenary_seed(line, r_a_, r_b_);
    const int node = end == 0 ? 0 : line.node_count() - 1;
    const line::HermiteElementData& element = line.elements()[end == 0 ? 0 : line.element_count() - 1];
    const double tension = element.params.axial_stiffness * (seed.segment<3>(6 * node + 3).norm() - 1.0);
    if (!(tension > 0.0)) return HUGE_VAL;
    return std::sqrt(element.params.bending_stiffness / tension);
  }

  static int total_segments(const std::vector<line::HermiteSection>& sections) {
    int total = 0;
    for (const auto& section : sections) total += section.segments;
    return total;
  }

  static bool within_bending_length(const line::HermiteLine& line) {
    for (const auto& element : line.elements())
      if (element.params.unstretched_length > kCoarsestElement * bending_length(element)) return false;
    return true;
  }

  // The continuation in buoyancy on `mesh`: the buoyant sections made neutral, solved by the
  // continuation in EI, then their net buoyancy raised to its value at full EI, each stage a
  // polish from the last, the step halved on a failure.
  RouteAttempt buoyancy_continuation(const line::HermiteLine& mesh) {
    const std::string route = "continuation in buoyancy";
    RouteStart neutral_start;
    neutral_start.audit = false;
    auto neutral = line_on(mesh, buoyancy_scaled(mesh, 0.0));
    RouteAttempt current = attempt(*neutral, route + ", neutral buoyancy", neutral_start);
    if (!current.solution) return current;
    int iterations = current.iterations, stages = current.solution->stages;
    const std::string seed = current.solution->seed;
    double fraction = 0.0, step = kBuoyancyStep;
    while (fraction < 1.0) {
      const double next_fraction = std::min(1.0, fraction + step);
      const bool last = next_fraction >= 1.0;
      std::unique_ptr<line::HermiteLine> scaled = last ? nullptr : line_on(mesh, buoyancy_scaled(mesh, next_fraction));
      const line::HermiteLine& stage_line = last ? mesh : *scaled;
      const Eigen::VectorXd start_state = current.solution->q;
      RouteStart start;
      start.state = &start_state;
      start.audit = last;
      RouteAttempt next = detail::run_route(stage_line, r_a_, r_b_, settings_, start);
      iterations += next.iterations;
      if (next.solution) {
        stages += next.solution->stages;
        current = std::move(next);
        fraction = next_fraction;
        continue;
      }
      step *= 0.5;
      if (step < kSmallestBuoyancyStep) {
        trail_.push_back(route + " (" + elements_text(mesh) + "): stalled at net buoyancy fraction " +
                         format_value(fraction) + ", " + detail::failure_name(next.failure));
        if (!first_error_) first_error_ = next.error;
        return next;
      }
    }
    current.solution->iterations = iterations;
    current.solution->stages = stages;
    current.solution->seed = seed + ", continued in buoyancy";
    return current;
  }

  const line::HermiteLine& line_;
  Vector3d r_a_, r_b_;
  const HermiteCableStaticsSettings& settings_;
  std::vector<std::string> trail_;
  std::exception_ptr first_error_;
};

}  // namespace

namespace {

// The line on `sections` with its attachments' weights applied at fraction `point_fraction` at
// their nodes (the rest smeared over the elements there).
std::unique_ptr<line::HermiteLine> with_point_fraction(const line::HermiteLine& like,
                                                       const std::vector<line::HermiteSection>& sections,
                                                       double point_fraction) {
  line::HermiteAttachmentSet set = like.attachment_set();
  set.point_fraction = point_fraction;
  return std::make_unique<line::HermiteLine>(like.name(), sections, like.environment(), like.quadrature(), set);
}

std::optional<HermiteCableStatics> run_routes(RouteSolver& solver, const HermiteCableStaticsSettings& settings) {
  std::optional<HermiteCableStatics> solved;
  if (settings.route == HermiteStaticsRoute::kSequenced) {
    solved = solver.sequenced();
    if (!solved) solved = solver.continuation_routes();
  } else {
    solved = solver.continuation_routes();
    if (!solved) solved = solver.fallbacks();
  }
  return solved;
}

// Attachments: the equilibrium with every net weight smeared over the elements at its node,
// then the weights carried to the nodes by continuation in the point fraction (steps of 1/2,
// halved on a failure down to 1/64), each stage a polish from the last; the audit on the
// discrete loads. The state lives on the smeared solve's mesh (a refined one carries the same
// attachments).
std::optional<HermiteCableStatics> solve_with_attachments(const line::HermiteLine& line, const Vector3d& r_a,
                                                          const Vector3d& r_b,
                                                          const HermiteCableStaticsSettings& settings) {
  const std::unique_ptr<line::HermiteLine> smeared = with_point_fraction(line, line.sections(), 0.0);
  RouteSolver smeared_solver(*smeared, r_a, r_b, settings);
  std::optional<HermiteCableStatics> solved = run_routes(smeared_solver, settings);
  if (!solved) {
    // The smeared problem's failure is the one to report.
    try {
      smeared_solver.throw_failure();
    } catch (const Error& error) {
      const std::string reason = "with the attachment weights smeared over their elements, " + error.reason();
      if (error.kind() == ErrorKind::kAdmissibility)
        throw AdmissibilityError(error.object(), error.quantity(), reason, error.value());
      throw ConvergenceError(error.object(), error.quantity(), reason, error.value());
    }
  }
  std::unique_ptr<line::HermiteLine> mesh =
      solved->mesh ? with_point_fraction(line, solved->mesh->sections(), 1.0) : nullptr;
  const line::HermiteLine& target = mesh ? *mesh : line;
  double fraction = 0.0, step = 0.5;
  int iterations = solved->iterations, stages = solved->stages;
  detail::RouteAttempt current;
  Eigen::VectorXd state = solved->q;
  while (fraction < 1.0) {
    const double next_fraction = std::min(1.0, fraction + step);
    const bool last = next_fraction >= 1.0;
    const std::unique_ptr<line::HermiteLine> stage =
        last ? nullptr : with_point_fraction(line, target.sections(), next_fraction);
    detail::RouteStart start;
    start.state = &state;
    start.audit = last;
    detail::RouteAttempt next = detail::run_route(last ? target : *stage, r_a, r_b, settings, start);
    iterations += next.iterations;
    if (next.solution) {
      stages += next.solution->stages;
      state = next.solution->q;
      fraction = next_fraction;
      current = std::move(next);
      continue;
    }
    step *= 0.5;
    if (step < 1.0 / 64.0) {
      const std::string reason = "carrying the attachment weights from their smeared start to their nodes stalled "
                                 "at point fraction " + format_value(fraction) + ": " + next.reason;
      if (next.failure == detail::RouteFailure::kUnstable || next.failure == detail::RouteFailure::kFold ||
          next.failure == detail::RouteFailure::kSelfContact)
        throw AdmissibilityError(line.name(), "static equilibrium", reason);
      throw ConvergenceError(line.name(), "static equilibrium", reason);
    }
  }
  HermiteCableStatics out = std::move(*current.solution);
  out.mesh = std::move(mesh);
  out.route = solved->route + ", the attachment weights then carried from smeared to their nodes";
  out.routes_failed = solved->routes_failed;
  out.notes.insert(out.notes.begin(), solved->notes.begin(), solved->notes.end());
  out.seed = solved->seed + ", attachments smeared";
  out.iterations = iterations;
  out.stages = stages;
  return out;
}

}  // namespace

HermiteCableStatics solve_hermite_cable_statics(const line::HermiteLine& line, const Vector3d& r_a,
                                                const Vector3d& r_b, const HermiteCableStaticsSettings& settings,
                                                MessageSink* messages) {
  RouteSolver solver(line, r_a, r_b, settings);
  const bool smeared_start = !line.attachments().empty() && line.attachments().point_fraction() > 0.0;
  std::optional<HermiteCableStatics> solved =
      smeared_start ? solve_with_attachments(line, r_a, r_b, settings) : run_routes(solver, settings);
  if (!solved) solver.throw_failure();
  HermiteCableStatics out = std::move(*solved);
  if (settings.adaptive_mesh) out = solver.adaptive_refine(std::move(out));
  if (settings.reject_compression) out = solver.split_compression(std::move(out));
  if (messages) {
    for (const std::string& note : out.notes) messages->warning(note);
    if (out.mesh)
      messages->warning(line.name() + ": finite-EI statics on a remeshed line of " +
                        std::to_string(out.mesh->element_count()) + " elements (deck mesh " +
                        std::to_string(line.element_count()) + " elements; " + out.route +
                        "); the line's nodes, outputs and dynamics follow that mesh");
    else if (out.route != "continuation on the deck mesh")
      messages->info(line.name() + ": finite-EI statics by " + out.route);
    for (const std::string& failed : out.routes_failed) messages->info(line.name() + ": before it, " + failed);
    messages->info(line.name() + ": Hermite static equilibrium from the " + out.seed + " seed (" +
                   std::to_string(out.stages) + " stages, " + std::to_string(out.iterations) + " iterations)");
  }
  return out;
}

}  // namespace cabledyn::statics
