// Every entry point with a NULL, closed or foreign handle, an uninitialised handle, NULL
// arrays, wrong sizes, out-of-range indices, bad values and bad decks: each returns its status
// and a message naming the function, the argument and the value (docs/capi.md).
#include <cmath>
#include <fstream>
#include <limits>

#include "capi_fixture.hpp"

namespace cabledyn::capi_test {
namespace {

std::string thread_error() {
  char text[CD_C_MESSAGE_MAX + 1];
  CableDyn_GetLastError(nullptr, text, static_cast<int>(sizeof text));
  return text;
}

// Calls every per-handle entry point on handle with well-formed arguments for an 18-DOF model
// and returns the statuses.
std::vector<int> every_entry_point(void* handle) {
  std::vector<int> statuses;
  int s = -1;
  std::vector<double> q(18), v(18), a(18), l(18), m1(324), m2(324), m3(324), m4(324), fl(18), wz(6);
  bool converged, stalled;
  int iterations, id, nodes, subtype;
  double value;
  int64_t size;
  unsigned char byte[64] = {0};
  const char* deck = "no_such.dat";
  CableDyn_InitDeck(handle, deck, 11, &s); statuses.push_back(s);
  CableDyn_UpdateStates(handle, q.data(), v.data(), a.data(), 18, &s); statuses.push_back(s);
  CableDyn_UpdatePointFluidFields(handle, fl.data(), fl.data(), wz.data(), 6, 0.0, &s); statuses.push_back(s);
  CableDyn_Step(handle, 0.1, q.data(), v.data(), a.data(), 18, &converged, &stalled, &iterations, &s); statuses.push_back(s);
  CableDyn_CalcOutput(handle, l.data(), 18, &s); statuses.push_back(s);
  CableDyn_CalcOutputDerivatives(handle, q.data(), v.data(), a.data(), 18, 0.0, l.data(), m1.data(), m2.data(),
                                 m3.data(), m4.data(), &s); statuses.push_back(s);
  CableDyn_GetCoupledMotion(handle, q.data(), v.data(), a.data(), 18, &s); statuses.push_back(s);
  EXPECT_EQ(CableDyn_NCoupledDOF(handle, &s), 0); statuses.push_back(s);
  EXPECT_EQ(CableDyn_NPoints(handle, &s), 0); statuses.push_back(s);
  EXPECT_EQ(CableDyn_NLines(handle, &s), 0); statuses.push_back(s);
  EXPECT_EQ(CableDyn_NObjects(handle, CD_C_OBJ_LINE, &s), 0); statuses.push_back(s);
  CableDyn_GetObjectInfo(handle, CD_C_OBJ_LINE, 0, &id, &nodes, &subtype, &s); statuses.push_back(s);
  CableDyn_GetLineValues(handle, 0, CD_C_LINE_TENSION, l.data(), 41, &s); statuses.push_back(s);
  CableDyn_GetPointState(handle, 0, q.data(), v.data(), a.data(), &s); statuses.push_back(s);
  CableDyn_GetBodyState(handle, 0, q.data(), v.data(), a.data(), l.data(), &s); statuses.push_back(s);
  CableDyn_GetRodState(handle, 0, q.data(), 2, v.data(), a.data(), l.data(), &s); statuses.push_back(s);
  CableDyn_EvalChannel(handle, "FairTen1", 8, &value, &s); statuses.push_back(s);
  CableDyn_CheckpointSize(handle, &size, &s); statuses.push_back(s);
  CableDyn_Checkpoint(handle, byte, 64, &s); statuses.push_back(s);
  CableDyn_Restore(handle, byte, 64, &s); statuses.push_back(s);
  return statuses;
}

TEST(CapiBadArguments, NullClosedAndForeignHandlesAreBadHandles) {
  int foreign_object = 42;
  void* closed = nullptr;
  int s = -1;
  CableDyn_Create(&closed, &s);
  void* stale = closed;
  CableDyn_Close(&closed, &s);
  for (void* handle : {static_cast<void*>(nullptr), stale, static_cast<void*>(&foreign_object)}) {
    for (int status : every_entry_point(handle)) EXPECT_EQ(status, CD_C_BAD_HANDLE);
    EXPECT_EQ(thread_error(), "CableDyn C API: bad handle");
    EXPECT_FALSE(CableDyn_IsInitialized(handle));
  }
}

TEST(CapiBadArguments, AnUninitialisedHandleAnswersNotInitialised) {
  HandleGuard h;
  int s = -1;
  CableDyn_InitDeck(h.get(), "no_such.dat", 11, &s);
  EXPECT_EQ(s, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("no_such.dat"), std::string::npos) << h.last_error();
  const std::vector<int> statuses = every_entry_point(h.get());
  EXPECT_EQ(statuses[0], CD_C_BAD_INPUT);  // InitDeck of a missing deck
  for (std::size_t k = 1; k < statuses.size(); ++k) EXPECT_EQ(statuses[k], CD_C_NOT_INITIALIZED) << "call " << k;
  EXPECT_NE(h.last_error().find("CableDyn_Restore: the handle is not initialised"), std::string::npos) << h.last_error();
}

TEST(CapiBadArguments, BadDecksAreRefusedAndKeepThePreviousModel) {
  HandleGuard h;
  init_deck(h.get(), kOc3HostDeck);
  int s = -1;
  // The example as written has a motionFile: the host owns the motion.
  const std::string with_motion = std::string(CABLEDYN_SOURCE_DIR) + "/examples/oc3_spar_surge/oc3_spar_surge.dat";
  CableDyn_InitDeck(h.get(), with_motion.c_str(), static_cast<int>(with_motion.size()), &s);
  EXPECT_EQ(s, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("motionFile"), std::string::npos) << h.last_error();
  // A deck with a bad value names its line.
  const std::string broken = testing::TempDir() + "capi_broken_deck.dat";
  {
    std::ifstream in(kOc3HostDeck);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("384.243e6"), 9, "-1.0e6   ");
    std::ofstream(broken) << text;
  }
  CableDyn_InitDeck(h.get(), broken.c_str(), static_cast<int>(broken.size()), &s);
  EXPECT_EQ(s, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("deck line"), std::string::npos) << h.last_error();
  CableDyn_InitDeck(h.get(), nullptr, 10, &s);
  EXPECT_EQ(s, CD_C_BAD_INPUT);
  CableDyn_InitDeck(h.get(), "x", 0, &s);
  EXPECT_EQ(s, CD_C_BAD_INPUT);
  // The previous model is kept.
  EXPECT_TRUE(CableDyn_IsInitialized(h.get()));
  EXPECT_EQ(CableDyn_NCoupledDOF(h.get(), &s), 18);
  // Raw-array arguments are checked; a bad call keeps the previous model.
  const double q0[6] = {0, 0, 0, 1, 0, 0}, v0[6] = {0}, one[1] = {1.0};
  const int conn[2] = {1, 2}, fixed[6] = {1, 2, 3, 4, 5, 6}, bad_conn[2] = {1, 3};
  CableDyn_InitLine(h.get(), 2, 1, q0, v0, bad_conn, one, one, one, fixed, 6, 1, 0.8, &s);
  EXPECT_EQ(s, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("elem_conn[1]"), std::string::npos) << h.last_error();
  CableDyn_InitLine(h.get(), 2, 1, q0, v0, conn, one, one, one, fixed, 6, 1, 1.5, &s);
  EXPECT_NE(h.last_error().find("rho_inf"), std::string::npos) << h.last_error();
  const int n_nodes[1] = {2}, n_elem[1] = {1}, n_fixed[1] = {6};
  CableDyn_InitLines(h.get(), 1, n_nodes, n_elem, n_fixed, q0, v0, conn, one, one, one, fixed, nullptr, 5, 1, 0.8, &s);
  EXPECT_EQ(s, CD_C_BAD_INPUT);
  EXPECT_NE(h.last_error().find("n_coupled_map"), std::string::npos) << h.last_error();
  EXPECT_EQ(CableDyn_NLines(h.get(), &s), 3);
}

TEST(CapiBadArguments, ArraysSizesIndicesAndValuesAreCheckedBeforeAnythingChanges) {
  HandleGuard h;
  init_deck(h.get(), kOc3HostDeck);
  Oc3Host host(h.get());
  int s = -1;
  bool converged = true, stalled = true;
  int iterations = 7;
  std::vector<double> l(18), m(324);
  const auto expect = [&](int status, const char* fragment) {
    EXPECT_EQ(s, status) << fragment;
    EXPECT_NE(h.last_error().find(fragment), std::string::npos) << h.last_error();
  };
  CableDyn_Step(h.get(), 0.1, nullptr, host.v.data(), host.a.data(), 18, &converged, &stalled, &iterations, &s);
  expect(CD_C_BAD_INPUT, "CableDyn_Step: q_coupled is NULL");
  EXPECT_FALSE(converged || stalled || iterations != 0);  // cleared even when rejected
  CableDyn_Step(h.get(), 0.1, host.q.data(), host.v.data(), host.a.data(), 17, &converged, &stalled, &iterations, &s);
  expect(CD_C_BAD_INPUT, "n_coupled_dof must equal CableDyn_NCoupledDOF = 18 (value: 17)");
  CableDyn_Step(h.get(), 0.0, host.q.data(), host.v.data(), host.a.data(), 18, &converged, &stalled, &iterations, &s);
  expect(CD_C_BAD_INPUT, "dt");
  CableDyn_Step(h.get(), std::nan(""), host.q.data(), host.v.data(), host.a.data(), 18, &converged, &stalled, &iterations, &s);
  expect(CD_C_BAD_INPUT, "dt");
  std::vector<double> bad = host.q;
  bad[7] = std::numeric_limits<double>::infinity();
  CableDyn_Step(h.get(), 0.1, bad.data(), host.v.data(), host.a.data(), 18, &converged, &stalled, &iterations, &s);
  expect(CD_C_BAD_INPUT, "q_coupled[7]");
  CableDyn_UpdateStates(h.get(), bad.data(), host.v.data(), host.a.data(), 18, &s);
  expect(CD_C_BAD_INPUT, "CableDyn_UpdateStates: q_coupled[7]");
  CableDyn_CalcOutput(h.get(), nullptr, 18, &s);
  expect(CD_C_BAD_INPUT, "coupled_loads is NULL");
  CableDyn_CalcOutput(h.get(), l.data(), 3, &s);
  expect(CD_C_BAD_INPUT, "n_coupled_dof");
  CableDyn_GetCoupledMotion(h.get(), host.q.data(), nullptr, host.a.data(), 18, &s);
  expect(CD_C_BAD_INPUT, "v_coupled is NULL");
  CableDyn_CalcOutputDerivatives(h.get(), host.q.data(), host.v.data(), host.a.data(), 18, -1.0, l.data(), m.data(),
                                 m.data(), m.data(), m.data(), &s);
  expect(CD_C_BAD_INPUT, "eps_fd");
  CableDyn_CalcOutputDerivatives(h.get(), host.q.data(), host.v.data(), host.a.data(), 18, 0.0, l.data(), m.data(),
                                 nullptr, m.data(), m.data(), &s);
  expect(CD_C_BAD_INPUT, "dload_dv is NULL");
  std::vector<double> f(18), wz(6);
  CableDyn_UpdatePointFluidFields(h.get(), f.data(), f.data(), wz.data(), 5, 1025.0, &s);
  expect(CD_C_BAD_INPUT, "n_point must equal CableDyn_NPoints = 6 (value: 5)");
  CableDyn_UpdatePointFluidFields(h.get(), f.data(), f.data(), wz.data(), 6, -1.0, &s);
  expect(CD_C_BAD_INPUT, "fluid_density");
  CableDyn_UpdatePointFluidFields(h.get(), f.data(), f.data(), wz.data(), 6, 1025.0, &s);
  EXPECT_EQ(s, CD_C_OK);
  EXPECT_EQ(h.last_error(), "");  // a success clears the last error

  int id = 0;
  CableDyn_GetObjectInfo(h.get(), CD_C_OBJ_LINE, 3, &id, nullptr, nullptr, &s);
  expect(CD_C_BAD_INPUT, "index is out of range: the model has 3 objects of this kind (0-based indices) (value: 3)");
  CableDyn_GetObjectInfo(h.get(), 9, 0, &id, nullptr, nullptr, &s);
  expect(CD_C_BAD_INPUT, "kind");
  CableDyn_GetLineValues(h.get(), 0, CD_C_LINE_POSITION, l.data(), 18, &s);
  expect(CD_C_BAD_INPUT, "n_out must equal the value count of this quantity = 123 (value: 18)");
  CableDyn_GetLineValues(h.get(), 0, 42, l.data(), 18, &s);
  expect(CD_C_BAD_INPUT, "quantity");
  CableDyn_GetLineValues(h.get(), -1, CD_C_LINE_TENSION, l.data(), 41, &s);
  expect(CD_C_BAD_INPUT, "index");
  CableDyn_GetPointState(h.get(), 6, nullptr, nullptr, nullptr, &s);
  expect(CD_C_BAD_INPUT, "points");
  CableDyn_GetBodyState(h.get(), 0, nullptr, nullptr, nullptr, nullptr, &s);
  expect(CD_C_BAD_INPUT, "the model has 0 bodies");
  CableDyn_GetRodState(h.get(), 0, nullptr, 0, nullptr, nullptr, nullptr, &s);
  expect(CD_C_BAD_INPUT, "the model has 0 rods");
  double value = 1.0;
  CableDyn_EvalChannel(h.get(), "FairTen9", 8, &value, &s);
  EXPECT_EQ(s, CD_C_BAD_INPUT) << h.last_error();
  EXPECT_EQ(value, 0.0);
  CableDyn_EvalChannel(h.get(), "NoSuchChannel", 13, &value, &s);
  EXPECT_EQ(s, CD_C_BAD_INPUT) << h.last_error();
  CableDyn_EvalChannel(h.get(), nullptr, 8, &value, &s);
  expect(CD_C_BAD_INPUT, "token is NULL");
  const std::string long_token(65, 'F');
  CableDyn_EvalChannel(h.get(), long_token.c_str(), 65, &value, &s);
  expect(CD_C_BAD_INPUT, "longer than 64");
  CableDyn_CheckpointSize(h.get(), nullptr, &s);
  expect(CD_C_BAD_INPUT, "n_bytes is NULL");
  // A NULL output of GetPointState is skipped; the line values of a good call are finite.
  double pos[3];
  CableDyn_GetPointState(h.get(), 1, pos, nullptr, nullptr, &s);
  EXPECT_EQ(s, CD_C_OK);
  EXPECT_EQ(pos[0], -5.2);
  std::vector<double> tension(41);
  CableDyn_GetLineValues(h.get(), 0, CD_C_LINE_TENSION, tension.data(), 41, &s);
  EXPECT_EQ(s, CD_C_OK);
  EXPECT_GT(tension[0], tension[40]);  // a hanging chain is tensest at its fairlead
  // None of the rejected calls moved the model.
  std::vector<double> q(18), v(18), a(18);
  CableDyn_GetCoupledMotion(h.get(), q.data(), v.data(), a.data(), 18, &s);
  EXPECT_EQ(q, host.q0);
  // A long error text is cut at 1024 characters; a short buffer truncates.
  char tiny[8];
  CableDyn_CalcOutput(h.get(), nullptr, 18, &s);
  CableDyn_GetLastError(h.get(), tiny, static_cast<int>(sizeof tiny));
  EXPECT_EQ(std::string(tiny), "CableDy");
  EXPECT_LE(h.last_error().size(), static_cast<std::size_t>(CD_C_MESSAGE_MAX));
}

}  // namespace
}  // namespace cabledyn::capi_test
