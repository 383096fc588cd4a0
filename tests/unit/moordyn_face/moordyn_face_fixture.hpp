// Shared pieces of the MoorDyn face's tests: MoorDyn's decks, a system that closes itself, and
// the OC3-Hywind deck's fairleads in a surge x0 + A (1 - cos(w t)) from rest (the host's
// start-of-step state).
#pragma once

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn/moordyn/MoorDyn2.h"

namespace cabledyn::moordyn_test {

inline const std::string kDecks = MOORDYN_DECKS;
inline const std::string kLinesDeck = kDecks + "/lines.txt";        // 3 lines, Fixed + Vessel points

/// MoorDyn's pendulum deck (a 1e5 kg Free point on a 100.5 m line from a Fixed pivot) with
/// two changes, written to the test's temporary folder: the line's mass per metre raised from
/// 7.85398 kg/m (neutrally buoyant, which the EI = 0 line refuses: it has no bending to hold
/// its shape) to 11.78097 kg/m, and dtM 0.05 s / TMax 10 s added (the core ABI applies the
/// standalone rule that free points need both).
inline std::string heavy_line_pendulum_deck() {
  std::ifstream in(kDecks + "/pendulum.txt");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t mass = text.find("7.85398");
  const std::size_t option = text.find("1       disableOutTime");
  if (mass == std::string::npos || option == std::string::npos) return {};
  text.insert(option, "0.05          dtM           mooring step (s)\n10.0          TMax          duration (s)\n");
  text.replace(mass, 7, "11.78097");
  const std::string path = testing::TempDir() + "pendulum_heavy_line.txt";
  std::ofstream(path) << text;
  return path;
}
inline const std::string kPendulumDeck = heavy_line_pendulum_deck();

class SystemGuard {
 public:
  explicit SystemGuard(const std::string& deck) : system_(MoorDyn_Create(deck.c_str())) {
    if (system_) MoorDyn_SetVerbosity(system_, MOORDYN_NO_OUTPUT);
  }
  ~SystemGuard() {
    if (system_) MoorDyn_Close(system_);
  }
  SystemGuard(const SystemGuard&) = delete;
  SystemGuard& operator=(const SystemGuard&) = delete;
  MoorDyn get() const { return system_; }

 private:
  MoorDyn system_;
};

/// The coupled points' deck positions, MoorDyn's coupled order.
inline std::vector<double> coupled_positions(MoorDyn system) {
  unsigned n_points = 0;
  MoorDyn_GetNumberPoints(system, &n_points);
  std::vector<double> x;
  for (unsigned i = 1; i <= n_points; ++i) {
    MoorDynPoint point = MoorDyn_GetPoint(system, i);
    int type = 0;
    MoorDyn_GetPointType(point, &type);
    if (type != -1) continue;
    double pos[3];
    MoorDyn_GetPointPos(point, pos);
    x.insert(x.end(), pos, pos + 3);
  }
  return x;
}

/// Fairlead surge from rest: x = x0 + A (1 - cos(w t)) along x, xd its rate.
inline void surge(const std::vector<double>& x0, double t, std::vector<double>& x, std::vector<double>& xd) {
  const double amplitude = 2.0, w = 2.0 * M_PI / 10.0;
  x = x0;
  xd.assign(x0.size(), 0.0);
  for (std::size_t k = 0; k < x0.size(); k += 3) {
    x[k] += amplitude * (1.0 - std::cos(w * t));
    xd[k] = amplitude * w * std::sin(w * t);
  }
}

/// Initialises the lines deck with its fairleads at their surge start; returns x0.
inline std::vector<double> init_lines(MoorDyn system) {
  const std::vector<double> x0 = coupled_positions(system);
  std::vector<double> x, xd;
  surge(x0, 0.0, x, xd);
  EXPECT_EQ(MoorDyn_Init(system, x.data(), xd.data()), MOORDYN_SUCCESS);
  return x0;
}

/// `calls` MoorDyn_Step calls of dt from *t; returns every call's forces, concatenated.
inline std::vector<double> run_surge(MoorDyn system, const std::vector<double>& x0, double& t, double dt, int calls) {
  std::vector<double> all, x, xd, f(x0.size());
  for (int k = 0; k < calls; ++k) {
    surge(x0, t, x, xd);
    double step = dt;
    EXPECT_EQ(MoorDyn_Step(system, x.data(), xd.data(), f.data(), &t, &step), MOORDYN_SUCCESS);
    all.insert(all.end(), f.begin(), f.end());
  }
  return all;
}

}  // namespace cabledyn::moordyn_test
