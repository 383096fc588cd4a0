// The host's point fluid fields (CableDyn_UpdatePointFluidFields) on a Free point through the
// C ABI: a tethered buoy in a uniform host current settles where its line balances its drag
// 1/2 rho CdA |u| u and its net buoyancy (rho_w V - m) g (closed form); density 0 and a
// waterline below the buoy take the drag away; the fields are checkpointed (format 4, a
// fresh handle continues bit-identically without the host re-sending them) and a format 2
// record is still restored.
#include <cmath>
#include <cstring>

#include "cabledyn_core/model/model_checkpoint.hpp"
#include "capi_fixture.hpp"

namespace cabledyn::capi_test {
namespace {

const std::string kBuoyDeck = std::string(CABLEDYN_SOURCE_DIR) + "/tests/unit/capi/decks/tethered_buoy.dat";
const std::string kHermiteDeck = std::string(CABLEDYN_SOURCE_DIR) + "/tests/unit/capi/decks/hermite_and_chain.dat";
constexpr double kDt = 0.05;
// The deck's buoy and water.
constexpr double kMass = 200.0, kVolume = 1.0, kDragArea = 2.0, kRhoW = 1025.0, kG = 9.80665;

// Sends a uniform current u along x with the waterline at waterline_z to both points.
void send_current(void* handle, double u, double waterline_z, double density) {
  const std::vector<double> velocity{u, 0, 0, u, 0, 0}, acceleration(6, 0.0), waterline(2, waterline_z);
  int status = -1;
  CableDyn_UpdatePointFluidFields(handle, velocity.data(), acceleration.data(), waterline.data(), 2, density, &status);
  ASSERT_EQ(status, CD_C_OK);
}

// Steps with the anchor held (the one coupled block), appending the buoy's state after each.
void hold_anchor(void* handle, int steps, std::vector<double>& out) {
  int status = -1;
  std::vector<double> q(3), v(3), a(3);
  CableDyn_GetCoupledMotion(handle, q.data(), v.data(), a.data(), 3, &status);
  ASSERT_EQ(status, CD_C_OK);
  for (int k = 0; k < steps; ++k) {
    bool converged = false, stalled = false;
    int iterations = 0;
    CableDyn_Step(handle, kDt, q.data(), v.data(), a.data(), 3, &converged, &stalled, &iterations, &status);
    ASSERT_EQ(status, CD_C_OK);
    ASSERT_TRUE(converged);
    double state[9];
    CableDyn_GetPointState(handle, 0, state, state + 3, state + 6, &status);
    ASSERT_EQ(status, CD_C_OK);
    out.insert(out.end(), state, state + 9);
  }
}

struct Settled {
  Eigen::Vector3d position, velocity, line_force;
};

// 60 s in the host's current: the pendulum about the anchor is overdamped by the drag
// linearised about u (rho CdA |u| = 2000 N s/m against sqrt(k m) ~ 400), so the transient has
// died out to round-off.
Settled settle(double u, double waterline_z, double density) {
  HandleGuard h;
  init_deck(h.get(), kBuoyDeck);
  send_current(h.get(), u, waterline_z, density);
  std::vector<double> states;
  hold_anchor(h.get(), 1200, states);
  const double* last = states.data() + states.size() - 9;
  return {Eigen::Vector3d(last), Eigen::Vector3d(last + 3), Eigen::Vector3d(last + 6)};
}

TEST(CapiPointFluid, TetheredBuoySettlesWhereItsLineBalancesTheHostCurrentsDrag) {
  const double u = 1.0, rho = 1000.0;  // a host density other than the deck's rhoW
  const Settled s = settle(u, 0.0, rho);
  const double drag = 0.5 * rho * kDragArea * u * u;
  const double buoyancy = (kRhoW * kVolume - kMass) * kG;
  std::printf("buoy: line force - closed form (%.3g, %.3g, %.3g) N of drag %.6g N, buoyancy %.6g N; |v| %.3g m/s, "
              "x %.6g m\n",
              s.line_force.x() + drag, s.line_force.y(), s.line_force.z() + buoyancy, drag, buoyancy, s.velocity.norm(),
              s.position.x());
  // The buoy at rest: the line-end force on it cancels its drag and net buoyancy exactly, up to
  // the junction scheme's tolerance (1e-6 of the point's force scale) and the dying transient.
  EXPECT_LT(s.velocity.norm(), 1e-8);
  EXPECT_NEAR(s.line_force.x(), -drag, 1e-6 * buoyancy);
  EXPECT_NEAR(s.line_force.z(), -buoyancy, 1e-6 * buoyancy);
  EXPECT_NEAR(s.line_force.y(), 0.0, 1e-9 * buoyancy);
  EXPECT_GT(s.position.x(), 0.5);  // swept downstream
}

TEST(CapiPointFluid, TheBuoyIsAFreePointObject) {
  HandleGuard h;
  init_deck(h.get(), kBuoyDeck);
  int id = 0, nodes = 0, subtype = 0, status = -1;
  CableDyn_GetObjectInfo(h.get(), CD_C_OBJ_POINT, 0, &id, &nodes, &subtype, &status);
  ASSERT_EQ(status, CD_C_OK);
  EXPECT_EQ(subtype, 3);  // Free
  CableDyn_GetObjectInfo(h.get(), CD_C_OBJ_POINT, 1, &id, &nodes, &subtype, &status);
  EXPECT_EQ(subtype, 1);  // Fixed
  EXPECT_EQ(CableDyn_NCoupledDOF(h.get(), &status), 3);  // the anchor; the buoy is the model's
}

TEST(CapiPointFluid, DensityZeroOrAWaterlineBelowThePointTakesTheDragAway) {
  const double buoyancy = (kRhoW * kVolume - kMass) * kG;
  const Settled off = settle(1.0, 0.0, 0.0);
  const Settled dry = settle(1.0, -10.5, 1000.0);  // the waterline below the buoy at z = -10
  for (const Settled* s : {&off, &dry}) {
    EXPECT_NEAR(s->line_force.x(), 0.0, 1e-6 * buoyancy);
    EXPECT_NEAR(s->line_force.z(), -buoyancy, 1e-6 * buoyancy);  // the deck's buoyancy stays
    EXPECT_NEAR(s->position.x(), 0.0, 1e-6);
  }
}


TEST(CapiPointFluid, FieldsAreCheckpointedAndAFreshHandleContinuesBitIdentically) {
  HandleGuard straight;
  init_deck(straight.get(), kBuoyDeck);
  send_current(straight.get(), 0.8, 0.0, 1000.0);
  std::vector<double> uninterrupted;
  hold_anchor(straight.get(), 60, uninterrupted);

  HandleGuard first;
  init_deck(first.get(), kBuoyDeck);
  send_current(first.get(), 0.8, 0.0, 1000.0);
  std::vector<double> run;
  hold_anchor(first.get(), 30, run);
  const std::vector<unsigned char> record = checkpoint(first.get());
  HandleGuard fresh;  // its fields are off until the record brings them
  init_deck(fresh.get(), kBuoyDeck);
  int status = -1;
  CableDyn_Restore(fresh.get(), record.data(), static_cast<int64_t>(record.size()), &status);
  ASSERT_EQ(status, CD_C_OK) << fresh.last_error();
  hold_anchor(fresh.get(), 30, run);
  ASSERT_EQ(run.size(), uninterrupted.size());
  EXPECT_EQ(std::memcmp(run.data(), uninterrupted.data(), run.size() * sizeof(double)), 0);

  // Without the fields in the record the fresh handle would drift back: the check can fail.
  HandleGuard unfed;
  init_deck(unfed.get(), kBuoyDeck);
  CableDyn_Restore(unfed.get(), record.data(), static_cast<int64_t>(record.size()), &status);
  send_current(unfed.get(), 0.0, 0.0, 0.0);
  std::vector<double> drifted(run.begin(), run.begin() + 30 * 9);
  hold_anchor(unfed.get(), 30, drifted);
  EXPECT_NE(std::memcmp(drifted.data(), uninterrupted.data(), drifted.size() * sizeof(double)), 0);
}

// Format 2 is format 5 without the host-detachment and host-EA parts, the bending-cable and
// point-fluid parts and the host node-fluid part (model_checkpoint.hpp): 4 + sum over cables (4 + 8 (4 D + 12)) + 8 + 56 P bytes, then 4
// (no host node fluid), before the checksum.
std::vector<unsigned char> as_format_2(std::vector<unsigned char> record, std::size_t extension) {
  // Format 5's parts go first: the host-detachment count after the 40-byte header and the
  // host-EA values after the line records (8 per line).
  const auto u32 = [&](std::size_t at) {
    return static_cast<std::size_t>(record[at]) | static_cast<std::size_t>(record[at + 1]) << 8 |
           static_cast<std::size_t>(record[at + 2]) << 16 | static_cast<std::size_t>(record[at + 3]) << 24;
  };
  const std::size_t points = u32(32), lines = u32(36);
  record.erase(record.begin() + 40, record.begin() + 44);
  std::size_t at = 40 + 72 * points;
  for (std::size_t k = 0; k < lines; ++k) at += 16 + 8 * (3 * u32(at + 8) + u32(at + 12) + 3);
  record.erase(record.begin() + static_cast<std::ptrdiff_t>(at), record.begin() + static_cast<std::ptrdiff_t>(at + 8 * lines));
  const std::size_t body = record.size() - 8 - extension;
  record.erase(record.begin() + static_cast<std::ptrdiff_t>(body), record.end());
  record[4] = 2;
  const std::uint64_t size = body + 8;
  for (int k = 0; k < 8; ++k) record[8 + k] = static_cast<unsigned char>(size >> (8 * k));
  const std::uint64_t checksum = model::fnv1a64(std::span<const std::uint8_t>(record.data(), record.size()));
  for (int k = 0; k < 8; ++k) record.push_back(static_cast<unsigned char>(checksum >> (8 * k)));
  return record;
}

TEST(CapiPointFluid, FormatTwoRecordsAreStillRestoredWithTheFieldsOff) {
  HandleGuard first;
  init_deck(first.get(), kBuoyDeck);
  std::vector<double> scrap;
  hold_anchor(first.get(), 10, scrap);
  const std::vector<unsigned char> record = checkpoint(first.get());
  const std::vector<unsigned char> old = as_format_2(record, 4 + 8 + 56 * 2 + 4);
  HandleGuard a, b;
  init_deck(a.get(), kBuoyDeck);
  init_deck(b.get(), kBuoyDeck);
  int status = -1;
  CableDyn_Restore(a.get(), record.data(), static_cast<int64_t>(record.size()), &status);
  ASSERT_EQ(status, CD_C_OK) << a.last_error();
  send_current(b.get(), 1.0, 0.0, 1000.0);  // the format 2 record turns them off
  CableDyn_Restore(b.get(), old.data(), static_cast<int64_t>(old.size()), &status);
  ASSERT_EQ(status, CD_C_OK) << b.last_error();
  std::vector<double> from_new, from_old;
  hold_anchor(a.get(), 20, from_new);
  hold_anchor(b.get(), 20, from_old);
  EXPECT_EQ(std::memcmp(from_new.data(), from_old.data(), from_new.size() * sizeof(double)), 0);

  // A model with a bending cable cannot take a format 2 record (it has no place for one).
  HandleGuard cables;
  init_deck(cables.get(), kHermiteDeck);
  const std::vector<unsigned char> full = checkpoint(cables.get());
  const std::vector<unsigned char> stripped = as_format_2(full, 4 + (4 + 8 * (4 * 342 + 12)) + 8 + 56 * 5 + 4);
  CableDyn_Restore(cables.get(), stripped.data(), static_cast<int64_t>(stripped.size()), &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(cables.last_error().find("2 carries no bending cables"), std::string::npos) << cables.last_error();
}

}  // namespace
}  // namespace cabledyn::capi_test
