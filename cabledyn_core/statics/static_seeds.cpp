#include "cabledyn_core/statics/static_seeds.hpp"

#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/catenary.hpp"
#include "cabledyn_core/statics/draped_seed.hpp"

namespace cabledyn::statics {
namespace {

// Unit horizontal vector from End B toward End A (x if the ends are vertically aligned).
Eigen::Vector3d horizontal_direction(const Eigen::Vector3d& end_a, const Eigen::Vector3d& end_b) {
  Eigen::Vector3d d(end_a.x() - end_b.x(), end_a.y() - end_b.y(), 0.0);
  const double norm = d.norm();
  return norm > 1e-12 ? Eigen::Vector3d(d / norm) : Eigen::Vector3d::UnitX();
}

math::CatenaryProblem catenary_problem(const line::TensionLine& line, const Eigen::Vector3d& end_a,
                                       const Eigen::Vector3d& end_b, bool grounded) {
  math::CatenaryProblem problem;
  problem.name = line.name();
  const auto& elements = line.elements();
  // One catenary segment per section (elements of a section are identical).
  for (std::size_t e = 0; e < elements.size(); ++e) {
    if (e == 0 || elements[e].section != elements[e - 1].section) {
      problem.segments.push_back({0.0, elements[e].params.axial_stiffness,
                                  elements[e].submerged_weight});
    }
    problem.segments.back().length += elements[e].params.unstretched_length;
  }
  const Eigen::Vector3d chord = end_a - end_b;
  problem.horizontal_span = std::hypot(chord.x(), chord.y());
  problem.vertical_rise = chord.z();
  problem.anchor_on_seabed = grounded;
  return problem;
}

Eigen::VectorXd catenary_nodes(const line::TensionLine& line, const math::CatenaryProblem& problem,
                               const Eigen::Vector3d& end_a, const Eigen::Vector3d& end_b) {
  const math::CatenarySolution solution = math::solve_catenary(problem);
  const math::CatenaryProfile profile(problem, solution);
  const Eigen::Vector3d direction = horizontal_direction(end_a, end_b);
  Eigen::VectorXd q(line.dof_count());
  const double scale = profile.length() / line.unstretched_length();  // 1 up to round-off
  for (int i = 0; i < line.node_count(); ++i) {
    const double s = std::min(line.node_arc_length()[i] * scale, profile.length());
    const math::CatenaryPoint point = profile.at(s);
    q.segment<3>(3 * i) = end_b + point.x * direction + point.z * Eigen::Vector3d::UnitZ();
  }
  q.segment<3>(0) = end_a;
  q.segment<3>(q.size() - 3) = end_b;
  return q;
}

// Static penetration of each node resting on the bed: its weight share over its stiffness.
std::vector<double> static_penetration(const line::TensionLine& line) {
  std::vector<double> depth(line.node_count(), 0.0);
  const auto& elements = line.elements();
  const auto& stiffness = line.node_contact_stiffness();
  for (int i = 0; i < line.node_count(); ++i) {
    double weight = 0.0;
    if (i > 0) weight += 0.5 * elements[i - 1].submerged_weight * elements[i - 1].params.unstretched_length;
    if (i < line.element_count()) weight += 0.5 * elements[i].submerged_weight * elements[i].params.unstretched_length;
    depth[i] = stiffness[i] > 0.0 ? std::max(weight, 0.0) / stiffness[i] : 0.0;
  }
  return depth;
}

void lift_onto_seabed(const line::TensionLine& line, Eigen::VectorXd& q) {
  if (!line.environment().has_seabed()) return;
  const std::vector<double> penetration = static_penetration(line);
  for (int i = 1; i + 1 < line.node_count(); ++i) {
    const double floor_z = line.environment().floor_at(q[3 * i], q[3 * i + 1]).z;
    q[3 * i + 2] = std::max(q[3 * i + 2], floor_z - penetration[i]);
  }
}

// The H -> 0 limit on a flat seabed: a vertical leg from End A down to the bed, the rest laid
// evenly from its foot to the anchor (slack where it is longer than that distance).
std::optional<Eigen::VectorXd> slack_limit_nodes(const line::TensionLine& line,
                                                 const Eigen::Vector3d& end_a,
                                                 const Eigen::Vector3d& end_b) {
  if (!line.environment().has_seabed()) return std::nullopt;
  const double floor_z = line.environment().floor_at(end_a.x(), end_a.y()).z;
  const double rise = end_a.z() - floor_z;
  const Eigen::Vector3d foot(end_a.x(), end_a.y(), floor_z);
  const double run = (foot - end_b).norm();
  if (rise <= 0.0 || line.unstretched_length() <= rise + run) return std::nullopt;
  Eigen::VectorXd q(line.dof_count());
  const double laid = line.unstretched_length() - rise;
  for (int i = 0; i < line.node_count(); ++i) {
    const double s = line.node_arc_length()[i];
    if (s <= rise) {
      q.segment<3>(3 * i) = end_a - s * Eigen::Vector3d::UnitZ();
    } else {
      const double fraction = (s - rise) / laid;
      q.segment<3>(3 * i) = foot + fraction * (end_b - foot);
    }
  }
  q.segment<3>(0) = end_a;
  q.segment<3>(q.size() - 3) = end_b;
  return q;
}

// The H -> 0 limit where the seabed keeps falling past the fairlead (spec, step 1): the hanging
// leg from End A to its foot F, the excess slid down the frictionless slope past F to a fold P
// (zero tension there), and the run back up the slope, under F, to the anchor. Each laid leg
// takes half the excess; the fold is moved back by less than half an element so that it sits a
// quarter element from a node, which keeps the element across the fold from collapsing onto one
// point (the two legs share the fall line). Laid nodes are put on the floor under them.
std::optional<Eigen::VectorXd> folded_limit_nodes(const line::TensionLine& line,
                                                  const Eigen::Vector3d& end_a,
                                                  const Eigen::Vector3d& end_b) {
  const env::Environment& environment = line.environment();
  if (!environment.has_seabed()) return std::nullopt;
  const env::FloorPoint floor = environment.floor_at(end_a.x(), end_a.y());
  const Eigen::Vector3d away = horizontal_direction(end_a, end_b);  // from the anchor past the foot
  const double fall = floor.dz_dx * away.x() + floor.dz_dy * away.y();  // dz per metre, < 0 falling
  const double rise = end_a.z() - floor.z;
  const Eigen::Vector3d foot(end_a.x(), end_a.y(), floor.z);
  const double run = (foot - end_b).norm();
  const double length = line.unstretched_length();
  if (!(fall < -1e-9) || rise <= 0.0 || length <= rise + run) return std::nullopt;
  const Eigen::Vector3d down_slope = Eigen::Vector3d(away.x(), away.y(), fall).normalized();
  const double element = length / line.element_count();
  const double ideal = 0.5 * (length - rise - run);
  // s_fold = rise + leg at (m + 1/4) element lengths, leg <= ideal (the lower leg a little slack).
  const double quarter = std::floor((rise + ideal) / element - 0.25) + 0.25;
  const double leg = std::max(quarter * element - rise, 0.0);
  if (!(leg > 0.0)) return std::nullopt;
  const Eigen::Vector3d fold = foot + leg * down_slope;
  Eigen::VectorXd q(line.dof_count());
  for (int i = 0; i < line.node_count(); ++i) {
    const double s = line.node_arc_length()[i];
    Eigen::Vector3d x;
    if (s <= rise) {
      x = end_a - s * Eigen::Vector3d::UnitZ();
    } else if (s <= rise + leg) {
      x = foot + (s - rise) * down_slope;
    } else {
      x = fold + (s - rise - leg) / (length - rise - leg) * (end_b - fold);
    }
    if (s > rise) x.z() = environment.floor_at(x.x(), x.y()).z;
    q.segment<3>(3 * i) = x;
  }
  q.segment<3>(0) = end_a;
  q.segment<3>(q.size() - 3) = end_b;
  return q;
}

// Two straight legs A-P-B of total length L (P below the chord midpoint); the chord itself
// when the line is no longer than it. Never compresses an element.
Eigen::VectorXd two_leg_nodes(const line::TensionLine& line, const Eigen::Vector3d& end_a,
                              const Eigen::Vector3d& end_b) {
  const double L = line.unstretched_length();
  const Eigen::Vector3d chord = end_b - end_a;
  const double c = chord.norm();
  Eigen::Vector3d apex = 0.5 * (end_a + end_b);
  if (L > c) {
    // Downward direction normal to the chord (any normal if the chord is vertical).
    Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d t = c > 0.0 ? Eigen::Vector3d(chord / c) : Eigen::Vector3d::UnitX();
    down -= down.dot(t) * t;
    if (down.norm() < 1e-9) down = Eigen::Vector3d::UnitX() - t.x() * t;
    down.normalize();
    apex += std::sqrt(std::max(0.25 * L * L - 0.25 * c * c, 0.0)) * down;
  }
  const double leg_a = (apex - end_a).norm();
  const double leg_b = (end_b - apex).norm();
  const double total = leg_a + leg_b;
  Eigen::VectorXd q(line.dof_count());
  for (int i = 0; i < line.node_count(); ++i) {
    const double d = line.node_arc_length()[i] / L * total;  // never longer than L: no compression
    q.segment<3>(3 * i) = d <= leg_a ? Eigen::Vector3d(end_a + d / leg_a * (apex - end_a))
                                     : Eigen::Vector3d(apex + (d - leg_a) / leg_b * (end_b - apex));
  }
  q.segment<3>(0) = end_a;
  q.segment<3>(q.size() - 3) = end_b;
  return q;
}

}  // namespace

bool anchor_on_seabed(const line::TensionLine& line, const Eigen::Vector3d& end_b) {
  if (!line.environment().has_seabed()) return false;
  const double floor_z = line.environment().floor_at(end_b.x(), end_b.y()).z;
  return std::abs(end_b.z() - floor_z) <= std::max(1e-3, 1e-5 * std::abs(floor_z));
}

std::vector<Seed> static_seeds(const line::TensionLine& line, const Eigen::Vector3d& end_a,
                               const Eigen::Vector3d& end_b, std::vector<std::string>& notes) {
  const bool grounded = anchor_on_seabed(line, end_b);
  const env::Environment& environment = line.environment();
  const auto catenary_seed = [&](bool on_seabed, const std::string& name) -> std::optional<Seed> {
    try {
      Seed seed{name, catenary_nodes(line, catenary_problem(line, end_a, end_b, on_seabed), end_a, end_b)};
      lift_onto_seabed(line, seed.q);
      return seed;
    } catch (const Error& error) {
      notes.push_back(name + " seed unavailable: " + error.what());
      return std::nullopt;
    }
  };
  const auto draped_seed = [&](const SeabedProfile& profile, const std::string& name) -> std::optional<Seed> {
    std::string reason;
    std::optional<Eigen::VectorXd> q = draped_nodes(line, end_a, end_b, profile, reason);
    if (!q) {
      notes.push_back(name + " seed unavailable: " + reason);
      return std::nullopt;
    }
    Seed seed{name, std::move(*q)};
    lift_onto_seabed(line, seed.q);
    return seed;
  };
  // A soft seabed: the grounded run of a seed at its static penetration below the floor.
  const auto lowered = [&](const Seed& seed, const std::string& name) {
    Seed out{name, seed.q};
    const std::vector<double> penetration = static_penetration(line);
    for (int i = 1; i + 1 < line.node_count(); ++i) {
      const double floor_z = environment.floor_at(out.q[3 * i], out.q[3 * i + 1]).z;
      if (out.q[3 * i + 2] <= floor_z + 1e-9) out.q[3 * i + 2] = floor_z - penetration[i];
    }
    return out;
  };

  std::vector<Seed> seeds;
  // 1. The catenary: grounded on the seabed plane through the anchor with its slope along the
  // span (the level catenary where that plane is level, else the run draped on the plane), or
  // fully suspended.
  std::optional<Seed> first;
  const SeabedProfile plane = environment.has_bathymetry() ? plane_profile(environment, end_a, end_b) : SeabedProfile{};
  if (grounded && plane && plane(0.0).slope != 0.0)
    first = draped_seed(plane, "grounded catenary on the sloped seabed plane");
  else
    first = catenary_seed(grounded, grounded ? "grounded catenary" : "suspended catenary");
  if (first) seeds.push_back(*first);
  // 2. On a bathymetry, the grounded run draped on the actual profile, lifting off tangentially.
  std::optional<Seed> draped;
  if (grounded && environment.has_bathymetry())
    draped = draped_seed(bathymetry_profile(environment, end_a, end_b), "grounded run draped on the seabed profile");
  if (draped) seeds.push_back(*draped);
  // 3. The same grounded seeds lowered by the static penetration (a soft seabed).
  if (first && grounded) seeds.push_back(lowered(*first, "catenary lowered by the static penetration"));
  if (draped) seeds.push_back(lowered(*draped, "draped run lowered by the static penetration"));
  // 4. The H -> 0 limit for a grounded line longer than span plus rise.
  // Where the seabed keeps falling past the fairlead the excess folds down the slope; otherwise
  // it lies slack between the foot and the anchor.
  if (grounded) {
    if (auto q = folded_limit_nodes(line, end_a, end_b)) {
      Seed folded{"H -> 0 limit folded down the slope past the fairlead", std::move(*q)};
      lift_onto_seabed(line, folded.q);
      seeds.push_back(std::move(folded));
    } else if (auto slack_q = slack_limit_nodes(line, end_a, end_b)) {
      Seed slack{"H -> 0 limit", std::move(*slack_q)};
      lift_onto_seabed(line, slack.q);
      seeds.push_back(std::move(slack));
    }
  }
  // 5. The other variant: a grounded anchor may still hang suspended (a taut line). An anchor off
  // the seabed has no grounded variant (the catenary's seabed is the plane through End B).
  if (grounded)
    if (auto other = catenary_seed(false, "suspended catenary")) seeds.push_back(std::move(*other));
  // 6. A two-leg polyline of the line length.
  Seed polyline{"two-leg polyline", two_leg_nodes(line, end_a, end_b)};
  lift_onto_seabed(line, polyline.q);
  seeds.push_back(std::move(polyline));
  return seeds;
}

}  // namespace cabledyn::statics
