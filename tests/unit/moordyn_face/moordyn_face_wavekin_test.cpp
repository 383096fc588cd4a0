// MoorDyn face: external wave kinematics (issue 5's host-sampled fields). The host samples the
// fluid at the published line nodes and the lines' dynamics read those samples: a host that
// supplies the deck's own uniform current at every node reproduces the run that reads the deck
// current (to round-off), and a host that supplies still water instead does not.
#include <cstdio>
#include <fstream>

#include "moordyn_face_fixture.hpp"

namespace cabledyn::moordyn_test {
namespace {

constexpr double kCurrent = 0.5;  // m/s along +x

// MoorDyn's OC3 deck with a uniform current option (CableDyn's `current` key).
std::string lines_deck_with_current() {
  std::ifstream in(kLinesDeck);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.insert(text.find("1       disableOutTime"), "uniform 0.5 0 0 current\n");
  const std::string path = testing::TempDir() + "moordyn_lines_current.txt";
  std::ofstream(path) << text;
  return path;
}

// Five calls of 0.1 s of surge; with external kinematics the host sets U = (u, 0, 0) and
// Ud = 0 at every published node before each call. Returns the forces of every call.
std::vector<double> run(const std::string& deck, bool external, double u) {
  SystemGuard system(deck);
  EXPECT_NE(system.get(), nullptr);
  if (!system.get()) return {};
  const std::vector<double> x0 = init_lines(system.get());
  unsigned n = 0;
  if (external) {
    EXPECT_EQ(MoorDyn_ExternalWaveKinInit(system.get(), &n), MOORDYN_SUCCESS);
    EXPECT_EQ(n, 63u);  // 3 lines of 21 nodes
  }
  std::vector<double> all, x, xd, f(x0.size()), r(3 * n), U(3 * n, 0.0), Ud(3 * n, 0.0);
  for (unsigned i = 0; i < n; ++i) U[3 * i] = u;
  double t = 0.0;
  for (int k = 0; k < 5; ++k) {
    if (external) {
      EXPECT_EQ(MoorDyn_ExternalWaveKinGetCoordinates(system.get(), r.data()), MOORDYN_SUCCESS);
      EXPECT_EQ(MoorDyn_ExternalWaveKinSet(system.get(), U.data(), Ud.data(), t), MOORDYN_SUCCESS);
    }
    surge(x0, t, x, xd);
    double dt = 0.1;
    EXPECT_EQ(MoorDyn_Step(system.get(), x.data(), xd.data(), f.data(), &t, &dt), MOORDYN_SUCCESS);
    all.insert(all.end(), f.begin(), f.end());
  }
  if (external) {
    // The sampling points are the nodes, lines in deck order, node 0 at AttachA (the anchor).
    double node[3];
    MoorDyn_GetLineNodePos(MoorDyn_GetLine(system.get(), 2), 0, node);
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(r[3 * 21 + c], node[c]);
    // MoorDyn_GetWavesKin reads the same samples.
    double uk[3], udk[3], zeta = 0.0, pdyn = 0.0;
    EXPECT_EQ(MoorDyn_GetWavesKin(MoorDyn_GetWaves(system.get()), node[0], node[1], node[2], uk, udk, &zeta, &pdyn,
                                  MoorDyn_GetSeafloor(system.get())),
              MOORDYN_SUCCESS);
    EXPECT_EQ(uk[0], u);
  }
  return all;
}

TEST(MoorDynFaceWaveKin, HostSampledCurrentReproducesTheDeckCurrent) {
  const std::string deck = lines_deck_with_current();
  const std::vector<double> deck_current = run(deck, false, 0.0);
  const std::vector<double> host_current = run(deck, true, kCurrent);
  const std::vector<double> host_still = run(deck, true, 0.0);
  ASSERT_EQ(deck_current.size(), host_current.size());
  ASSERT_EQ(deck_current.size(), host_still.size());
  double scale = 0.0, same = 0.0, still = 0.0;
  for (std::size_t k = 0; k < deck_current.size(); ++k) {
    scale = std::max(scale, std::abs(deck_current[k]));
    same = std::max(same, std::abs(host_current[k] - deck_current[k]));
    still = std::max(still, std::abs(host_still[k] - deck_current[k]));
  }
  EXPECT_LE(same, 1e-10 * scale);  // the same fluid through the host path
  EXPECT_GT(still, 1e-6 * scale);  // the samples are really what the lines read
  std::remove(deck.c_str());
}

TEST(MoorDynFaceWaveKin, RefusedAfterTheFirstStepAndBadSamples) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  const std::vector<double> x0 = init_lines(system.get());
  unsigned n = 0;
  ASSERT_EQ(MoorDyn_ExternalWaveKinInit(system.get(), &n), MOORDYN_SUCCESS);
  std::vector<double> U(3 * n, 0.0), Ud(3 * n, 0.0);
  U[7] = std::nan("");
  EXPECT_EQ(MoorDyn_ExternalWaveKinSet(system.get(), U.data(), Ud.data(), 0.0), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_ExternalWaveKinSet(system.get(), nullptr, Ud.data(), 0.0), MOORDYN_INVALID_VALUE);
  EXPECT_EQ(MoorDyn_ExternalWaveKinGetCoordinates(system.get(), nullptr), MOORDYN_INVALID_VALUE);
  double t = 0.0;
  run_surge(system.get(), x0, t, 0.1, 1);
  unsigned again = 0;
  EXPECT_EQ(MoorDyn_ExternalWaveKinInit(system.get(), &again), MOORDYN_INVALID_VALUE);
}

}  // namespace
}  // namespace cabledyn::moordyn_test
