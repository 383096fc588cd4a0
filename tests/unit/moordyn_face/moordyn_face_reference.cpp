// The C++ core driven as the MoorDyn face defines MoorDyn_Step, without the face: the
// independent path moordyn_host compares with. The deck through deck_to_spec; a Model with
// host-set motion; each call of dt split into equal steps no longer than the deck's dtM, the
// fairleads moved from x at velocity xd (the start-of-step state), their acceleration the
// change of xd over the call; the coupled forces as the summed end reactions at each
// Coupled/Vessel point, the fairlead tension as the magnitude of the tension of the element at
// the Vessel end. Writes t, the forces and the tensions of every call, %.17g.
// usage: moordyn_face_reference <deck> <output>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"

int main(int argc, char** argv) {
  using namespace cabledyn;
  if (argc != 3) return 2;
  constexpr double kDuration = 10.0, kDt = 0.1, kAmplitude = 2.0, kPeriod = 10.0;
  const double w = 2.0 * std::acos(-1.0) / kPeriod;
  model::Model model(model::deck_to_spec(deck::read_deck(argv[1])));
  const auto& spec = model.spec();
  std::vector<int> coupled;
  for (std::size_t k = 0; k < spec.points.size(); ++k)
    if (spec.points[k].kind == model::PointKind::kCoupled || spec.points[k].kind == model::PointKind::kVessel)
      coupled.push_back(static_cast<int>(k));
  const auto surge = [&](const Eigen::Vector3d& x0, double t, Eigen::Vector3d& x, Eigen::Vector3d& xd) {
    x = x0;
    xd.setZero();
    x.x() = x0.x() + kAmplitude * (1.0 - std::cos(w * t));
    xd.x() = kAmplitude * w * std::sin(w * t);
  };
  std::vector<Eigen::Vector3d> positions;
  for (const auto& point : spec.points) positions.push_back(point.position);
  model.host_motion().activate(positions);
  for (const int p : coupled) {
    dynamics::EndMotion motion;
    surge(spec.points[p].position, 0.0, motion.position, motion.velocity);
    model.host_motion().set_current(static_cast<std::size_t>(p), motion);
  }
  model.set_commit_unconverged(true);
  model.solve_statics();
  model.start_dynamics();

  const double dt_max = spec.clock.dt.value_or(0.01);
  std::FILE* out = std::fopen(argv[2], "w");
  if (!out) return 1;
  double t = 0.0;
  while (t < kDuration - 0.5 * kDt) {
    std::vector<Eigen::Vector3d> x(coupled.size()), xd(coupled.size()), previous(coupled.size());
    for (std::size_t b = 0; b < coupled.size(); ++b) {
      surge(spec.points[coupled[b]].position, t, x[b], xd[b]);
      previous[b] = model.host_motion().current(static_cast<std::size_t>(coupled[b])).velocity;
    }
    const int count = std::max(1, static_cast<int>(std::ceil(kDt / dt_max - 1e-9)));
    double elapsed = 0.0;
    for (int s = 1; s <= count; ++s) {
      const double tau = s == count ? kDt : kDt * s / count;
      for (std::size_t b = 0; b < coupled.size(); ++b) {
        dynamics::EndMotion motion;
        for (int c = 0; c < 3; ++c) {
          motion.position[c] = x[b][c] + xd[b][c] * tau;
          motion.velocity[c] = xd[b][c];
          motion.acceleration[c] = (xd[b][c] - previous[b][c]) / kDt;
        }
        model.host_motion().set_target(static_cast<std::size_t>(coupled[b]), motion);
      }
      model.advance(tau - elapsed);
      elapsed = tau;
    }
    t = model.time();
    std::vector<double> forces(3 * coupled.size(), 0.0);
    for (int l = 0; l < static_cast<int>(model.lines().size()); ++l) {
      const auto reaction = model.stepper(l).end_reactions(model.committed_state(l), model.time());
      for (std::size_t b = 0; b < coupled.size(); ++b) {
        const int id = spec.points[coupled[b]].id;
        for (int end = 0; end < 2; ++end)
          if ((end == 0 ? spec.lines[l].end_a_point : spec.lines[l].end_b_point) == id)
            for (int c = 0; c < 3; ++c) forces[3 * b + c] += reaction[3 * end + c];
      }
    }
    std::fprintf(out, "%.17g", t);
    for (const double f : forces) std::fprintf(out, " %.17g", f);
    for (std::size_t l = 0; l < model.lines().size(); ++l) {
      const auto& line = model.lines()[l];
      const int a_kind = static_cast<int>(spec.points[model.point_index(spec.lines[l].end_a_point)].kind);
      const bool vessel_at_a = a_kind == static_cast<int>(model::PointKind::kVessel) ||
                               a_kind == static_cast<int>(model::PointKind::kCoupled);
      std::fprintf(out, " %.17g", std::abs(vessel_at_a ? line.element_tension.front() : line.element_tension.back()));
    }
    std::fprintf(out, "\n");
  }
  std::fclose(out);
  return 0;
}
