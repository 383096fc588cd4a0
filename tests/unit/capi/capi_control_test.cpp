// Active line control through the C ABI (ABI 1.3, docs/capi.md "Active line control"): a host
// that sets each step's Delta L and rate with CableDyn_SetLineControl gets the numbers of the
// standalone controlFile route of the same deck (the core, beside the library), its bad
// arguments are refused with CD_C_BAD_INPUT, and the commanded length is part of the checkpoint.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn/CableDyn_CAPI.h"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_outputs.hpp"
#include "capi_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn {
namespace {

using capi_test::HandleGuard;

constexpr double kDt = 0.1;
constexpr int kSteps = 60;

std::string deck_text(bool with_file) {
  return std::string(
             "--------------------- CableDyn Input File ---------------------\n"
             "paid-out chain (active line control)\n"
             "--------------------- LINE TYPES -------------------------------\n"
             "TypeName Diam MassDenInAir EA BA/-zeta EI Cd_n Cd_t Ca_n Ca_t\n"
             "(-) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)\n"
             "chain 0.2 200.0 1.0e9 -1.0 0.0 1.2 0.4 1.0 0.0\n"
             "--------------------- POINTS -----------------------------------\n"
             "ID Type X Y Z Mass Vol CdA Ca\n"
             "1 Fixed 300.0 0.0 -50.0 0 0 0 0\n"
             "2 Coupled 0.0 0.0 0.0 0 0 0 0\n"
             "--------------------- LINES ------------------------------------\n"
             "ID NodeA NodeB Outputs\n"
             "1 2 1 -\n"
             "--------------------- SECTIONS ---------------------------------\n"
             "LineID LineType Length NumSegs\n"
             "1 chain 320.0 32\n"
             "--------------------- CONTROL ----------------------------------\n"
             "ChannelID Line(s)\n"
             "1 1\n"
             "--------------------- OPTIONS ----------------------------------\n"
             "50.0 WtrDpth\n") +
         (with_file ? "0.1 dtM\n6.0 TMax\ncontrol.txt controlFile\n" : "") +
         "--------------------- OUTPUTS ----------------------------------\n"
         "FairTen1\n"
         "--------------------- need this line ---------------------------\n";
}

// Pay out 2 m over the 6 s (smoothstep), commanded at the step times.
double delta_length(double t) {
  const double s = std::min(t / 6.0, 1.0);
  return 2.0 * s * s * (3.0 - 2.0 * s);
}
double delta_rate(double t) {
  const double s = std::min(t / 6.0, 1.0);
  return 2.0 * 6.0 * s * (1.0 - s) / 6.0;
}

// The model's clock after k steps (it accumulates dt): the controlFile rows sit exactly on it,
// so the file route reads each row unblended, as the host sends it.
double step_time(int k) {
  double t = 0.0;
  for (int j = 0; j < k; ++j) t += kDt;
  return t;
}

struct Decks {
  std::string host, file;
};

Decks write_decks() {
  const std::filesystem::path dir = test::scratch_dir("capi_control");
  Decks decks{(dir / "host.dat").string(), (dir / "file.dat").string()};
  std::ofstream(decks.host) << deck_text(false);
  std::ofstream(decks.file) << deck_text(true);
  std::ofstream control(dir / "control.txt");
  control.precision(17);
  control << "# time channel DeltaL DeltaLdot\n";
  for (int k = 0; k <= kSteps; ++k) {
    const double t = step_time(k);
    control << t << " 1 " << delta_length(t) << " " << delta_rate(t) << "\n";
  }
  return decks;
}

void init(const HandleGuard& handle, const std::string& path) {
  int status = -1;
  CableDyn_InitDeck(handle.get(), path.c_str(), static_cast<int>(path.size()), &status);
  ASSERT_EQ(status, CD_C_OK) << handle.last_error();
}

// One host step with the commands of time t_next; returns FairTen1.
double host_step(const HandleGuard& handle, std::vector<double>& q, std::vector<double>& v, std::vector<double>& a,
                 double t_next) {
  int status = -1;
  const double dl[1] = {delta_length(t_next)}, rate[1] = {delta_rate(t_next)};
  CableDyn_SetLineControl(handle.get(), 1, dl, rate, &status);
  EXPECT_EQ(status, CD_C_OK) << handle.last_error();
  bool converged = false, stalled = false;
  int iterations = 0;
  CableDyn_Step(handle.get(), kDt, q.data(), v.data(), a.data(), static_cast<int>(q.size()), &converged, &stalled,
                &iterations, &status);
  EXPECT_EQ(status, CD_C_OK) << handle.last_error();
  EXPECT_TRUE(converged);
  double tension = 0.0;
  CableDyn_EvalChannel(handle.get(), "FairTen1", 8, &tension, &status);
  EXPECT_EQ(status, CD_C_OK) << handle.last_error();
  return tension;
}

struct Host {
  std::vector<double> q, v, a;
  explicit Host(const HandleGuard& handle) {
    int status = -1;
    const int n = CableDyn_NCoupledDOF(handle.get(), &status);
    q.assign(n, 0.0);
    v.assign(n, 0.0);
    a.assign(n, 0.0);
    CableDyn_GetCoupledMotion(handle.get(), q.data(), v.data(), a.data(), n, &status);
  }
};

TEST(CapiLineControl, HostCommandsGiveTheNumbersOfTheControlFileRoute) {
  const Decks decks = write_decks();
  // The standalone route: the controlFile through the core.
  deck::ParseSettings settings;
  settings.use = deck::DeckUse::kStandalone;
  model::Model model(model::deck_to_spec(deck::read_deck(decks.file, settings)));
  const std::vector<io::ChannelToken> tokens{{"FairTen1", 0}};
  const io::ChannelSpec fairten = io::parse_channels(tokens, model::output_catalog(model)).front();
  model.solve_statics();
  model.start_dynamics();

  HandleGuard handle;
  init(handle, decks.host);
  int status = -1, channels = -1;
  CableDyn_NControlChannels(handle.get(), &channels, &status);
  ASSERT_EQ(status, CD_C_OK);
  EXPECT_EQ(channels, 1);
  Host host(handle);
  double worst = 0.0, first = 0.0, last = 0.0;
  for (int k = 1; k <= kSteps; ++k) {
    model.advance(kDt);
    const double expected = model::channel_value(model, fairten);
    const double got = host_step(handle, host.q, host.v, host.a, step_time(k));
    worst = std::max(worst, std::abs(got - expected) / expected);
    if (k == 1) first = got;
    last = got;
  }
  std::printf("FairTen1 %.8e N -> %.8e N over the 2 m pay-out; host vs controlFile route: %.3e relative\n", first,
              last, worst);
  EXPECT_LT(last, 0.98 * first);  // paying out slackens the line
  EXPECT_EQ(worst, 0.0);  // the same commands at the same times: the same arithmetic
}

TEST(CapiLineControl, BadArgumentsAreRefusedAndChangeNothing) {
  const Decks decks = write_decks();
  HandleGuard handle;
  init(handle, decks.host);
  int status = -1;
  const double ok[1] = {0.5}, nan[1] = {std::nan("")}, cut[1] = {-10.0}, zero[2] = {0.0, 0.0};
  CableDyn_SetLineControl(handle.get(), 2, zero, zero, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(handle.last_error().find("CableDyn_NControlChannels"), std::string::npos) << handle.last_error();
  CableDyn_SetLineControl(handle.get(), 1, nullptr, ok, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  CableDyn_SetLineControl(handle.get(), 1, nan, ok, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  CableDyn_SetLineControl(handle.get(), 1, ok, nan, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  CableDyn_SetLineControl(handle.get(), 1, cut, zero, &status);  // the 10 m End-A element to 0
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  for (const char* part : {"CableDyn_SetLineControl", "line 1", "CONTROL channel 1", "-10", "non-positive"})
    EXPECT_NE(handle.last_error().find(part), std::string::npos) << part << ": " << handle.last_error();
  CableDyn_SetLineControl(nullptr, 1, ok, ok, &status);
  EXPECT_EQ(status, CD_C_BAD_HANDLE);
  HandleGuard empty;
  CableDyn_SetLineControl(empty.get(), 1, ok, ok, &status);
  EXPECT_EQ(status, CD_C_NOT_INITIALIZED);
  // Nothing was set: a step holds the initial (zero) command, as an uncontrolled step would.
  Host host(handle);
  bool converged = false, stalled = false;
  int iterations = 0;
  CableDyn_Step(handle.get(), kDt, host.q.data(), host.v.data(), host.a.data(), static_cast<int>(host.q.size()),
                &converged, &stalled, &iterations, &status);
  EXPECT_EQ(status, CD_C_OK) << handle.last_error();
  double length = 0.0;
  CableDyn_EvalChannel(handle.get(), "FairTen1", 8, &length, &status);
  EXPECT_EQ(status, CD_C_OK);
  EXPECT_GT(length, 0.0);
}

TEST(CapiLineControl, TheCommandedLengthIsPartOfTheCheckpoint) {
  const Decks decks = write_decks();
  HandleGuard handle;
  init(handle, decks.host);
  Host host(handle);
  for (int k = 1; k <= 20; ++k) host_step(handle, host.q, host.v, host.a, step_time(k));
  int status = -1;
  int64_t size = 0;
  CableDyn_CheckpointSize(handle.get(), &size, &status);
  std::vector<unsigned char> record(static_cast<std::size_t>(size));
  CableDyn_Checkpoint(handle.get(), record.data(), size, &status);
  ASSERT_EQ(status, CD_C_OK);
  std::vector<double> straight;
  for (int k = 21; k <= 40; ++k) straight.push_back(host_step(handle, host.q, host.v, host.a, step_time(k)));
  // A fresh handle of the same deck (its End-A element at the meshed length) restored.
  HandleGuard restored;
  init(restored, decks.host);
  CableDyn_Restore(restored.get(), record.data(), size, &status);
  ASSERT_EQ(status, CD_C_OK) << restored.last_error();
  Host again(restored);
  for (int k = 21; k <= 40; ++k)
    EXPECT_EQ(host_step(restored, again.q, again.v, again.a, step_time(k)), straight[static_cast<std::size_t>(k - 21)]);
}

}  // namespace
}  // namespace cabledyn
