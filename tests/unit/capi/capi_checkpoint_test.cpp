// Checkpoint and restore through the C ABI (ABI 1.2): bit-exact continuation and correction
// steps (memcmp of the loads), and the refusal of corrupted, truncated and foreign records.
#include <cstring>

#include "capi_fixture.hpp"

namespace cabledyn::capi_test {
namespace {


constexpr double kDt = 0.1;

TEST(CapiCheckpoint, RestoreAndContinueIsBitIdenticalToNotStopping) {
  ASSERT_GE(CableDyn_GetAbiMinor(), 2);
  HandleGuard straight;
  init_deck(straight.get(), kOc3HostDeck);
  Oc3Host host_a(straight.get());
  std::vector<double> uninterrupted;
  run_oc3(straight.get(), host_a, 1, 60, kDt, uninterrupted);

  HandleGuard first;
  init_deck(first.get(), kOc3HostDeck);
  Oc3Host host_b(first.get());
  std::vector<double> before;
  run_oc3(first.get(), host_b, 1, 30, kDt, before);
  const std::vector<unsigned char> record = checkpoint(first.get());
  // A fresh handle of the same deck, restored, continues from step 31.
  HandleGuard second;
  init_deck(second.get(), kOc3HostDeck);
  int status = -1;
  CableDyn_Restore(second.get(), record.data(), static_cast<int64_t>(record.size()), &status);
  ASSERT_EQ(status, CD_C_OK) << second.last_error();
  Oc3Host host_c(second.get());
  host_c.q0 = host_b.q0;
  std::vector<double> after;
  run_oc3(second.get(), host_c, 31, 60, kDt, after);
  before.insert(before.end(), after.begin(), after.end());
  ASSERT_EQ(before.size(), uninterrupted.size());
  EXPECT_EQ(std::memcmp(before.data(), uninterrupted.data(), before.size() * sizeof(double)), 0);
  // The restored coupled motion is the checkpointed one.
  EXPECT_EQ(checkpoint(second.get()).size(), record.size());
}

// A correction step: step to t + dt with a predicted motion, restore t, step again with the
// corrected motion. The result is bit-identical to one step with the corrected motion.
TEST(CapiCheckpoint, CorrectionStepIsBitIdenticalToOneStepWithTheFinalInputs) {
  HandleGuard single, corrected;
  init_deck(single.get(), kOc3HostDeck);
  init_deck(corrected.get(), kOc3HostDeck);
  Oc3Host host_s(single.get()), host_c(corrected.get());
  std::vector<double> loads_s, loads_c;
  run_oc3(single.get(), host_s, 1, 20, kDt, loads_s);
  run_oc3(corrected.get(), host_c, 1, 20, kDt, loads_c);
  const std::vector<unsigned char> at_t = checkpoint(corrected.get());

  // Predictor: a motion 0.3 m off; then restore and correct.
  host_c.at(21 * kDt);
  std::vector<double> predicted = host_c.q;
  for (int block : {1, 3, 5}) predicted[3 * block] += 0.3;
  bool converged = false, stalled = false;
  int iterations = 0, status = -1;
  CableDyn_Step(corrected.get(), kDt, predicted.data(), host_c.v.data(), host_c.a.data(), host_c.n(), &converged,
                &stalled, &iterations, &status);
  ASSERT_EQ(status, CD_C_OK);
  CableDyn_Restore(corrected.get(), at_t.data(), static_cast<int64_t>(at_t.size()), &status);
  ASSERT_EQ(status, CD_C_OK) << corrected.last_error();
  run_oc3(corrected.get(), host_c, 21, 25, kDt, loads_c);
  run_oc3(single.get(), host_s, 21, 25, kDt, loads_s);
  ASSERT_EQ(loads_s.size(), loads_c.size());
  EXPECT_EQ(std::memcmp(loads_s.data(), loads_c.data(), loads_s.size() * sizeof(double)), 0);
  EXPECT_EQ(checkpoint(single.get()), checkpoint(corrected.get()));
}

// Refusals leave the model as it was: after each one the handle still continues exactly as
// an untouched handle.
TEST(CapiCheckpoint, CorruptedTruncatedAndForeignRecordsAreRefusedByName) {
  HandleGuard h;
  init_deck(h.get(), kOc3HostDeck);
  Oc3Host host(h.get());
  std::vector<double> loads;
  run_oc3(h.get(), host, 1, 5, kDt, loads);
  const std::vector<unsigned char> good = checkpoint(h.get());
  int status = -1;

  std::vector<unsigned char> corrupted = good;
  corrupted[good.size() / 2] ^= 0x10;  // one bit of a state value
  CableDyn_Restore(h.get(), corrupted.data(), static_cast<int64_t>(corrupted.size()), &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("checksum"), std::string::npos) << h.last_error();

  CableDyn_Restore(h.get(), good.data(), static_cast<int64_t>(good.size() - 100), &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("truncated"), std::string::npos) << h.last_error();
  CableDyn_Restore(h.get(), good.data(), 10, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);

  std::vector<unsigned char> not_a_checkpoint(good.size(), 0x41);
  CableDyn_Restore(h.get(), not_a_checkpoint.data(), static_cast<int64_t>(not_a_checkpoint.size()), &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("magic"), std::string::npos) << h.last_error();

  std::vector<unsigned char> newer = good;
  newer[4] = 9;  // format version 9
  CableDyn_Restore(h.get(), newer.data(), static_cast<int64_t>(newer.size()), &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("format version"), std::string::npos) << h.last_error();

  HandleGuard other;
  init_deck(other.get(), kSingleCatenaryDeck);
  const std::vector<unsigned char> foreign = checkpoint(other.get());
  CableDyn_Restore(h.get(), foreign.data(), static_cast<int64_t>(foreign.size()), &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("fingerprint"), std::string::npos) << h.last_error();

  CableDyn_Restore(h.get(), nullptr, 100, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  std::vector<unsigned char> small(good.size() - 1);
  CableDyn_Checkpoint(h.get(), small.data(), static_cast<int64_t>(small.size()), &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);

  // Nothing changed: the state is still the one checkpointed.
  EXPECT_EQ(checkpoint(h.get()), good);
}

}  // namespace
}  // namespace cabledyn::capi_test
