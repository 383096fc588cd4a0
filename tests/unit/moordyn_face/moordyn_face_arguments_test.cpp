// MoorDyn face: every entry point with a NULL or closed system, NULL or foreign object
// handles, NULL arrays and out-of-range indices returns its MoorDyn code (never a crash); the
// features CableDyn does not build answer MOORDYN_NON_IMPLEMENTED; a bad deck gives NULL.
#include <cstdio>
#include <fstream>

#include "moordyn_face_fixture.hpp"

namespace cabledyn::moordyn_test {
namespace {

constexpr int kInvalid = MOORDYN_INVALID_VALUE;

TEST(MoorDynFaceArguments, NullSystemIsInvalidValueEverywhere) {
  const MoorDyn none = nullptr;
  unsigned n = 0;
  double value = 0.0, v3[3] = {0, 0, 0}, t = 0.0, dt = 0.1;
  size_t size = 0;
  uint64_t word = 0;
  int lines = 1;
  float h[1], v[1], ah[1], av[1];
  char name[64];
  EXPECT_EQ(MoorDyn_NCoupledDOF(none, &n), kInvalid);
  EXPECT_EQ(MoorDyn_SetVerbosity(none, 0), kInvalid);
  EXPECT_EQ(MoorDyn_SetLogFile(none, "x"), kInvalid);
  EXPECT_EQ(MoorDyn_SetLogLevel(none, 0), kInvalid);
  EXPECT_EQ(MoorDyn_Log(none, 0, "x"), kInvalid);
  EXPECT_EQ(MoorDyn_Init(none, v3, v3), kInvalid);
  EXPECT_EQ(MoorDyn_Init_NoIC(none, v3, v3), kInvalid);
  EXPECT_EQ(MoorDyn_Step(none, v3, v3, v3, &t, &dt), kInvalid);
  EXPECT_EQ(MoorDyn_Close(none), kInvalid);
  EXPECT_EQ(MoorDyn_GetWaves(none), nullptr);
  EXPECT_EQ(MoorDyn_GetSeafloor(none), nullptr);
  EXPECT_EQ(MoorDyn_ExternalWaveKinInit(none, &n), kInvalid);
  EXPECT_EQ(MoorDyn_ExternalWaveKinGetN(none, &n), kInvalid);
  EXPECT_EQ(MoorDyn_ExternalWaveKinGetCoordinates(none, v3), kInvalid);
  EXPECT_EQ(MoorDyn_ExternalWaveKinSet(none, v3, v3, 0.0), kInvalid);
  EXPECT_EQ(MoorDyn_GetNumberBodies(none, &n), kInvalid);
  EXPECT_EQ(MoorDyn_GetBody(none, 1), nullptr);
  EXPECT_EQ(MoorDyn_GetNumberRods(none, &n), kInvalid);
  EXPECT_EQ(MoorDyn_GetRod(none, 1), nullptr);
  EXPECT_EQ(MoorDyn_GetNumberPoints(none, &n), kInvalid);
  EXPECT_EQ(MoorDyn_GetPoint(none, 1), nullptr);
  EXPECT_EQ(MoorDyn_GetNumberLines(none, &n), kInvalid);
  EXPECT_EQ(MoorDyn_GetLine(none, 1), nullptr);
  EXPECT_EQ(MoorDyn_GetFASTtens(none, &lines, h, v, ah, av), kInvalid);
  EXPECT_EQ(MoorDyn_BreakLine(none, nullptr, nullptr), kInvalid);
  EXPECT_EQ(MoorDyn_GetDt(none, &value), kInvalid);
  EXPECT_EQ(MoorDyn_SetDt(none, 0.1), kInvalid);
  EXPECT_EQ(MoorDyn_GetCFL(none, &value), kInvalid);
  EXPECT_EQ(MoorDyn_SetCFL(none, 0.1), kInvalid);
  EXPECT_EQ(MoorDyn_GetTimeScheme(none, name, &size), kInvalid);
  EXPECT_EQ(MoorDyn_SetTimeScheme(none, "x"), kInvalid);
  EXPECT_EQ(MoorDyn_SaveState(none, "x"), kInvalid);
  EXPECT_EQ(MoorDyn_LoadState(none, "x"), kInvalid);
  EXPECT_EQ(MoorDyn_Serialize(none, &size, &word), kInvalid);
  EXPECT_EQ(MoorDyn_Deserialize(none, &word), kInvalid);
  EXPECT_EQ(MoorDyn_Save(none, "x"), kInvalid);
  EXPECT_EQ(MoorDyn_Load(none, "x"), kInvalid);
  EXPECT_EQ(MoorDyn_SaveVTK(none, "x"), kInvalid);
  EXPECT_EQ(MoorDyn_GetWavesKin(nullptr, 0, 0, 0, v3, v3, &value, &value, nullptr), kInvalid);
  EXPECT_EQ(MoorDyn_GetDepthAt(nullptr, 0, 0, &value), kInvalid);
  EXPECT_EQ(MoorDyn_GetAverageDepth(nullptr, &value), kInvalid);
  EXPECT_EQ(MoorDyn_GetMinDepth(nullptr, &value), kInvalid);
}

TEST(MoorDynFaceArguments, NullObjectHandlesAreInvalidValueEverywhere) {
  unsigned n = 0;
  int i = 0;
  double d = 0.0, v3[3], v6[6], m3[3][3], m6[6][6];
  MoorDynLine line = nullptr;
  EXPECT_EQ(MoorDyn_GetLineID(nullptr, &i), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineN(nullptr, &n), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNumberNodes(nullptr, &n), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineUnstretchedLength(nullptr, &d), kInvalid);
  EXPECT_EQ(MoorDyn_SetLineUnstretchedLength(nullptr, 1.0), kInvalid);
  EXPECT_EQ(MoorDyn_SetLineUnstretchedLengthVel(nullptr, 1.0), kInvalid);
  EXPECT_EQ(MoorDyn_IsLineConstantEA(nullptr, &i), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineConstantEA(nullptr, &d), kInvalid);
  EXPECT_EQ(MoorDyn_SetLineConstantEA(nullptr, 1.0), kInvalid);
  EXPECT_EQ(MoorDyn_IsLinePressBend(nullptr, &i), kInvalid);
  EXPECT_EQ(MoorDyn_SetLinePressBend(nullptr, 0), kInvalid);
  EXPECT_EQ(MoorDyn_SetLinePressInt(nullptr, &d), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodePos(nullptr, 0, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodeVel(nullptr, 0, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodeForce(nullptr, 0, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodeTen(nullptr, 0, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodeBendStiff(nullptr, 0, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodeWeight(nullptr, 0, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodeDrag(nullptr, 0, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodeFroudeKrilov(nullptr, 0, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodeSeabedForce(nullptr, 0, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodeCurv(nullptr, 0, &d), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodeM(nullptr, 0, m3), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineFairTen(nullptr, &d), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineMaxTen(nullptr, &d), kInvalid);
  EXPECT_EQ(MoorDyn_SaveLineVTK(nullptr, "x"), kInvalid);
  EXPECT_EQ(MoorDyn_GetPointID(nullptr, &i), kInvalid);
  EXPECT_EQ(MoorDyn_GetPointType(nullptr, &i), kInvalid);
  EXPECT_EQ(MoorDyn_GetPointPos(nullptr, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetPointVel(nullptr, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetPointForce(nullptr, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetPointM(nullptr, m3), kInvalid);
  EXPECT_EQ(MoorDyn_GetPointNAttached(nullptr, &n), kInvalid);
  EXPECT_EQ(MoorDyn_GetPointAttached(nullptr, 0, &line, &i), kInvalid);
  EXPECT_EQ(MoorDyn_SavePointVTK(nullptr, "x"), kInvalid);
  EXPECT_EQ(MoorDyn_GetRodID(nullptr, &i), kInvalid);
  EXPECT_EQ(MoorDyn_GetRodType(nullptr, &i), kInvalid);
  EXPECT_EQ(MoorDyn_GetRodForce(nullptr, v6), kInvalid);
  EXPECT_EQ(MoorDyn_GetRodM(nullptr, m6), kInvalid);
  EXPECT_EQ(MoorDyn_GetRodN(nullptr, &n), kInvalid);
  EXPECT_EQ(MoorDyn_GetRodNumberNodes(nullptr, &n), kInvalid);
  EXPECT_EQ(MoorDyn_GetRodNodePos(nullptr, 0, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetRodNodeVel(nullptr, 0, v3), kInvalid);
  EXPECT_EQ(MoorDyn_SaveRodVTK(nullptr, "x"), kInvalid);
  EXPECT_EQ(MoorDyn_GetBodyID(nullptr, &i), kInvalid);
  EXPECT_EQ(MoorDyn_GetBodyType(nullptr, &i), kInvalid);
  EXPECT_EQ(MoorDyn_GetBodyState(nullptr, v6, v6), kInvalid);
  EXPECT_EQ(MoorDyn_GetBodyPos(nullptr, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetBodyAngle(nullptr, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetBodyVel(nullptr, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetBodyAngVel(nullptr, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetBodyForce(nullptr, v6), kInvalid);
  EXPECT_EQ(MoorDyn_GetBodyM(nullptr, m6), kInvalid);
  EXPECT_EQ(MoorDyn_SaveBodyVTK(nullptr, "x"), kInvalid);
}

TEST(MoorDynFaceArguments, ClosedSystemAndItsObjectsAreRefused) {
  MoorDyn system = MoorDyn_Create(kLinesDeck.c_str());
  ASSERT_NE(system, nullptr);
  MoorDyn_SetVerbosity(system, MOORDYN_NO_OUTPUT);
  MoorDynLine line = MoorDyn_GetLine(system, 1);
  MoorDynPoint point = MoorDyn_GetPoint(system, 1);
  ASSERT_NE(line, nullptr);
  ASSERT_NE(point, nullptr);
  ASSERT_EQ(MoorDyn_Close(system), MOORDYN_SUCCESS);
  unsigned n = 0;
  double pos[3];
  EXPECT_EQ(MoorDyn_NCoupledDOF(system, &n), kInvalid);
  EXPECT_EQ(MoorDyn_Close(system), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineN(line, &n), kInvalid);
  EXPECT_EQ(MoorDyn_GetPointPos(point, pos), kInvalid);
  // A point handle is not a line handle.
  SystemGuard other(kLinesDeck);
  EXPECT_EQ(MoorDyn_GetLineN(reinterpret_cast<MoorDynLine>(MoorDyn_GetPoint(other.get(), 1)), &n), kInvalid);
}

TEST(MoorDynFaceArguments, BadDecksGiveNoSystem) {
  EXPECT_EQ(MoorDyn_Create((kDecks + "/no_such_deck.txt").c_str()), nullptr);
  const std::string bad = testing::TempDir() + "moordyn_face_bad_deck.txt";
  {  // MoorDyn's OC3 deck with a line's EA that is not a number
    std::ifstream in(kLinesDeck);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("384.243E6"), 9, "EA_oops");
    std::ofstream(bad) << text;
  }
  EXPECT_EQ(MoorDyn_Create(bad.c_str()), nullptr);
  std::remove(bad.c_str());
  // A deck with rods and a free body: refused by name, not crashed on.
  EXPECT_EQ(MoorDyn_Create((kDecks + "/BodiesAndRods.dat").c_str()), nullptr);
}

TEST(MoorDynFaceArguments, NullArraysBadIndicesAndUninitialisedCallsAreRefused) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  unsigned n = 0;
  double t = 0.0, dt = 0.1, v3[3];
  std::vector<double> x(9, 0.0), f(9);
  // Before Init: no state to step, save or serialize.
  EXPECT_EQ(MoorDyn_Step(system.get(), x.data(), x.data(), f.data(), &t, &dt), kInvalid);
  size_t size = 0;
  EXPECT_EQ(MoorDyn_Serialize(system.get(), &size, nullptr), kInvalid);
  EXPECT_EQ(MoorDyn_NCoupledDOF(system.get(), nullptr), kInvalid);
  EXPECT_EQ(MoorDyn_Init(system.get(), nullptr, nullptr), kInvalid);  // 9 coupled DOFs need x
  const std::vector<double> x0 = init_lines(system.get());
  EXPECT_EQ(MoorDyn_Step(system.get(), nullptr, x.data(), f.data(), &t, &dt), kInvalid);
  EXPECT_EQ(MoorDyn_Step(system.get(), x0.data(), x0.data(), nullptr, &t, &dt), kInvalid);
  EXPECT_EQ(MoorDyn_Step(system.get(), x0.data(), x0.data(), f.data(), nullptr, &dt), kInvalid);
  std::vector<double> nan = x0;
  nan[4] = std::nan("");
  EXPECT_EQ(MoorDyn_Step(system.get(), nan.data(), x.data(), f.data(), &t, &dt), kInvalid);
  EXPECT_EQ(t, 0.0);  // nothing stepped
  EXPECT_EQ(MoorDyn_GetLine(system.get(), 0), nullptr);  // 1-based
  EXPECT_EQ(MoorDyn_GetLine(system.get(), 4), nullptr);
  EXPECT_EQ(MoorDyn_GetPoint(system.get(), 7), nullptr);
  EXPECT_EQ(MoorDyn_GetBody(system.get(), 1), nullptr);
  EXPECT_EQ(MoorDyn_GetRod(system.get(), 1), nullptr);
  MoorDynLine line = MoorDyn_GetLine(system.get(), 1);
  EXPECT_EQ(MoorDyn_GetLineNodePos(line, 21, v3), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodePos(line, 0, nullptr), kInvalid);
  EXPECT_EQ(MoorDyn_GetLineNodeTen(line, 99, v3), kInvalid);
  MoorDynLine attached = nullptr;
  int end = 0;
  EXPECT_EQ(MoorDyn_GetPointAttached(MoorDyn_GetPoint(system.get(), 1), 1, &attached, &end), kInvalid);
  int lines = 4;
  float h[4], v[4], ah[4], av[4];
  EXPECT_EQ(MoorDyn_GetFASTtens(system.get(), &lines, h, v, ah, av), kInvalid);
  lines = 3;
  EXPECT_EQ(MoorDyn_GetFASTtens(system.get(), &lines, nullptr, v, ah, av), kInvalid);
  EXPECT_EQ(MoorDyn_GetFASTtens(system.get(), &lines, h, v, ah, av), MOORDYN_SUCCESS);
  EXPECT_GT(h[0], 0.0f);
  EXPECT_GT(v[0], 0.0f);  // the line pulls its fairlead down
  EXPECT_EQ(MoorDyn_SetDt(system.get(), -1.0), kInvalid);
  EXPECT_EQ(MoorDyn_SetCFL(system.get(), 0.0), kInvalid);
  EXPECT_EQ(MoorDyn_SetTimeScheme(system.get(), "RK4"), kInvalid);
  EXPECT_EQ(MoorDyn_SetTimeScheme(system.get(), nullptr), kInvalid);
  EXPECT_EQ(MoorDyn_Deserialize(system.get(), nullptr), kInvalid);
  EXPECT_EQ(MoorDyn_ExternalWaveKinSet(system.get(), v3, v3, 0.0), kInvalid);  // not initialised
  EXPECT_EQ(MoorDyn_ExternalWaveKinGetN(system.get(), &n), MOORDYN_SUCCESS);
  EXPECT_EQ(n, 0u);
}

TEST(MoorDynFaceArguments, FeaturesNotBuiltAnswerNonImplemented) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  init_lines(system.get());
  MoorDynLine line = MoorDyn_GetLine(system.get(), 1);
  MoorDynPoint point = MoorDyn_GetPoint(system.get(), 4);
  EXPECT_EQ(MoorDyn_SaveVTK(system.get(), "x.vtm"), MOORDYN_NON_IMPLEMENTED);
  EXPECT_EQ(MoorDyn_SaveLineVTK(line, "x.vtp"), MOORDYN_NON_IMPLEMENTED);
  EXPECT_EQ(MoorDyn_SavePointVTK(point, "x.vtp"), MOORDYN_NON_IMPLEMENTED);
  // BreakLine and the setters are built (moordyn_face_line_setters_test), and so are the node
  // load breakdowns and masses (node_loads_face_check).
  EXPECT_EQ(MoorDyn_SetLinePressBend(line, 1), MOORDYN_NON_IMPLEMENTED);
  EXPECT_EQ(MoorDyn_SetLinePressBend(line, 0), MOORDYN_SUCCESS);
}

TEST(MoorDynFaceArguments, ScalarQueriesAnswerTheDeck) {
  SystemGuard system(kLinesDeck);
  ASSERT_NE(system.get(), nullptr);
  unsigned n = 0;
  ASSERT_EQ(MoorDyn_NCoupledDOF(system.get(), &n), MOORDYN_SUCCESS);
  EXPECT_EQ(n, 9u);  // three Vessel fairleads
  double dt = 0.0, depth = 0.0, ea = 0.0, length = 0.0;
  MoorDyn_GetDt(system.get(), &dt);
  EXPECT_DOUBLE_EQ(dt, 0.002);  // the deck's dtM
  char name[64];
  size_t name_len = 0;
  ASSERT_EQ(MoorDyn_GetTimeScheme(system.get(), nullptr, &name_len), MOORDYN_SUCCESS);
  ASSERT_LE(name_len, sizeof name);
  MoorDyn_GetTimeScheme(system.get(), name, nullptr);
  EXPECT_STREQ(name, "generalised-alpha");
  EXPECT_EQ(MoorDyn_SetTimeScheme(system.get(), "generalised-alpha"), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_GetDepthAt(MoorDyn_GetSeafloor(system.get()), 100.0, -50.0, &depth), MOORDYN_SUCCESS);
  EXPECT_DOUBLE_EQ(depth, 320.0);
  MoorDynLine line = MoorDyn_GetLine(system.get(), 2);
  MoorDyn_GetLineConstantEA(line, &ea);
  EXPECT_DOUBLE_EQ(ea, 384.243e6);
  MoorDyn_GetLineUnstretchedLength(line, &length);
  EXPECT_DOUBLE_EQ(length, 902.2);
  int id = 0;
  MoorDyn_GetLineID(line, &id);
  EXPECT_EQ(id, 2);
  // Still water and no current: zero fluid velocity anywhere.
  double u[3] = {1, 1, 1}, ud[3] = {1, 1, 1}, zeta = 1.0, pdyn = 1.0;
  ASSERT_EQ(MoorDyn_GetWavesKin(MoorDyn_GetWaves(system.get()), 0, 0, -10, u, ud, &zeta, &pdyn, nullptr),
            MOORDYN_SUCCESS);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(pdyn, 0.0);
  // Deep-water dispersion: k = omega^2 / g when tanh(k h) = 1 to round-off.
  EXPECT_NEAR(WaveNumber(2.0, 9.81, 5000.0), 4.0 / 9.81, 1e-12);
  EXPECT_EQ(WaveNumber(-1.0, 9.81, 100.0), 0.0);
}

}  // namespace
}  // namespace cabledyn::moordyn_test
