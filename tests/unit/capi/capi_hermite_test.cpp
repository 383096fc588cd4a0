// The aggregate route of CableDyn_InitDeck (docs/capi.md "Coupled DOF layout"): a deck with a
// finite-EI (Hermite) cable beside an EI = 0 chain, through libcabledyn.so. The loads are
// compared with the C++ core driven the same way without the ABI (a Model with host-set
// motion, the chain's end reactions and the cable's end forces summed at the Coupled points),
// restore-and-continue with memcmp, and the route's refusals (dt other than dtM, host point
// fluid fields, load Jacobians, a deck without dtM) by name.
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_outputs.hpp"
#include "capi_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::capi_test {
namespace {

const std::string kDeck = std::string(CABLEDYN_SOURCE_DIR) + "/tests/unit/capi/decks/hermite_and_chain.dat";
constexpr double kDt = 0.05;  // the deck's dtM

// The host's motion of the two Coupled points (deck points 1 and 3, blocks 0 and 1): a surge
// of 2 m and a heave of 1 m, ramped in over the first 4 s so the start is at rest.
struct CablesHost : CoupledVectors {
  using CoupledVectors::CoupledVectors;
  void at(double t) {
    const Surge s = oc3_surge(t);  // the example's ramped sine: 5 m, 12 s
    for (int block = 0; block < 2; ++block) {
      q[3 * block] = q0[3 * block] + 0.4 * s.x;
      v[3 * block] = 0.4 * s.v;
      a[3 * block] = 0.4 * s.a;
      q[3 * block + 2] = q0[3 * block + 2] + 0.2 * s.x;
      v[3 * block + 2] = 0.2 * s.v;
      a[3 * block + 2] = 0.2 * s.a;
    }
  }
  int n() const { return static_cast<int>(q.size()); }
};

// Steps from step first to last, appending after each the loads, the channels and the cable's
// curvature and bending moment along it.
void run(void* handle, CablesHost& host, int first, int last, std::vector<double>& out) {
  int status = -1;
  const int channels = CableDyn_NOutputChannels(handle, &status);
  int id = 0, nodes = 0, subtype = -1;
  CableDyn_GetObjectInfo(handle, CD_C_OBJ_LINE, 0, &id, &nodes, &subtype, &status);
  std::vector<double> loads(host.q.size()), values(channels), along(nodes);
  for (int k = first; k <= last; ++k) {
    host.at(k * kDt);
    bool converged = false, stalled = false;
    int iterations = 0;
    CableDyn_Step(handle, kDt, host.q.data(), host.v.data(), host.a.data(), host.n(), &converged, &stalled,
                  &iterations, &status);
    ASSERT_EQ(status, CD_C_OK) << "step " << k;
    ASSERT_TRUE(converged) << "step " << k;
    CableDyn_CalcOutput(handle, loads.data(), host.n(), &status);
    ASSERT_EQ(status, CD_C_OK);
    out.insert(out.end(), loads.begin(), loads.end());
    CableDyn_CalcOutputChannels(handle, values.data(), channels, &status);
    ASSERT_EQ(status, CD_C_OK);
    out.insert(out.end(), values.begin(), values.end());
    for (int quantity : {CD_C_LINE_CURVATURE, CD_C_LINE_BEND_MOMENT}) {
      CableDyn_GetLineValues(handle, 0, quantity, along.data(), nodes, &status);
      ASSERT_EQ(status, CD_C_OK);
      out.insert(out.end(), along.begin(), along.end());
    }
  }
}


TEST(CapiHermite, InitDeckTakesTheAggregateRouteWithTheCoupledPointsOnly) {
  HandleGuard h;
  init_deck(h.get(), kDeck);
  int status = -1;
  EXPECT_EQ(CableDyn_NCoupledDOF(h.get(), &status), 6);  // points 1 and 3; Fixed 2, 4, 5 are not coupled
  EXPECT_EQ(CableDyn_NPoints(h.get(), &status), 5);
  EXPECT_EQ(CableDyn_NLines(h.get(), &status), 2);
  EXPECT_EQ(CableDyn_NObjects(h.get(), CD_C_OBJ_LINE, &status), 2);
  std::vector<double> q(6), v(6), a(6);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), 6, &status);
  ASSERT_EQ(status, CD_C_OK);
  EXPECT_EQ(q, (std::vector<double>{5.0, 0.0, -14.0, -5.0, 0.0, -14.0}));
  int id = 0, nodes = 0, subtype = -1;
  CableDyn_GetObjectInfo(h.get(), CD_C_OBJ_LINE, 0, &id, &nodes, &subtype, &status);
  ASSERT_EQ(status, CD_C_OK);
  EXPECT_EQ(id, 1);
  EXPECT_EQ(nodes, 57);
  EXPECT_EQ(subtype, 1);  // finite EI
  CableDyn_GetObjectInfo(h.get(), CD_C_OBJ_LINE, 1, &id, &nodes, &subtype, &status);
  EXPECT_EQ(id, 2);
  EXPECT_EQ(nodes, 21);
  EXPECT_EQ(subtype, 0);  // EI = 0

  // The cable's values: sized per node, the bending moment EI kappa at the interior nodes
  // (pinned ends: no connection moment), the positions ending on the held points.
  std::vector<double> curvature(57), moment(57), position(171), segment(56);
  CableDyn_GetLineValues(h.get(), 0, CD_C_LINE_CURVATURE, curvature.data(), 57, &status);
  ASSERT_EQ(status, CD_C_OK);
  CableDyn_GetLineValues(h.get(), 0, CD_C_LINE_BEND_MOMENT, moment.data(), 57, &status);
  ASSERT_EQ(status, CD_C_OK);
  for (int i = 1; i < 56; ++i) EXPECT_NEAR(moment[i], 1.99e4 * curvature[i], 1e-9 * 1.99e4 * curvature[i]) << i;
  double peak = 0.0;
  for (double k : curvature) peak = std::max(peak, k);
  EXPECT_GT(peak, 1e-3);  // a lazy wave bends
  CableDyn_GetLineValues(h.get(), 0, CD_C_LINE_POSITION, position.data(), 171, &status);
  ASSERT_EQ(status, CD_C_OK);
  EXPECT_EQ(position[0], 5.0);
  EXPECT_EQ(position[168], 125.0);
  EXPECT_EQ(position[170], -80.0);
  CableDyn_GetLineValues(h.get(), 0, CD_C_LINE_SEGMENT_TENSION, segment.data(), 56, &status);
  EXPECT_EQ(status, CD_C_OK);
  CableDyn_GetLineValues(h.get(), 0, CD_C_LINE_TENSION, segment.data(), 56, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);  // one per node: 57

  // At the static state the fairlead block's load is the cable's end force: FairTen1 is its
  // magnitude; the chain's at block 1 is FairTen2's.
  std::vector<double> loads(6);
  CableDyn_CalcOutput(h.get(), loads.data(), 6, &status);
  ASSERT_EQ(status, CD_C_OK);
  double fair1 = 0.0, fair2 = 0.0;
  const std::string t1 = "FairTen1", t2 = "FairTen2";
  CableDyn_EvalChannel(h.get(), t1.c_str(), static_cast<int>(t1.size()), &fair1, &status);
  ASSERT_EQ(status, CD_C_OK);
  CableDyn_EvalChannel(h.get(), t2.c_str(), static_cast<int>(t2.size()), &fair2, &status);
  ASSERT_EQ(status, CD_C_OK);
  EXPECT_NEAR(std::hypot(loads[0], loads[1], loads[2]), fair1, 1e-9 * fair1);
  EXPECT_NEAR(std::hypot(loads[3], loads[4], loads[5]), fair2, 1e-6 * fair2);  // the chain adds its end inertia (0 at rest)
  EXPECT_GT(loads[0], 0.0);  // the cable pulls the host toward +x (its anchor)
  EXPECT_LT(loads[3], 0.0);  // the chain toward -x
}

// The ABI's loads against the core driven as a host drives it, 100 steps of surge and heave.
TEST(CapiHermite, LoadsEqualTheCoreModelsCoupledPointLoadsUnderPrescribedMotion) {
  HandleGuard h;
  init_deck(h.get(), kDeck);
  CablesHost host(h.get());

  model::ModelSpec spec = model::deck_to_spec(deck::read_deck(kDeck));
  spec.hermite.reuse_factor_across_steps = false;  // as the ABI builds it
  model::Model core(std::move(spec));
  std::vector<Eigen::Vector3d> positions;
  for (const auto& point : core.spec().points) positions.push_back(point.position);
  core.host_motion().activate(positions);
  core.set_commit_unconverged(true);
  core.solve_statics();
  core.start_dynamics();
  const int coupled[2] = {core.point_index(1), core.point_index(3)};

  std::vector<double> loads(6);
  double worst = 0.0, scale = 0.0, inertia = 0.0;
  for (int k = 1; k <= 100; ++k) {
    host.at(k * kDt);
    bool converged = false, stalled = false;
    int iterations = 0, status = -1;
    CableDyn_Step(h.get(), kDt, host.q.data(), host.v.data(), host.a.data(), 6, &converged, &stalled, &iterations,
                  &status);
    ASSERT_EQ(status, CD_C_OK) << h.last_error();
    ASSERT_TRUE(converged);
    CableDyn_CalcOutput(h.get(), loads.data(), 6, &status);
    ASSERT_EQ(status, CD_C_OK);

    for (int b = 0; b < 2; ++b) {
      dynamics::EndMotion motion;
      for (int c = 0; c < 3; ++c) {
        motion.position[c] = host.q[3 * b + c];
        motion.velocity[c] = host.v[3 * b + c];
        motion.acceleration[c] = host.a[3 * b + c];
      }
      core.host_motion().set_target(coupled[b], motion);
    }
    core.advance(kDt);
    double expected[6] = {0, 0, 0, 0, 0, 0};
    const auto add = [&](int point, const double* force) {
      for (int b = 0; b < 2; ++b)
        if (coupled[b] == point)
          for (int c = 0; c < 3; ++c) expected[3 * b + c] += force[c];
    };
    for (int l = 0; l < static_cast<int>(core.lines().size()); ++l) {
      const auto reaction = core.stepper(l).end_reactions(core.committed_state(l), core.time());
      add(core.point_index(core.spec().lines[l].end_a_point), reaction.data());
      add(core.point_index(core.spec().lines[l].end_b_point), reaction.data() + 3);
    }
    for (std::size_t c = 0; c < core.hermite_lines().size(); ++c) {
      const auto force = core.hermite_end_reactions(static_cast<int>(c));
      add(core.point_index(core.spec().hermite_lines[c].end_a_point), force.data());
      add(core.point_index(core.spec().hermite_lines[c].end_b_point), force.data() + 3);
      // The end inertia is in: the host's load differs from the cable's end force (FairTen's)
      // by the end node's M a, which this motion makes non-zero.
      inertia = std::max(inertia, (force - core.hermite_lines()[c].end_force).head<3>().norm());
    }
    for (int i = 0; i < 6; ++i) {
      worst = std::max(worst, std::abs(loads[i] - expected[i]));
      scale = std::max(scale, std::abs(expected[i]));
    }
  }
  std::printf("aggregate route: largest load difference to the core %.3g N of %.6g N; cable end inertia up to %.3g N\n",
              worst, scale, inertia);
  EXPECT_LE(worst, 1e-12 * scale);
  EXPECT_GT(inertia, 1e-6 * scale);
  EXPECT_GT(scale, 1e3);
}

TEST(CapiHermite, RestoreAndContinueIsBitIdenticalToNotStopping) {
  HandleGuard straight;
  init_deck(straight.get(), kDeck);
  CablesHost host_a(straight.get());
  std::vector<double> uninterrupted;
  run(straight.get(), host_a, 1, 40, uninterrupted);

  HandleGuard first;
  init_deck(first.get(), kDeck);
  CablesHost host_b(first.get());
  std::vector<double> before;
  run(first.get(), host_b, 1, 20, before);
  const std::vector<unsigned char> record = checkpoint(first.get());
  // The same handle, stepped on and restored, and a fresh handle, restored, both continue
  // from step 21 as if nothing had happened.
  std::vector<double> scrap;
  run(first.get(), host_b, 21, 30, scrap);
  int status = -1;
  CableDyn_Restore(first.get(), record.data(), static_cast<int64_t>(record.size()), &status);
  ASSERT_EQ(status, CD_C_OK) << first.last_error();
  std::vector<double> same = before;
  run(first.get(), host_b, 21, 40, same);
  HandleGuard fresh;
  init_deck(fresh.get(), kDeck);
  CableDyn_Restore(fresh.get(), record.data(), static_cast<int64_t>(record.size()), &status);
  ASSERT_EQ(status, CD_C_OK) << fresh.last_error();
  CablesHost host_c(fresh.get());
  host_c.q0 = host_b.q0;
  std::vector<double> other = before;
  run(fresh.get(), host_c, 21, 40, other);
  ASSERT_EQ(same.size(), uninterrupted.size());
  ASSERT_EQ(other.size(), uninterrupted.size());
  EXPECT_EQ(std::memcmp(same.data(), uninterrupted.data(), same.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(other.data(), uninterrupted.data(), other.size() * sizeof(double)), 0);
  // Taking the checkpoint changed nothing: steps 21..30 after it are the uninterrupted ones.
  EXPECT_EQ(std::memcmp(scrap.data(), uninterrupted.data() + before.size(), scrap.size() * sizeof(double)), 0);
}

TEST(CapiHermite, StepsOnlyAtDtmAndRefusesHostFluidAndJacobiansByName) {
  HandleGuard h;
  init_deck(h.get(), kDeck);
  CablesHost host(h.get());
  host.at(kDt);
  bool converged = true, stalled = true;
  int iterations = 7, status = -1;
  CableDyn_Step(h.get(), 0.04, host.q.data(), host.v.data(), host.a.data(), 6, &converged, &stalled, &iterations,
                &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_FALSE(converged);
  EXPECT_EQ(iterations, 0);
  EXPECT_NE(h.last_error().find("CableDyn_Step: dt must equal the deck's dtM = 0.05 s"), std::string::npos)
      << h.last_error();
  EXPECT_NE(h.last_error().find("0.04"), std::string::npos) << h.last_error();
  // Nothing stepped: the committed motion is still the deck's.
  std::vector<double> q(6), v(6), a(6);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), 6, &status);
  EXPECT_EQ(q, host.q0);
  CableDyn_Step(h.get(), kDt, host.q.data(), host.v.data(), host.a.data(), 6, &converged, &stalled, &iterations,
                &status);
  EXPECT_EQ(status, CD_C_OK) << h.last_error();

  std::vector<double> u(15, 0.0), du(15, 0.0), z(5, 0.0);
  CableDyn_UpdatePointFluidFields(h.get(), u.data(), du.data(), z.data(), 5, 1025.0, &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("aggregate route"), std::string::npos) << h.last_error();
  std::vector<double> loads(6), jq(36), jv(36), ja(36), added(36);
  CableDyn_CalcOutputDerivatives(h.get(), host.q.data(), host.v.data(), host.a.data(), 6, 0.0, loads.data(),
                                 jq.data(), jv.data(), ja.data(), added.data(), &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("CableDyn_CalcOutputDerivatives"), std::string::npos) << h.last_error();
  EXPECT_NE(h.last_error().find("finite-EI"), std::string::npos) << h.last_error();
}

// The test deck with its rows containing `drop` removed and `extra` OPTIONS rows added, in a
// scratch directory of the test's own.
std::string variant_deck(const std::string& drop, const std::string& extra) {
  std::ifstream in(kDeck);
  std::stringstream text;
  std::string row;
  while (std::getline(in, row)) {
    if (!drop.empty() && row.find(drop) != std::string::npos) continue;
    text << row << '\n';
    if (row.find("rhoInf") != std::string::npos) text << extra;
  }
  const std::string path = (test::scratch_dir("variant") / "variant.dat").string();
  std::ofstream(path) << text.str();
  return path;
}

// A cable step that cannot converge (one Newton iteration to 1e-14, four substeps at most) is a
// hard failure: CD_C_SOLVE_FAIL naming the line, and the model exactly as it was at t (its
// checkpoint record byte for byte).
TEST(CapiHermite, HardFailureRollsTheModelBackToT) {
  const std::string path = variant_deck("", "dynamic_solver 1.0e-14 1.0e-300 1 0 - one iteration\n4 recovery_max_substeps - fewest\n");
  HandleGuard h;
  init_deck(h.get(), path);
  CablesHost host(h.get());
  const std::vector<unsigned char> at_t = checkpoint(h.get());
  host.at(40 * kDt);  // a large motion in one step
  bool converged = true, stalled = true;
  int iterations = 7, status = -1;
  CableDyn_Step(h.get(), kDt, host.q.data(), host.v.data(), host.a.data(), 6, &converged, &stalled, &iterations,
                &status);
  EXPECT_EQ(status, CD_C_SOLVE_FAIL);
  EXPECT_FALSE(converged);
  EXPECT_EQ(iterations, 0);
  EXPECT_NE(h.last_error().find("line 1"), std::string::npos) << h.last_error();
  const std::vector<unsigned char> after = checkpoint(h.get());
  ASSERT_EQ(after.size(), at_t.size());
  EXPECT_EQ(std::memcmp(after.data(), at_t.data(), at_t.size()), 0);
  std::vector<double> q(6), v(6), a(6);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), 6, &status);
  EXPECT_EQ(q, host.q0);
}

TEST(CapiHermite, DeckWithoutDtmIsRefusedNamingDtm) {
  const std::string path = variant_deck("dtM", "");
  std::string without_tmax;
  {
    std::ifstream in(path);
    std::string row;
    while (std::getline(in, row))
      if (row.find("TMax") == std::string::npos) without_tmax += row + '\n';
  }
  std::ofstream(path) << without_tmax;
  HandleGuard h;
  int status = -1;
  CableDyn_InitDeck(h.get(), path.c_str(), static_cast<int>(path.size()), &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("dtM"), std::string::npos) << h.last_error();
  EXPECT_NE(h.last_error().find("finite-EI"), std::string::npos) << h.last_error();
  EXPECT_FALSE(CableDyn_IsInitialized(h.get()));
}

}  // namespace
}  // namespace cabledyn::capi_test
