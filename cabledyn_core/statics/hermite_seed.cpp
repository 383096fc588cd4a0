// Step 1 of the Hermite statics: the exact EI = 0 seed from the multi-segment extensible
// catenary (spec "Static equilibrium / Hermite path", step 1), its segments the runs of equal
// weight per length (sections, and the smeared attachment weights of the statics' first stage).
#include "cabledyn_core/statics/hermite_cable_statics.hpp"

#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/catenary.hpp"
#include "cabledyn_core/math/root_finding.hpp"

namespace cabledyn::statics {
namespace {

using Eigen::Vector3d;

bool end_b_on_seabed(const line::HermiteLine& line, const Vector3d& r_b) {
  const env::Environment& environment = line.environment();
  if (!environment.has_seabed()) return false;
  const double floor = environment.floor_at(r_b.x(), r_b.y()).z;
  return r_b.z() <= floor + 1e-6 * std::max(1.0, std::abs(floor));
}

// The last element of the run starting at e: the elements of one section with one weight per
// length (a section carrying smeared attachment weights is several runs).
int last_of_run(const line::HermiteLine& line, int e) {
  const auto& elements = line.elements();
  int last = e;
  while (last + 1 < line.element_count() && elements[last + 1].section == elements[e].section &&
         elements[last + 1].submerged_weight == elements[e].submerged_weight)
    ++last;
  return last;
}

// Re-solves of the seed with the sections split at the still waterline.
constexpr int kSeedWaterlinePasses = 8;

// The sections as catenary segments split where the profile (End B at height z_b) crosses
// z = 0: the submerged weight below, the dry weight w + rho g A above.
std::vector<math::CatenarySegment> split_at_waterline(const line::HermiteLine& line,
                                                      const math::CatenaryProfile& profile, double z_b) {
  const auto& elements = line.elements();
  const auto& arc = line.node_arc_length();
  auto height = [&](double s) { return z_b + profile.at(std::clamp(s, 0.0, profile.length())).z; };
  std::vector<math::CatenarySegment> out;
  auto add_piece = [&](double from, double to, const line::HermiteElementData& element) {
    if (!(to > from)) return;
    const bool dry = height(0.5 * (from + to)) > 0.0;
    const double w = element.submerged_weight + (dry ? element.buoyancy_per_length : 0.0);
    out.push_back({to - from, element.params.axial_stiffness, w});
  };
  int e = 0;
  while (e < line.element_count()) {
    const int last = last_of_run(line, e);
    double start = arc[e];
    for (int k = e; k <= last; ++k) {
      const double z0 = height(arc[k]), z1 = height(arc[k + 1]);
      if ((z0 > 0.0) == (z1 > 0.0)) continue;
      const math::RootResult root = math::find_bracketed_root(
          [&](double s) { return math::ValueAndSlope{height(s), NAN}; }, arc[k], arc[k + 1], NAN);
      add_piece(start, root.x, elements[e]);
      start = root.x;
    }
    add_piece(start, arc[last + 1], elements[e]);
    e = last + 1;
  }
  return out;
}

bool same_pieces(const std::vector<math::CatenarySegment>& a, const std::vector<math::CatenarySegment>& b,
                 double tolerance) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::abs(a[k].length - b[k].length) > tolerance || a[k].submerged_weight != b[k].submerged_weight)
      return false;
  return true;
}

}  // namespace

Eigen::VectorXd hermite_catenary_seed(const line::HermiteLine& line, const Vector3d& r_a,
                                      const Vector3d& r_b, std::string* seed_regime) {
  const auto& elements = line.elements();
  math::CatenaryProblem problem;
  problem.name = line.name();
  // One catenary segment per run of equal weight per length (a section boundary, or where a
  // smeared attachment weight starts or ends).
  for (int e = 0; e < line.element_count();) {
    const int last = last_of_run(line, e);
    problem.segments.push_back({0.0, elements[e].params.axial_stiffness, elements[e].submerged_weight});
    for (int k = e; k <= last; ++k) problem.segments.back().length += elements[k].params.unstretched_length;
    e = last + 1;
  }
  // The chord's vertical plane, in the anchor frame: x from End B toward End A, z up.
  Vector3d horizontal(r_a.x() - r_b.x(), r_a.y() - r_b.y(), 0.0);
  problem.horizontal_span = horizontal.norm();
  horizontal = problem.horizontal_span > 0.0 ? Vector3d(horizontal / problem.horizontal_span)
                                             : Vector3d::UnitX();
  problem.vertical_rise = r_a.z() - r_b.z();
  problem.anchor_on_seabed = end_b_on_seabed(line, r_b);
  math::CatenarySolution solution = math::solve_catenary(problem);
  math::CatenaryProfile profile(problem, solution);
  // A line above the still waterline carries its dry weight there (the static solve recovers
  // that buoyancy): the sections are split where the profile crosses z = 0 and re-solved.
  for (int pass = 0; pass < kSeedWaterlinePasses; ++pass) {
    std::vector<math::CatenarySegment> split = split_at_waterline(line, profile, r_b.z());
    if (same_pieces(split, problem.segments, 1e-9 * line.unstretched_length())) break;  // wholly below: as it was
    problem.segments = std::move(split);
    solution = math::solve_catenary(problem);
    profile = math::CatenaryProfile(problem, solution);
  }
  if (seed_regime) *seed_regime = std::string("catenary (") + math::regime_name(solution.regime) + ")";

  Eigen::VectorXd q(line.dof_count());
  const auto& arc = line.node_arc_length();
  for (int i = 0; i < line.node_count(); ++i) {
    const double s = std::min(arc[i], profile.length());
    const math::CatenaryPoint point = profile.at(s);
    q.segment<3>(6 * i) = r_b + point.x * horizontal + point.z * Vector3d::UnitZ();
    const line::HermiteElementData& element = elements[std::min(i, line.element_count() - 1)];
    // Along the arc (End A toward End B) the line runs against its tension's pull toward End A.
    Vector3d direction = -(point.horizontal_tension * horizontal + point.vertical_tension * Vector3d::UnitZ());
    if (!(direction.norm() > 1e-12 * std::max(1.0, point.tension))) direction = -horizontal;
    q.segment<3>(6 * i + 3) =
        (1.0 + point.tension / element.params.axial_stiffness) * direction.normalized();
  }
  // The end positions exactly (the profile closes to round-off).
  q.segment<3>(0) = r_a;
  q.segment<3>(6 * (line.node_count() - 1)) = r_b;
  return q;
}

}  // namespace cabledyn::statics
