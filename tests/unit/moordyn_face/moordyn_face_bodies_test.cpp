// The MoorDyn face's Coupled bodies on MoorDyn's example/body.txt (OC3-Hywind: one Coupled
// body at (0, 0, -70) carrying the three fairleads as Body1 points). References independent of
// the face's body code: closed-form rotations of the fairlead offsets, a second deck whose
// fairleads are plain Coupled points at the mapped positions (the face's point route), central
// differences of the mapped positions, the end-node mass of the line element in closed form.
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn/CableDyn_CAPI.h"
#include "moordyn_face_fixture.hpp"
#include "support/scratch_dir.hpp"

namespace {

using cabledyn::moordyn_test::SystemGuard;
using Pose = std::array<double, 6>;

const std::string kBodyDeck = std::string(MOORDYN_DECKS) + "/../../example/body.txt";

// body.txt's fairlead offsets in the body frame (POINTS 4, 5, 6).
constexpr double kOffsets[3][3] = {{5.2, 0.0, 0.0}, {-2.6, 4.5, 0.0}, {-2.6, -4.5, 0.0}};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// R = Rx(a) Ry(b) Rz(c), written out (MoorDyn's Euler2Quat order), applied to p.
std::array<double, 3> rotate(const Pose& pose, const double p[3]) {
  const double ca = std::cos(pose[3]), sa = std::sin(pose[3]), cb = std::cos(pose[4]), sb = std::sin(pose[4]);
  const double cc = std::cos(pose[5]), sc = std::sin(pose[5]);
  const double R[3][3] = {{cb * cc, -cb * sc, sb},
                          {sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb},
                          {-ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb}};
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) out[i] = R[i][0] * p[0] + R[i][1] * p[1] + R[i][2] * p[2];
  return out;
}

// body.txt with its fairleads as Coupled points at the body's deck pose (0, 0, -70), no BODIES.
std::string coupled_points_deck(const std::string& folder) {
  std::string text = read_text(kBodyDeck);
  const std::size_t body_row = text.find("1    Coupled      0    0  -70");
  if (body_row == std::string::npos) return {};
  text.erase(body_row, text.find('\n', body_row) + 1 - body_row);
  const char* rows[3] = {"4     Body1    5.2     0.0        0.0", "5     Body1    -2.6    4.5        0.0",
                         "6     Body1    -2.6   -4.5        0.0"};
  const char* coupled[3] = {"4     Coupled  5.2     0.0      -70.0", "5     Coupled  -2.6    4.5      -70.0",
                            "6     Coupled  -2.6   -4.5      -70.0"};
  for (int k = 0; k < 3; ++k) {
    const std::size_t at = text.find(rows[k]);
    if (at == std::string::npos) return {};
    text.replace(at, std::strlen(rows[k]), coupled[k]);
  }
  const std::string path = folder + "/body_as_coupled_points.txt";
  std::ofstream(path) << text;
  return path;
}

std::array<double, 3> point_pos(MoorDyn system, unsigned id) {
  std::array<double, 3> p{};
  EXPECT_EQ(MoorDyn_GetPointPos(MoorDyn_GetPoint(system, id), p.data()), MOORDYN_SUCCESS);
  return p;
}
std::array<double, 3> point_vel(MoorDyn system, unsigned id) {
  std::array<double, 3> v{};
  EXPECT_EQ(MoorDyn_GetPointVel(MoorDyn_GetPoint(system, id), v.data()), MOORDYN_SUCCESS);
  return v;
}

// The fairleads' x and xd (9 each) of a body pose moving at rate (v, w), w global.
void mapped_points(const Pose& pose, const Pose& rate, std::vector<double>& x, std::vector<double>& xd) {
  x.assign(9, 0.0);
  xd.assign(9, 0.0);
  for (int k = 0; k < 3; ++k) {
    const std::array<double, 3> arm = rotate(pose, kOffsets[k]);
    const double w[3] = {rate[3], rate[4], rate[5]};
    const double wxa[3] = {w[1] * arm[2] - w[2] * arm[1], w[2] * arm[0] - w[0] * arm[2], w[0] * arm[1] - w[1] * arm[0]};
    for (int c = 0; c < 3; ++c) {
      x[3 * k + c] = pose[c] + arm[c];
      xd[3 * k + c] = rate[c] + wxa[c];
    }
  }
}

double norm_of(const double* v, int n) {
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += v[k] * v[k];
  return std::sqrt(s);
}

TEST(MoorDynFaceBodies, BodyDeckHasOneCoupledBodyOfSixCoupledDofs) {
  SystemGuard system(kBodyDeck);
  ASSERT_NE(system.get(), nullptr);
  unsigned n = 0;
  ASSERT_EQ(MoorDyn_NCoupledDOF(system.get(), &n), MOORDYN_SUCCESS);
  EXPECT_EQ(n, 6u);
  ASSERT_EQ(MoorDyn_GetNumberBodies(system.get(), &n), MOORDYN_SUCCESS);
  EXPECT_EQ(n, 1u);
  EXPECT_EQ(MoorDyn_GetBody(system.get(), 0), nullptr);
  EXPECT_EQ(MoorDyn_GetBody(system.get(), 2), nullptr);
  MoorDynBody body = MoorDyn_GetBody(system.get(), 1);
  ASSERT_NE(body, nullptr);
  int id = 0, type = 0;
  EXPECT_EQ(MoorDyn_GetBodyID(body, &id), MOORDYN_SUCCESS);
  EXPECT_EQ(id, 1);
  EXPECT_EQ(MoorDyn_GetBodyType(body, &type), MOORDYN_SUCCESS);
  EXPECT_EQ(type, -1);
  // Before Init, MoorDyn answers the deck pose at rest.
  double r[6], rd[6];
  ASSERT_EQ(MoorDyn_GetBodyState(body, r, rd), MOORDYN_SUCCESS);
  const double deck[6] = {0, 0, -70, 0, 0, 0};
  for (int c = 0; c < 6; ++c) {
    EXPECT_EQ(r[c], deck[c]) << c;
    EXPECT_EQ(rd[c], 0.0) << c;
  }
  double f[6];
  EXPECT_EQ(MoorDyn_GetBodyForce(body, f), MOORDYN_INVALID_VALUE);  // loads exist after Init only
  EXPECT_EQ(MoorDyn_SaveBodyVTK(body, "unused.vtk"), MOORDYN_NON_IMPLEMENTED);
  EXPECT_EQ(MoorDyn_GetBodyID(nullptr, &id), MOORDYN_INVALID_VALUE);
  // A point handle is not a body handle.
  EXPECT_EQ(MoorDyn_GetBodyID(reinterpret_cast<MoorDynBody>(MoorDyn_GetPoint(system.get(), 4)), &id),
            MOORDYN_INVALID_VALUE);
  // The body's fairlead is a point fixed to its body (MoorDyn's type 1), the anchor type 1 too.
  int point_type = 0;
  EXPECT_EQ(MoorDyn_GetPointType(MoorDyn_GetPoint(system.get(), 4), &point_type), MOORDYN_SUCCESS);
  EXPECT_EQ(point_type, 1);
}

TEST(MoorDynFaceBodies, PureYawPlacesTheFairleadsOnTheClosedFormRotation) {
  SystemGuard system(kBodyDeck);
  ASSERT_NE(system.get(), nullptr);
  const double theta = 0.3, w = 0.02, dt = 0.5;
  const double x[6] = {1.0, -2.0, -70.0, 0.0, 0.0, theta}, xd[6] = {0.0, 0.0, 0.0, 0.0, 0.0, w};
  ASSERT_EQ(MoorDyn_Init(system.get(), x, xd), MOORDYN_SUCCESS);
  const auto check = [&](double yaw) {
    for (unsigned k = 0; k < 3; ++k) {
      const double* p = kOffsets[k];
      const double expected[3] = {1.0 + std::cos(yaw) * p[0] - std::sin(yaw) * p[1],
                                  -2.0 + std::sin(yaw) * p[0] + std::cos(yaw) * p[1], -70.0};
      const std::array<double, 3> got = point_pos(system.get(), 4 + k);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-12) << "point " << 4 + k << " axis " << c;
      // v = w e_z x (R p)
      const std::array<double, 3> v = point_vel(system.get(), 4 + k);
      EXPECT_NEAR(v[0], -w * (expected[1] + 2.0), 1e-14);
      EXPECT_NEAR(v[1], w * (expected[0] - 1.0), 1e-14);
      EXPECT_NEAR(v[2], 0.0, 1e-14);
    }
    double angles[3];
    ASSERT_EQ(MoorDyn_GetBodyAngle(MoorDyn_GetBody(system.get(), 1), angles), MOORDYN_SUCCESS);
    EXPECT_NEAR(angles[0], 0.0, 1e-15);
    EXPECT_NEAR(angles[1], 0.0, 1e-15);
    EXPECT_NEAR(angles[2], yaw, 1e-14);
  };
  check(theta);
  // One call of 0.5 s: the yaw moves linearly at its rate, MoorDyn's rule.
  double f[6], t = 0.0, step = dt;
  ASSERT_EQ(MoorDyn_Step(system.get(), x, xd, f, &t, &step), MOORDYN_SUCCESS);
  check(theta + w * dt);
}

TEST(MoorDynFaceBodies, BodyVelocityMapIsTheTimeDerivativeOfTheMappedPositions) {
  // MoorDyn integrates the angles at the rates xd[3..5] and also takes them as the global
  // angular velocity; the two agree where rx = ry = 0 (any rz), which is where this checks.
  SystemGuard system(kBodyDeck);
  ASSERT_NE(system.get(), nullptr);
  const Pose pose = {3.0, -1.5, -69.0, 0.0, 0.0, 0.7}, rate = {0.4, -0.3, 0.2, 0.05, -0.04, 0.03};
  const double h = 1e-4;
  std::array<std::array<double, 9>, 2> at{};
  for (int side = 0; side < 2; ++side) {
    double x[6];
    for (int c = 0; c < 6; ++c) x[c] = pose[c] + (side == 0 ? -h : h) * rate[c];
    ASSERT_EQ(MoorDyn_Init(system.get(), x, rate.data()), MOORDYN_SUCCESS);
    for (unsigned k = 0; k < 3; ++k) {
      const std::array<double, 3> p = point_pos(system.get(), 4 + k);
      for (int c = 0; c < 3; ++c) at[side][3 * k + c] = p[c];
    }
  }
  ASSERT_EQ(MoorDyn_Init(system.get(), pose.data(), rate.data()), MOORDYN_SUCCESS);
  for (unsigned k = 0; k < 3; ++k) {
    const std::array<double, 3> v = point_vel(system.get(), 4 + k);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(v[c], (at[1][3 * k + c] - at[0][3 * k + c]) / (2 * h), 1e-8) << "point " << 4 + k << " axis " << c;
  }
}

TEST(MoorDynFaceBodies, TranslatingBodyLoadsAreTheCoupledPointsLoadsAndTheirMoment) {
  const std::string folder = cabledyn::test::scratch_dir("bodies").string();
  const std::string points_deck = coupled_points_deck(folder);
  ASSERT_FALSE(points_deck.empty());
  SystemGuard body_system(kBodyDeck), points_system(points_deck);
  ASSERT_NE(body_system.get(), nullptr);
  ASSERT_NE(points_system.get(), nullptr);
  unsigned n = 0;
  ASSERT_EQ(MoorDyn_NCoupledDOF(points_system.get(), &n), MOORDYN_SUCCESS);
  ASSERT_EQ(n, 9u);
  for (MoorDyn s : {body_system.get(), points_system.get()}) ASSERT_EQ(MoorDyn_SetDt(s, 0.01), MOORDYN_SUCCESS);

  // A tilted, turned body surging and heaving without turning: every point moves as the body.
  Pose pose = {0.0, 0.0, -70.0, 0.05, -0.03, 0.4};
  const auto motion = [&](double t, Pose& p, Pose& r) {
    p = pose;
    r = {};
    const double w = 2.0 * M_PI / 8.0;
    p[0] += 3.0 * (1.0 - std::cos(w * t));
    r[0] = 3.0 * w * std::sin(w * t);
    p[2] += 0.5 * std::sin(w * t);
    r[2] = 0.5 * w * std::cos(w * t);
  };
  Pose p, r;
  std::vector<double> x, xd;
  motion(0.0, p, r);
  mapped_points(p, r, x, xd);
  ASSERT_EQ(MoorDyn_Init(body_system.get(), p.data(), r.data()), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Init(points_system.get(), x.data(), xd.data()), MOORDYN_SUCCESS);
  double t_body = 0.0, t_points = 0.0;
  double worst_force = 0.0, worst_moment = 0.0;
  for (int call = 0; call <= 20; ++call) {
    double fb[6], fp[9], dt = call == 0 ? 0.0 : 0.1;  // call 0: the statics' loads
    motion(t_body, p, r);
    mapped_points(p, r, x, xd);
    ASSERT_EQ(MoorDyn_Step(body_system.get(), p.data(), r.data(), fb, &t_body, &dt), MOORDYN_SUCCESS);
    ASSERT_EQ(MoorDyn_Step(points_system.get(), x.data(), xd.data(), fp, &t_points, &dt), MOORDYN_SUCCESS);
    double body_r[6], body_rd[6];
    ASSERT_EQ(MoorDyn_GetBodyState(MoorDyn_GetBody(body_system.get(), 1), body_r, body_rd), MOORDYN_SUCCESS);
    double force[3] = {0, 0, 0}, moment[3] = {0, 0, 0};
    for (unsigned k = 0; k < 3; ++k) {
      const std::array<double, 3> at = point_pos(points_system.get(), 4 + k);
      const double a[3] = {at[0] - body_r[0], at[1] - body_r[1], at[2] - body_r[2]};
      const double* fk = fp + 3 * k;
      for (int c = 0; c < 3; ++c) force[c] += fk[c];
      moment[0] += a[1] * fk[2] - a[2] * fk[1];
      moment[1] += a[2] * fk[0] - a[0] * fk[2];
      moment[2] += a[0] * fk[1] - a[1] * fk[0];
    }
    const double force_scale = norm_of(force, 3), moment_scale = norm_of(moment, 3);
    for (int c = 0; c < 3; ++c) {
      worst_force = std::max(worst_force, std::abs(fb[c] - force[c]) / force_scale);
      worst_moment = std::max(worst_moment, std::abs(fb[3 + c] - moment[c]) / force_scale / 5.2);
    }
    EXPECT_GT(moment_scale, 0.0);
    double from_getter[6];
    ASSERT_EQ(MoorDyn_GetBodyForce(MoorDyn_GetBody(body_system.get(), 1), from_getter), MOORDYN_SUCCESS);
    for (int c = 0; c < 6; ++c) EXPECT_EQ(from_getter[c], fb[c]) << c;
  }
  EXPECT_EQ(t_body, t_points);
  // The same motion through two routes: round-off only (positions r + v t + R p against
  // (r + R p) + v t).
  EXPECT_LT(worst_force, 1e-12);
  EXPECT_LT(worst_moment, 1e-12);
  std::printf("translating body vs Coupled points: worst relative force %.3g, moment %.3g\n", worst_force,
              worst_moment);
}

TEST(MoorDynFaceBodies, RotatedBodyStaticsEqualTheCoupledPointsStatics) {
  const std::string folder = cabledyn::test::scratch_dir("bodies").string();
  const std::string points_deck = coupled_points_deck(folder);
  ASSERT_FALSE(points_deck.empty());
  SystemGuard body_system(kBodyDeck), points_system(points_deck);
  ASSERT_NE(body_system.get(), nullptr);
  ASSERT_NE(points_system.get(), nullptr);
  const Pose pose = {4.0, -3.0, -68.0, 0.08, -0.06, 1.1}, rest = {};
  std::vector<double> x, xd;
  mapped_points(pose, rest, x, xd);
  ASSERT_EQ(MoorDyn_Init(body_system.get(), pose.data(), nullptr), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Init(points_system.get(), x.data(), nullptr), MOORDYN_SUCCESS);
  double fb[6], fp[9], t = 0.0, dt = 0.0;
  ASSERT_EQ(MoorDyn_Step(body_system.get(), nullptr, nullptr, fb, &t, &dt), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Step(points_system.get(), nullptr, nullptr, fp, &t, &dt), MOORDYN_SUCCESS);
  double force[3] = {0, 0, 0}, moment[3] = {0, 0, 0};
  for (unsigned k = 0; k < 3; ++k) {
    const std::array<double, 3> at = point_pos(body_system.get(), 4 + k);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(at[c], x[3 * k + c], 1e-12);
    const double a[3] = {x[3 * k] - pose[0], x[3 * k + 1] - pose[1], x[3 * k + 2] - pose[2]};
    const double* fk = fp + 3 * k;
    for (int c = 0; c < 3; ++c) force[c] += fk[c];
    moment[0] += a[1] * fk[2] - a[2] * fk[1];
    moment[1] += a[2] * fk[0] - a[0] * fk[2];
    moment[2] += a[0] * fk[1] - a[1] * fk[0];
  }
  const double scale = norm_of(force, 3);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(fb[c], force[c], 1e-12 * scale) << c;
    EXPECT_NEAR(fb[3 + c], moment[c], 1e-12 * scale * 5.2) << c;
  }
}

TEST(MoorDynFaceBodies, InitFromTheBodyStateOfARunReproducesItsFairleads) {
  SystemGuard run(kBodyDeck), again(kBodyDeck);
  ASSERT_NE(run.get(), nullptr);
  ASSERT_NE(again.get(), nullptr);
  ASSERT_EQ(MoorDyn_SetDt(run.get(), 0.05), MOORDYN_SUCCESS);
  // Angles that leave MoorDyn's canonical ranges: the state answers the wrapped ones.
  const double x[6] = {0.5, 0.2, -70.0, 0.02, 0.01, 3.1}, xd[6] = {0.1, 0.0, 0.0, 0.01, -0.02, 0.2};
  ASSERT_EQ(MoorDyn_Init(run.get(), x, xd), MOORDYN_SUCCESS);
  double f[6], t = 0.0, dt = 1.0;
  ASSERT_EQ(MoorDyn_Step(run.get(), x, xd, f, &t, &dt), MOORDYN_SUCCESS);
  double r[6], rd[6];
  ASSERT_EQ(MoorDyn_GetBodyState(MoorDyn_GetBody(run.get(), 1), r, rd), MOORDYN_SUCCESS);
  EXPECT_NEAR(r[5], 3.1 + 0.2 - 2.0 * M_PI, 1e-12);  // yaw 3.3 rad answered as 3.3 - 2 pi
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(r[c], x[c] + xd[c] * dt, 1e-14);
  for (int c = 0; c < 6; ++c) EXPECT_EQ(rd[c], xd[c]);
  ASSERT_EQ(MoorDyn_Init(again.get(), r, rd), MOORDYN_SUCCESS);
  for (unsigned k = 4; k <= 6; ++k) {
    const std::array<double, 3> a = point_pos(run.get(), k), b = point_pos(again.get(), k);
    const std::array<double, 3> va = point_vel(run.get(), k), vb = point_vel(again.get(), k);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(a[c], b[c], 1e-12) << "point " << k;
      EXPECT_NEAR(va[c], vb[c], 1e-14) << "point " << k;
    }
  }
}

TEST(MoorDynFaceBodies, SerializeAndSaveLoadRoundTripBitIdenticallyWithABody) {
  const std::string folder = cabledyn::test::scratch_dir("bodies").string();
  SystemGuard a(kBodyDeck), b(kBodyDeck);
  ASSERT_NE(a.get(), nullptr);
  ASSERT_NE(b.get(), nullptr);
  for (MoorDyn s : {a.get(), b.get()}) ASSERT_EQ(MoorDyn_SetDt(s, 0.05), MOORDYN_SUCCESS);
  const auto motion = [](double t, double* x, double* xd) {
    const double w = 2.0 * M_PI / 6.0;
    const double amp[6] = {2.0, 1.0, 0.3, 0.03, 0.02, 0.05};
    const double rest[6] = {0.0, 0.0, -70.0, 0.0, 0.0, 0.0};
    for (int c = 0; c < 6; ++c) {
      x[c] = rest[c] + amp[c] * std::sin(w * t + c);
      xd[c] = amp[c] * w * std::cos(w * t + c);
    }
  };
  double x[6], xd[6], f[6], t = 0.0, dt = 0.2;
  motion(0.0, x, xd);
  ASSERT_EQ(MoorDyn_Init(a.get(), x, xd), MOORDYN_SUCCESS);
  ASSERT_EQ(MoorDyn_Init(b.get(), x, xd), MOORDYN_SUCCESS);
  for (int k = 0; k < 3; ++k) {
    motion(t, x, xd);
    double step = dt;
    ASSERT_EQ(MoorDyn_Step(a.get(), x, xd, f, &t, &step), MOORDYN_SUCCESS);
  }
  size_t size = 0;
  ASSERT_EQ(MoorDyn_Serialize(a.get(), &size, nullptr), MOORDYN_SUCCESS);
  std::vector<uint64_t> words(size / sizeof(uint64_t));
  ASSERT_EQ(MoorDyn_Serialize(a.get(), nullptr, words.data()), MOORDYN_SUCCESS);
  const std::string file = folder + "/body_state.bin";
  ASSERT_EQ(MoorDyn_Save(a.get(), file.c_str()), MOORDYN_SUCCESS);
  const double t_saved = t;

  // The continuation of a, and of b restored from a's record, twice (Deserialize, Load).
  const auto continue_run = [&](MoorDyn s, double t0, std::vector<double>& out) {
    double tt = t0;
    for (int k = 0; k < 4; ++k) {
      motion(tt, x, xd);
      double step = dt;
      ASSERT_EQ(MoorDyn_Step(s, x, xd, f, &tt, &step), MOORDYN_SUCCESS);
      out.insert(out.end(), f, f + 6);
    }
    double r[6], rd[6];
    ASSERT_EQ(MoorDyn_GetBodyState(MoorDyn_GetBody(s, 1), r, rd), MOORDYN_SUCCESS);
    out.insert(out.end(), r, r + 6);
    out.insert(out.end(), rd, rd + 6);
    const std::array<double, 3> p = point_pos(s, 5);
    out.insert(out.end(), p.begin(), p.end());
  };
  std::vector<double> reference, deserialized, loaded;
  continue_run(a.get(), t_saved, reference);
  ASSERT_EQ(MoorDyn_Deserialize(b.get(), words.data()), MOORDYN_SUCCESS);
  continue_run(b.get(), t_saved, deserialized);
  ASSERT_EQ(MoorDyn_Load(b.get(), file.c_str()), MOORDYN_SUCCESS);
  continue_run(b.get(), t_saved, loaded);
  ASSERT_EQ(reference.size(), deserialized.size());
  for (std::size_t k = 0; k < reference.size(); ++k) {
    EXPECT_EQ(std::memcmp(&reference[k], &deserialized[k], sizeof(double)), 0) << k;
    EXPECT_EQ(std::memcmp(&reference[k], &loaded[k], sizeof(double)), 0) << k;
  }

  // A damaged bodies' block (the last word before the checksum) is refused, nothing changes.
  double before[6], rd[6], after[6];
  ASSERT_EQ(MoorDyn_GetBodyState(MoorDyn_GetBody(b.get(), 1), before, rd), MOORDYN_SUCCESS);
  std::vector<uint64_t> damaged = words;
  const std::size_t bytes = damaged[0];
  auto* raw = reinterpret_cast<unsigned char*>(damaged.data() + 1);
  raw[bytes - 9] ^= 0x01;
  MoorDyn_SetVerbosity(b.get(), MOORDYN_NO_OUTPUT);
  EXPECT_EQ(MoorDyn_Deserialize(b.get(), damaged.data()), MOORDYN_INVALID_VALUE);
  ASSERT_EQ(MoorDyn_GetBodyState(MoorDyn_GetBody(b.get(), 1), after, rd), MOORDYN_SUCCESS);
  for (int c = 0; c < 6; ++c) EXPECT_EQ(before[c], after[c]);
}

TEST(MoorDynFaceBodies, BodyMassIsTheLinesEndNodeMassAboutTheReference) {
  SystemGuard system(kBodyDeck);
  ASSERT_NE(system.get(), nullptr);
  const double x[6] = {0.0, 0.0, -70.0, 0.0, 0.0, 0.0};
  ASSERT_EQ(MoorDyn_Init(system.get(), x, nullptr), MOORDYN_SUCCESS);
  double m[6][6];
  ASSERT_EQ(MoorDyn_GetBodyM(MoorDyn_GetBody(system.get(), 1), m), MOORDYN_SUCCESS);
  // Closed form of each fairlead element's end-node block (docs/theory_ei0_line.md, the
  // consistent mass rho_A L0/3 I and added mass rho A L0/3 (Ca (I - t t^T) + CaAx t t^T)):
  // its trace is rho_A L0 + rho A L0 (2 Ca + CaAx) / 3 whatever the element's direction t.
  const double rho_a = 77.7066, length = 902.2 / 20, area = M_PI * 0.09 * 0.09 / 4, ca = 1.0, ca_ax = 0.0;
  const double trace_per_end = rho_a * length + 1025.0 * area * length * (2 * ca + ca_ax) / 3;
  EXPECT_NEAR(m[0][0] + m[1][1] + m[2][2], 3 * trace_per_end, 1e-9 * trace_per_end);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(m[i][j], m[j][i], 1e-9 * trace_per_end) << i << "," << j;
  // The structural part is isotropic, so the force-rotation block holds -rho_A L0/3 hat(sum a):
  // the fairleads' arms sum to zero (body.txt's symmetric layout) -> only added-mass terms.
  EXPECT_GT(m[3][3] + m[4][4] + m[5][5], 0.0);
}

TEST(MoorDynFaceBodies, FreeAndPinnedBodiesAreRefusedByName) {
  const std::string folder = cabledyn::test::scratch_dir("bodies").string();
  for (const char* type : {"CoupledPinned", "Free", "Fixed"}) {
    std::string text = read_text(kBodyDeck);
    const std::size_t at = text.find("1    Coupled      0    0  -70");
    ASSERT_NE(at, std::string::npos);
    // A valid free body has mass and inertia (the deck's rule); the pinned one keeps the row's.
    const std::string row = std::string("1    ") + type + "  0  0  -70  0  0  0  " +
                            (std::strcmp(type, "Free") == 0 ? "1000  0  100" : "0  0  0") + "  0  0  0";
    text.replace(at, text.find('\n', at) - at, row);
    const std::string path = folder + "/body_" + type + ".txt";
    std::ofstream(path) << text;
    ::testing::internal::CaptureStderr();
    MoorDyn system = MoorDyn_Create(path.c_str());
    const std::string said = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(system, nullptr) << type;
    if (system) MoorDyn_Close(system);
    EXPECT_NE(said.find("BODIES 1"), std::string::npos) << said;
    EXPECT_NE(said.find(type), std::string::npos) << said;
  }
}

TEST(MoorDynFaceBodies, TheCoreAbiStillRefusesBodies) {
  // body.txt with a TMax, so the standalone deck rules pass and the body itself is refused.
  std::string text = read_text(kBodyDeck);
  const std::size_t option = text.find("1             disableOutTime");
  ASSERT_NE(option, std::string::npos);
  text.insert(option, "10.0          TMax          duration (s)\n");
  const std::string deck = cabledyn::test::scratch_dir("bodies").string() + "/body_with_tmax.txt";
  std::ofstream(deck) << text;
  void* handle = nullptr;
  int status = -1;
  CableDyn_Create(&handle, &status);
  ASSERT_EQ(status, CD_C_OK);
  CableDyn_InitDeck(handle, deck.c_str(), static_cast<int>(deck.size()), &status);
  EXPECT_EQ(status, CD_C_BAD_INPUT);
  char message[CD_C_MESSAGE_MAX];
  CableDyn_GetLastError(handle, message, CD_C_MESSAGE_MAX);
  EXPECT_NE(std::string(message).find("BODIES is not supported through the C ABI"), std::string::npos) << message;
  CableDyn_Close(&handle, &status);
}

}  // namespace
