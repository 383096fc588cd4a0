// The C++ core driven as oc3_surge_host drives the ABI, without the ABI: writes the fairlead
// loads (points 2, 4, 6: the end reactions of lines 1-3 at End A) of each of 6000 steps of
// 0.1 s, 9 values per row, as the reference of the C host's comparison.
// usage: oc3_surge_reference <deck> <output file>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"

namespace {

struct Surge {
  double x, v, a;
};

Surge surge(double t) {  // make_motion.py
  const double amplitude = 5.0, period = 12.0, w = 2.0 * std::acos(-1.0) / period;
  double s = t / period, r = 1.0, dr = 0.0, ddr = 0.0;
  if (s < 0.0) s = 0.0;
  if (s < 1.0) {
    r = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    dr = 30.0 * s * s * (1.0 - s) * (1.0 - s) / period;
    ddr = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (period * period);
  }
  const double sn = std::sin(w * t), cs = std::cos(w * t);
  return {amplitude * r * sn, amplitude * (dr * sn + r * w * cs), amplitude * (ddr * sn + 2.0 * dr * w * cs - r * w * w * sn)};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cabledyn;
  if (argc != 3) {
    std::fprintf(stderr, "usage: oc3_surge_reference <deck> <output file>\n");
    return 2;
  }
  try {
    model::Model model(model::deck_to_spec(deck::read_deck(argv[1])));
    std::vector<Eigen::Vector3d> positions;
    for (const auto& point : model.spec().points) positions.push_back(point.position);
    model.host_motion().activate(positions);
    model.set_commit_unconverged(true);
    model.solve_statics();
    model.start_dynamics();
    std::FILE* out = std::fopen(argv[2], "w");
    if (out == nullptr) return 1;
    const double dt = 0.1;
    for (int k = 1; k <= 6000; ++k) {
      const Surge s = surge(k * dt);
      for (std::size_t p = 0; p < model.spec().points.size(); ++p) {
        const model::PointSpec& point = model.spec().points[p];
        dynamics::EndMotion motion;
        motion.position = point.position;
        if (point.kind != model::PointKind::kFixed) {
          motion.position.x() += s.x;
          motion.velocity.x() = s.v;
          motion.acceleration.x() = s.a;
        }
        model.host_motion().set_target(p, motion);
      }
      model.advance(dt);
      for (int line = 0; line < 3; ++line) {
        const auto reaction = model.stepper(line).end_reactions(model.committed_state(line), model.time());
        std::fprintf(out, "%.17g %.17g %.17g%s", reaction[0], reaction[1], reaction[2], line == 2 ? "\n" : " ");
      }
    }
    std::fclose(out);
  } catch (const Error& error) {
    std::fprintf(stderr, "oc3_surge_reference: %s\n", error.what());
    return 1;
  }
  return 0;
}
