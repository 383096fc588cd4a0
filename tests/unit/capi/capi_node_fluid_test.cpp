// Verification: host-sampled fluid at the line nodes (ABI 1.4, docs/capi.md "Host-sampled
// fluid at the nodes"). The reference is the C++ core sampling a field itself at every load
// point, iterate and time level; the ABI run gets the same field only as the host gives it,
// sampled at the published node positions and held over each step.
//  - A uniform steady current held by the host gives the same run as the core reading that
//    current itself (measured: bit-identical over 100 steps, 1.5 m of excursion): the samples
//    reach every load point, the initial accelerations and every step.
//  - A regular Airy wave sampled by the host once per step converges to the core's own wave
//    run as dt -> 0; the observed order is measured (held samples are a first-order hold:
//    4.2e-4, 1.9e-4, 6.8e-5 of the tension swing at dt 0.2, 0.1, 0.05 s, sampled at the
//    scheme's force level).
//  - The held samples are committed state: a checkpoint restored into a fresh handle continues
//    bit-identically on them.
//  - Refusals: a deck current beside host fields, enabling after a step, wrong sizes, NULL
//    and non-finite samples (the held samples stay), raw-array handles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "capi_fixture.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/env/current.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::capi_test {
namespace {

// A 120 m chain in 50 m of water from a fairlead 5 m below the surface: most of it is in the
// wave zone of an 8 s wave. `extra` adds OPTIONS rows (a current or a wave).
std::string write_deck(const std::string& name, const std::string& extra) {
  const auto path = test::scratch_dir("node_fluid") / name;
  std::ofstream out(path);
  out << "--------------------- CableDyn Input File ------------------------------------\n"
         "Chain in the wave zone: host-sampled fluid test\n"
         "--------------------- LINE TYPES ---------------------------------------\n"
         "TypeName   Diam   MassDenInAir   EA      BA/-zeta   EI    Cd_n  Cd_t  Ca_n  Ca_t\n"
         "(-)        (m)    (kg/m)         (N)     (N-s/-)    (N-m^2) (-) (-)   (-)   (-)\n"
         "chain      0.10   60.0           5.0e8   -1.0       0.0   1.2   0.4   1.0   0.5\n"
         "--------------------- POINTS -------------------------------------------\n"
         "ID    Type    X       Y     Z       Mass  Vol  CdA  Ca\n"
         "(-)   (-)     (m)     (m)   (m)     (kg)  (m^3) (m^2) (-)\n"
         "1     Fixed   100.0   0.0   -50.0   0     0    0    0\n"
         "2     Fixed   0.0     0.0   -5.0    0     0    0    0\n"
         "--------------------- LINES --------------------------------------------\n"
         "ID    NodeA   NodeB   Outputs\n"
         "(-)   (-)     (-)     (-)\n"
         "1     2       1       -\n"
         "--------------------- SECTIONS -----------------------------------------\n"
         "LineID   LineType   Length   NumSegs\n"
         "(-)      (-)        (m)      (-)\n"
         "1        chain      120.0    20\n"
         "--------------------- OPTIONS ------------------------------------------\n"
         "50.0      WtrDpth\n"
         "0.1       dtM\n"
         "20.0      TMax\n"
      << extra
      << "--------------------- OUTPUTS ------------------------------------------\n"
         "FairTen1\n"
         "--------------------- need this line -----------------------------------\n";
  return path.string();
}

std::unique_ptr<model::Model> core_model(const std::string& path) {
  deck::ParseSettings settings;
  settings.use = deck::DeckUse::kStandalone;
  auto model = std::make_unique<model::Model>(model::deck_to_spec(deck::read_deck(path, settings)));
  model->solve_statics();
  return model;
}

void init_deck(HandleGuard& h, const std::string& path) {
  int status = -1;
  CableDyn_InitDeck(h.get(), path.c_str(), static_cast<int>(path.size()), &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
}

// The host's side of one step: sample `fluid` at the published nodes at time t and hand the
// samples over.
void host_samples(HandleGuard& h, const env::FluidField& fluid, double t) {
  int status = -1;
  const int n = CableDyn_NFluidNodes(h.get(), &status);
  ASSERT_EQ(status, CD_C_OK);
  std::vector<double> r(3 * n), u(3 * n), du(3 * n), eta(n);
  CableDyn_GetFluidNodeCoordinates(h.get(), r.data(), n, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  for (int i = 0; i < n; ++i) {
    const env::FluidSample s = fluid.sample(Eigen::Vector3d(r[3 * i], r[3 * i + 1], r[3 * i + 2]), t);
    for (int c = 0; c < 3; ++c) {
      u[3 * i + c] = s.velocity[c];
      du[3 * i + c] = s.acceleration[c];
    }
    eta[i] = s.surface_z;
  }
  CableDyn_UpdateNodeFluidFields(h.get(), u.data(), du.data(), eta.data(), n, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
}

void step(HandleGuard& h, double dt) {
  int status = -1, dofs = CableDyn_NCoupledDOF(h.get(), &status);
  std::vector<double> q(dofs), v(dofs), a(dofs);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), dofs, &status);
  bool converged = false, stalled = false;
  int iterations = 0;
  CableDyn_Step(h.get(), dt, q.data(), v.data(), a.data(), dofs, &converged, &stalled, &iterations, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  ASSERT_TRUE(converged);
}

std::vector<double> abi_positions(HandleGuard& h) {
  int status = -1, id = 0, nodes = 0, subtype = 0;
  CableDyn_GetObjectInfo(h.get(), CD_C_OBJ_LINE, 0, &id, &nodes, &subtype, &status);
  std::vector<double> r(3 * nodes);
  CableDyn_GetLineValues(h.get(), 0, CD_C_LINE_POSITION, r.data(), 3 * nodes, &status);
  EXPECT_EQ(status, CD_C_OK);
  return r;
}

TEST(CapiNodeFluid, AHeldUniformCurrentIsTheCurrentTheCoreReadsItself) {
  const std::string path = write_deck("still.dat", "");
  const env::SteadyCurrent current = env::SteadyCurrent::uniform(Eigen::Vector3d(0.8, -0.5, 0.1));
  auto reference = core_model(path);
  reference->use_dynamic_fluid(std::make_shared<env::SteadyCurrent>(current));
  reference->start_dynamics();

  HandleGuard h;
  init_deck(h, path);
  int status = -1, n = 0;
  ASSERT_GE(CableDyn_GetAbiMinor(), 4);
  EXPECT_EQ(CableDyn_NFluidNodes(h.get(), &status), 0);
  CableDyn_EnableNodeFluidFields(h.get(), &n, &status);
  ASSERT_EQ(status, CD_C_OK) << h.last_error();
  EXPECT_EQ(n, 21);
  host_samples(h, current, 0.0);  // once: held over every step
  double largest = 0.0, excursion = 0.0;
  const Eigen::VectorXd start = reference->lines()[0].state->q;
  for (int k = 0; k < 100; ++k) {
    reference->advance(0.1);
    step(h, 0.1);
    const std::vector<double> r = abi_positions(h);
    const Eigen::VectorXd& q = reference->lines()[0].state->q;
    for (int i = 0; i < q.size(); ++i) largest = std::max(largest, std::abs(r[i] - q[i]));
    excursion = std::max(excursion, (q - start).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(excursion, 1.0);  // the current moves the line: the comparison is not of rest states
  EXPECT_LE(largest, 1e-12 * excursion) << "largest node difference " << largest << " m";
}

// Largest segment-tension difference between the host-sampled and the core's own wave run
// over 16 s (two periods), relative to the reference's tension swing.
double wave_run_difference(double dt, double sample_level) {
  const std::string host_path = write_deck("host.dat", "");
  const std::string wave_path = write_deck("waves.dat", "airy 3.0 8.0 0.0 waves\n");
  auto reference = core_model(wave_path);
  reference->start_dynamics();
  const env::FluidField& wave = *reference->dynamic_fluid();

  HandleGuard h;
  init_deck(h, host_path);
  int status = -1, n = 0;
  CableDyn_EnableNodeFluidFields(h.get(), &n, &status);
  EXPECT_EQ(status, CD_C_OK) << h.last_error();
  // The same still-water statics on both sides.
  const std::vector<double> r0 = abi_positions(h);
  for (int i = 0; i < reference->lines()[0].state->q.size(); ++i)
    EXPECT_EQ(r0[i], reference->lines()[0].state->q[i]);
  host_samples(h, wave, 0.0);

  const int steps = static_cast<int>(std::lround(16.0 / dt));
  double largest = 0.0, t_min = 1e300, t_max = -1e300, t = 0.0;
  for (int k = 0; k < steps; ++k) {
    host_samples(h, wave, t + sample_level * dt);
    reference->advance(dt);
    step(h, dt);
    t += dt;
    const auto& tension = reference->lines()[0].element_tension;
    std::vector<double> abi(tension.size());
    CableDyn_GetLineValues(h.get(), 0, CD_C_LINE_SEGMENT_TENSION, abi.data(), static_cast<int>(abi.size()), &status);
    EXPECT_EQ(status, CD_C_OK);
    for (std::size_t e = 0; e < tension.size(); ++e) {
      largest = std::max(largest, std::abs(abi[e] - tension[e]));
      t_min = std::min(t_min, tension[e]);
      t_max = std::max(t_max, tension[e]);
    }
  }
  return largest / (t_max - t_min);
}

TEST(CapiNodeFluid, AHostSampledWaveConvergesToTheCoresOwnWaveRun) {
  // The host samples once per step, at the scheme's force level t + (1 - alpha_f) dt
  // (rhoInf 0.4, the default: alpha_f = 0.4 / 1.4); the core samples at every iterate at that
  // level. The difference is the hold of positions and values: it must vanish with dt.
  const double level = 1.0 - 0.4 / 1.4;
  const double e1 = wave_run_difference(0.2, level);
  const double e2 = wave_run_difference(0.1, level);
  const double e3 = wave_run_difference(0.05, level);
  const double order = std::log2(e2 / e3);
  std::printf("host-sampled wave vs core wave (tension, / swing): %.3e %.3e %.3e, order %.2f / %.2f\n", e1, e2, e3,
              std::log2(e1 / e2), order);
  EXPECT_LT(e3, e2);
  EXPECT_LT(e2, e1);
  EXPECT_GT(order, 0.8);
  EXPECT_LT(e3, 1e-3);
}

TEST(CapiNodeFluid, TheHeldSamplesAreInTheCheckpoint) {
  const std::string host_path = write_deck("host.dat", "");
  auto reference = core_model(write_deck("waves.dat", "airy 3.0 8.0 0.0 waves\n"));
  const env::FluidField& wave = *reference->dynamic_fluid();
  HandleGuard a;
  init_deck(a, host_path);
  int status = -1, n = 0;
  CableDyn_EnableNodeFluidFields(a.get(), &n, &status);
  double t = 0.0;
  for (int k = 0; k < 10; ++k, t += 0.1) {
    host_samples(a, wave, t + 0.05);
    step(a, 0.1);
  }
  host_samples(a, wave, t + 0.05);  // held over the steps after the checkpoint
  const std::vector<unsigned char> record = checkpoint(a.get());
  const auto size = static_cast<int64_t>(record.size());
  for (int k = 0; k < 3; ++k) step(a, 0.1);  // no new samples: the held ones

  HandleGuard b;  // a fresh handle, its node fields enabled, still water held
  init_deck(b, host_path);
  CableDyn_EnableNodeFluidFields(b.get(), &n, &status);
  CableDyn_Restore(b.get(), record.data(), size, &status);
  ASSERT_EQ(status, CD_C_OK) << b.last_error();
  for (int k = 0; k < 3; ++k) step(b, 0.1);
  const std::vector<double> ra = abi_positions(a), rb = abi_positions(b);
  EXPECT_EQ(0, std::memcmp(ra.data(), rb.data(), ra.size() * sizeof(double)));

  HandleGuard c;  // node fields not enabled: the record does not fit
  init_deck(c, host_path);
  CableDyn_Restore(c.get(), record.data(), size, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(c.last_error().find("host fluid sampling points"), std::string::npos) << c.last_error();
}

TEST(CapiNodeFluid, RefusalsNameTheArgumentAndKeepTheHeldSamples) {
  int status = -1, n = 0;
  {  // a deck current and host samples would count the current twice
    HandleGuard h;
    init_deck(h, write_deck("current.dat", "uniform 0.5 0.0 0.0 current\n"));
    CableDyn_EnableNodeFluidFields(h.get(), &n, &status);
    EXPECT_EQ(status, CD_C_BAD_INPUT);
    EXPECT_EQ(n, 0);
    EXPECT_NE(h.last_error().find("deck current"), std::string::npos) << h.last_error();
  }
  HandleGuard h;
  init_deck(h, write_deck("still.dat", ""));
  std::vector<double> r(63);
  CableDyn_GetFluidNodeCoordinates(h.get(), r.data(), 21, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("CableDyn_EnableNodeFluidFields first"), std::string::npos) << h.last_error();
  CableDyn_EnableNodeFluidFields(h.get(), &n, &status);
  ASSERT_EQ(status, CD_C_OK);
  std::vector<double> u(3 * n, 0.3), du(3 * n, 0.0), eta(n, 0.0);
  CableDyn_UpdateNodeFluidFields(h.get(), u.data(), du.data(), eta.data(), n - 1, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("n_nodes"), std::string::npos) << h.last_error();
  CableDyn_UpdateNodeFluidFields(h.get(), nullptr, du.data(), eta.data(), n, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  CableDyn_UpdateNodeFluidFields(h.get(), u.data(), du.data(), eta.data(), n, &status);
  ASSERT_EQ(status, CD_C_OK);
  step(h, 0.1);
  const std::vector<double> held = abi_positions(h);
  u[7] = std::nan("");
  CableDyn_UpdateNodeFluidFields(h.get(), u.data(), du.data(), eta.data(), n, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("fluid_velocity"), std::string::npos) << h.last_error();
  // The refused call changed nothing: a twin handle fed the good samples steps identically.
  HandleGuard twin;
  init_deck(twin, write_deck("still.dat", ""));
  CableDyn_EnableNodeFluidFields(twin.get(), &n, &status);
  u[7] = 0.3;
  CableDyn_UpdateNodeFluidFields(twin.get(), u.data(), du.data(), eta.data(), n, &status);
  step(twin, 0.1);
  step(twin, 0.1);
  step(h, 0.1);
  EXPECT_EQ(abi_positions(h), abi_positions(twin));
  EXPECT_NE(held, abi_positions(h));
  // Enabling is for t = 0 only; a second call on an enabled handle just answers the count.
  int again = 0;
  CableDyn_EnableNodeFluidFields(h.get(), &again, &status);
  EXPECT_EQ(status, CD_C_OK);
  EXPECT_EQ(again, n);
  HandleGuard late;
  init_deck(late, write_deck("still.dat", ""));
  step(late, 0.1);
  CableDyn_EnableNodeFluidFields(late.get(), &n, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(late.last_error().find("before the first CableDyn_Step"), std::string::npos) << late.last_error();
}

}  // namespace
}  // namespace cabledyn::capi_test
