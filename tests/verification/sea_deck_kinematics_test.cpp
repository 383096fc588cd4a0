// Verification: a line in waves, at deck level (issue 5, "node kinematics equal the wave field at
// the node"). A deck is read from text, turned into a model by deck_to_spec, and marched; the
// sea it built is wrapped in a recorder, so every sample the line asks for is kept with its
// point and time. Two facts are checked:
//  1. the points asked are the line's nodes at the generalised-alpha level of the step,
//     (1 - alpha_f) q_{n+1} + alpha_f q_n at t_n + (1 - alpha_f) dt (the last evaluation of a
//     step is that of the committed state);
//  2. the velocity and acceleration returned there equal an independent evaluation of the
//     closed-form field written out below with cosh/sinh (wavenumber by Newton in long double,
//     Wheeler stretching against the ramped surface, the ramp rate in the acceleration, the
//     current added): the Airy deck with a uniform current, and a MoorDyn-C `7 WaveKin`
//     (wave_frequencies.txt, |c| sin(omega t - k d + arg c)) deck with `1 Currents`
//     (current_profile.txt, linear in z, held outside).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/env/fluid_field.hpp"
#include "cabledyn_core/env/sea_state.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn {
namespace {

constexpr double kG = 9.80665;
constexpr double kPi = std::numbers::pi;

struct Call {
  Eigen::Vector3d x;
  double t;
  env::FluidSample sample;
};

// Passes every sample through and keeps it (single-threaded test use only).
class RecordingField final : public env::FluidField {
 public:
  explicit RecordingField(std::shared_ptr<const env::FluidField> inner) : inner_(std::move(inner)) {}
  env::FluidSample sample(const Eigen::Vector3d& x, double t) const override {
    env::FluidSample s = inner_->sample(x, t);
    calls.push_back({x, t, s});
    return s;
  }
  bool is_steady() const override { return inner_->is_steady(); }
  mutable std::vector<Call> calls;

 private:
  std::shared_ptr<const env::FluidField> inner_;
};

// k with omega^2 = g k tanh(k h), Newton in long double from the deep-water value.
double wavenumber(double omega, double h) {
  long double k = static_cast<long double>(omega) * omega / kG;
  for (int i = 0; i < 100; ++i) {
    const long double f = kG * k * std::tanh(k * h) - static_cast<long double>(omega) * omega;
    const long double df = kG * std::tanh(k * h) + kG * k * h / (std::cosh(k * h) * std::cosh(k * h));
    k -= f / df;
  }
  return static_cast<double>(k);
}

double ramp(double t, double tr) { return t >= tr ? 1.0 : 0.5 * (1.0 - std::cos(kPi * t / tr)); }
double ramp_rate(double t, double tr) { return t >= tr ? 0.0 : 0.5 * kPi / tr * std::sin(kPi * t / tr); }

// One component written as a |c| sin(psi), psi = omega t - k d + arg: eta, and the unit-ramp
// velocity and acceleration at the stretched z'.
struct Component {
  double amplitude, omega, arg, heading, k;
};

struct Expected {
  Eigen::Vector3d velocity{Eigen::Vector3d::Zero()}, acceleration{Eigen::Vector3d::Zero()};
};

Expected closed_form(const std::vector<Component>& components, double mean, double h, double tr,
                     const Eigen::Vector3d& x, double t, const Eigen::Vector3d& current) {
  const double r = ramp(t, tr), rate = ramp_rate(t, tr);
  double eta = mean;
  for (const Component& c : components) {
    const double d = x.x() * std::cos(c.heading) + x.y() * std::sin(c.heading);
    eta += c.amplitude * std::sin(c.omega * t - c.k * d + c.arg);
  }
  eta *= r;
  Expected out;
  out.velocity = current;
  if (x.z() > eta) return out;  // dry: the current alone
  const double z_stretched = std::clamp((x.z() - eta) * h / (h + eta), -h, 0.0);
  Eigen::Vector3d u = Eigen::Vector3d::Zero(), du = Eigen::Vector3d::Zero();
  for (const Component& c : components) {
    const double d = x.x() * std::cos(c.heading) + x.y() * std::sin(c.heading);
    const double psi = c.omega * t - c.k * d + c.arg;
    const double ch = std::cosh(c.k * (z_stretched + h)) / std::sinh(c.k * h);
    const double sh = std::sinh(c.k * (z_stretched + h)) / std::sinh(c.k * h);
    const Eigen::Vector3d along(std::cos(c.heading), std::sin(c.heading), 0.0);
    const double a = c.amplitude, w = c.omega;
    u += a * w * ch * std::sin(psi) * along + Eigen::Vector3d(0, 0, a * w * sh * std::cos(psi));
    du += a * w * w * ch * std::cos(psi) * along - Eigen::Vector3d(0, 0, a * w * w * sh * std::sin(psi));
  }
  out.velocity += r * u;
  out.acceleration = r * du + rate * u;
  return out;
}

std::filesystem::path write_case(const std::string& name, const std::string& deck,
                                 const std::vector<std::pair<std::string, std::string>>& files) {
  const std::filesystem::path dir = test::scratch_dir("sea_" + name);
  std::ofstream(dir / "case.dat") << deck;
  for (const auto& [file, text] : files) std::ofstream(dir / file) << text;
  return dir / "case.dat";
}

std::string chain_deck(const std::string& sea_options) {
  return "--------------------- CableDyn Input File ---\n"
         "chain under a fairlead 3 m deep, 30 m of water\n"
         "--------------------- LINE TYPES ---\n"
         "TypeName Diam MassDenInAir EA BA/-zeta EI Cd_n Cd_t Ca_n Ca_t\n"
         "(-) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)\n"
         "chain 0.2791 480.93 2.058e9 -1.0 0.0 1.37 0.64 1.0 0.0\n"
         "--------------------- POINTS ---\n"
         "ID Type X Y Z Mass Vol CdA Ca\n"
         "(-) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
         "1 Fixed 250.0 0.0 -30.0 0 0 0 0\n"
         "2 Coupled 0.0 0.0 -3.0 0 0 0 0\n"
         "--------------------- LINES ---\n"
         "ID NodeA NodeB Outputs\n(-) (-) (-) (-)\n1 2 1 -\n"
         "--------------------- SECTIONS ---\n"
         "LineID LineType Length NumSegs\n(-) (-) (m) (-)\n1 chain 265.0 30\n"
         "--------------------- OPTIONS ---\n"
         "30.0 WtrDpth\n0.1 dtM\n3.0 TMax\n2.0 rampTime\n" +
         sea_options +
         "--------------------- OUTPUTS ---\n\"FairTen1\"\n"
         "--------------------- need this line ---\n";
}

struct Errors {
  double position{0.0}, velocity{0.0}, acceleration{0.0}, velocity_scale{0.0}, acceleration_scale{0.0};
  int samples{0};
};

// Marches the deck, checks fact 1 after every step and fact 2 at every recorded call.
template <class ClosedForm>
Errors march_and_compare(const std::filesystem::path& deck_path, ClosedForm&& expected) {
  deck::ParseSettings settings;
  settings.use = deck::DeckUse::kStandalone;
  model::ModelSpec spec = model::deck_to_spec(deck::read_deck(deck_path, settings));
  EXPECT_TRUE(spec.sea != nullptr);
  auto recorder = std::make_shared<RecordingField>(spec.sea);
  spec.sea = recorder;
  model::Model model(std::move(spec));
  model.solve_statics();
  model.start_dynamics();
  Errors errors;
  const double dt = 0.1;
  for (int step = 0; step < 30; ++step) {
    const Eigen::VectorXd q_before = model.lines()[0].state->q;
    const double t_before = model.time();
    model.advance(dt);
    const Eigen::VectorXd& q_after = model.lines()[0].state->q;
    const int nodes = static_cast<int>(q_after.size() / 3);
    // The step ends with the evaluation of its accepted iterate (one call per node at the alpha
    // level), and the model then evaluates the committed state for its outputs (one call per
    // node at t_{n+1}).
    const std::size_t n = static_cast<std::size_t>(nodes);
    EXPECT_GE(recorder->calls.size(), 2 * n);
    const std::size_t output = recorder->calls.size() - n, alpha = output - n;
    const double alpha_f = 1.0 - (recorder->calls[alpha].t - t_before) / dt;
    EXPECT_GT(alpha_f, 0.0);
    EXPECT_LT(alpha_f, 1.0);
    for (int i = 0; i < nodes; ++i) {
      const Call& at_alpha = recorder->calls[alpha + i];
      const Call& at_end = recorder->calls[output + i];
      const Eigen::Vector3d node = (1.0 - alpha_f) * q_after.segment<3>(3 * i) + alpha_f * q_before.segment<3>(3 * i);
      errors.position = std::max({errors.position, (at_alpha.x - node).norm(), (at_end.x - q_after.segment<3>(3 * i)).norm()});
      EXPECT_DOUBLE_EQ(at_alpha.t, recorder->calls[alpha].t);
      EXPECT_DOUBLE_EQ(at_end.t, model.time());
    }
  }
  for (const Call& call : recorder->calls) {
    const Expected e = expected(call.x, call.t);
    errors.velocity = std::max(errors.velocity, (call.sample.velocity - e.velocity).norm());
    errors.acceleration = std::max(errors.acceleration, (call.sample.acceleration - e.acceleration).norm());
    errors.velocity_scale = std::max(errors.velocity_scale, e.velocity.norm());
    errors.acceleration_scale = std::max(errors.acceleration_scale, e.acceleration.norm());
    ++errors.samples;
  }
  return errors;
}

void report(const char* name, const Errors& e) {
  std::printf("%s: %d samples; node position %.2e m; velocity %.2e of %.3f m/s; acceleration %.2e of %.3f m/s^2\n",
              name, e.samples, e.position, e.velocity, e.velocity_scale, e.acceleration, e.acceleration_scale);
}

TEST(SeaDeckKinematics, NodesOfALineInAiryWavesAndCurrentSeeTheClosedFormField) {
  const auto path = write_case("airy", chain_deck("airy 4.0 9.0 30.0 waves\nuniform 0.3 -0.1 0.0 current\n"), {});
  const double h = 30.0, omega = 2.0 * kPi / 9.0, heading = 30.0 * kPi / 180.0;
  // H/2 cos(theta) with theta = k d - omega t is (H/2) sin(omega t - k d + pi/2).
  const std::vector<Component> wave{{2.0, omega, 0.5 * kPi, heading, wavenumber(omega, h)}};
  const Errors e = march_and_compare(path, [&](const Eigen::Vector3d& x, double t) {
    return closed_form(wave, 0.0, h, 2.0, x, t, Eigen::Vector3d(0.3, -0.1, 0.0));
  });
  report("airy + uniform current", e);
  EXPECT_GT(e.samples, 1000);
  EXPECT_LT(e.position, 1e-12);
  EXPECT_LT(e.velocity, 1e-12 * e.velocity_scale);
  EXPECT_LT(e.acceleration, 1e-12 * e.acceleration_scale);
}

TEST(SeaDeckKinematics, NodesOfALineInMoorDynCWaveKin7AndCurrents1SeeTheirFiles) {
  // Components |c| sin(omega t - k d + arg c) along beta = 0.3 rad, a mean level of 0.05 m.
  const double beta = 0.3;
  const std::string frequencies =
      "0.0 0.0 0.05 0.3\n0.50 0.40 -0.30 0.3\n0.70 -0.20 0.60 0.3\n0.95 0.15 0.10 0.3\n";
  const std::string profile =
      "--------------------- MoorDyn steady currents File ---\n"
      "Tabulated file with the water currents components\n"
      "z (m), ux (m/s), uy (m/s), uz (m/s)\n"
      "-30.0 0.10 0.00 0.00\n-20.0 0.20 0.05 0.00\n-5.0 0.45 0.10 0.01\n0.0 0.60 0.10 0.01\n";
  const auto path = write_case("wavekin7", chain_deck("7 WaterKin\n1 Currents\n"),
                               {{"wave_frequencies.txt", frequencies}, {"current_profile.txt", profile}});
  const double h = 30.0;
  std::vector<Component> components;
  const double rows[3][3] = {{0.50, 0.40, -0.30}, {0.70, -0.20, 0.60}, {0.95, 0.15, 0.10}};
  for (const auto& row : rows)
    components.push_back({std::hypot(row[1], row[2]), row[0], std::atan2(row[2], row[1]), beta, wavenumber(row[0], h)});
  const double levels[4][4] = {{-30, 0.10, 0.00, 0.00}, {-20, 0.20, 0.05, 0.00}, {-5, 0.45, 0.10, 0.01}, {0, 0.60, 0.10, 0.01}};
  const auto current = [&](double z) {
    if (z <= levels[0][0]) return Eigen::Vector3d(levels[0][1], levels[0][2], levels[0][3]);
    for (int j = 0; j < 3; ++j)
      if (z <= levels[j + 1][0]) {
        const double s = (z - levels[j][0]) / (levels[j + 1][0] - levels[j][0]);
        return Eigen::Vector3d((1 - s) * levels[j][1] + s * levels[j + 1][1], (1 - s) * levels[j][2] + s * levels[j + 1][2],
                               (1 - s) * levels[j][3] + s * levels[j + 1][3]);
      }
    return Eigen::Vector3d(levels[3][1], levels[3][2], levels[3][3]);
  };
  const Errors e = march_and_compare(path, [&](const Eigen::Vector3d& x, double t) {
    return closed_form(components, 0.05, h, 2.0, x, t, current(x.z()));
  });
  report("WaveKin 7 + Currents 1", e);
  EXPECT_GT(e.samples, 1000);
  EXPECT_LT(e.position, 1e-12);
  EXPECT_LT(e.velocity, 1e-12 * e.velocity_scale);
  EXPECT_LT(e.acceleration, 1e-12 * e.acceleration_scale);
}

}  // namespace
}  // namespace cabledyn

namespace cabledyn {
namespace {

const char* kWaterKinHeader =
    "MoorDyn v2 water kinematics file\n(header line 2)\n--------------------------- WAVES ---\n";
const char* kWaveGrid =
    "2 - X wave input type\n-24, 150, 100 - X grid\n2 - Y\n-100, 100, 5 - Y grid\n2 - Z\n-600, 0, 60 - Z grid\n"
    "--------------------------- CURRENT ---\n";

std::string water_kin(const std::string& wave_mod, const std::string& current_mod) {
  return std::string(kWaterKinHeader) + wave_mod + " WaveKinMod\n\"eta.dat\" WaveKinFile\n0.05 dtWave\n20 WaveDir\n" +
         kWaveGrid + current_mod +
         " CurrentMod\nz-depth x-current y-current\n(m) (m/s) (m/s)\n0.0 0.30 0.05\n-30.0 0.10 0.00\n"
         "--------------------- need this line ---\n";
}

std::string history() {
  std::string text = "time elevation\n";
  for (int i = 0; i <= 80; ++i) {
    const double t = 0.05 * i;
    text += std::to_string(t) + " " + std::to_string(0.8 * std::sin(2.0 * kPi * t / 4.0)) + "\n";
  }
  return text;
}

std::string deck_message(const std::filesystem::path& path) {
  try {
    deck::ParseSettings settings;
    settings.use = deck::DeckUse::kStandalone;
    model::deck_to_spec(deck::read_deck(path, settings));
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(SeaDeckKinematics, AWaterKinFileGivesItsCurrentToTheStaticsAndItsHistoryToTheWaves) {
  const auto path = write_case("waterkin", chain_deck("waterkin.dat WaterKin\n"),
                               {{"waterkin.dat", water_kin("1", "1")}, {"eta.dat", history()}});
  deck::ParseSettings settings;
  settings.use = deck::DeckUse::kStandalone;
  const model::ModelSpec spec = model::deck_to_spec(deck::read_deck(path, settings));
  // The CurrentMod 1 table (elevations, linear in z) is the statics' current.
  ASSERT_TRUE(spec.current.has_value());
  EXPECT_NEAR((spec.current->velocity_at(-15.0) - Eigen::Vector3d(0.2, 0.025, 0.0)).norm(), 0.0, 1e-15);
  // The WaveKinMod 1 history, reduced on the run's time base, is reproduced at the origin after
  // the ramp (its samples are every dtWave = 0.05 s up to TMax = 3 s).
  ASSERT_TRUE(spec.sea != nullptr);
  const auto* sea = dynamic_cast<const env::SeaState*>(spec.sea.get());
  ASSERT_NE(sea, nullptr);
  double worst = 0.0;
  for (int k = 40; k <= 60; ++k) {
    const double t = 0.05 * k;
    worst = std::max(worst, std::abs(sea->surface_elevation(0.0, 0.0, t) - std::stod(std::to_string(0.8 * std::sin(2.0 * kPi * t / 4.0)))));
  }
  std::printf("WaterKin WaveKinMod 1: history reproduced at the origin to %.1e m\n", worst);
  EXPECT_LT(worst, 1e-9);
}

TEST(SeaDeckKinematics, KinematicsFilesAreRefusedByFileAndLine) {
  EXPECT_EQ(deck_message(write_case("waterkin_bad_mode", chain_deck("waterkin.dat WaterKin\n"),
                                    {{"waterkin.dat", water_kin("1", "x")}, {"eta.dat", history()}})),
            "WaterKin file line 15: WaterKin CurrentMod must be an integer 0, 1 or 2 (found \"x\") [row: x CurrentMod]");
  EXPECT_EQ(deck_message(write_case("waterkin_double", chain_deck("waterkin.dat WaterKin\nuniform 0.2 0 0 current\n"),
                                    {{"waterkin.dat", water_kin("0", "1")}, {"eta.dat", history()}})),
            "deck line 25: the WaterKin file's current (CurrentMod 1) and a current / Currents 1 option both define the "
            "current (double-counting); keep one");
  EXPECT_EQ(deck_message(write_case("waterkin_seastate", chain_deck("waterkin.dat WaterKin\n"),
                                    {{"waterkin.dat", water_kin("SEASTATE", "0")}, {"eta.dat", history()}})),
            "deck line 25: WaterKin WaveKinMod 2/SEASTATE is coupled-only");
  EXPECT_EQ(deck_message(write_case("wavekin7_short", chain_deck("7 WaterKin\n"),
                                    {{"wave_frequencies.txt", "0 0 0\n0.5 0.4\n"}})),
            "wave_frequencies.txt line 2: expected three or four numbers (omega Re Im [beta]), found 2 [row: 0.5 0.4]");
  EXPECT_EQ(deck_message(write_case("currents1_text", chain_deck("1 Currents\n"),
                                    {{"current_profile.txt", "header\n-30 0.1 0 0\n-10 0.2 zero 0\n"}})).substr(0, 46),
            "current_profile.txt line 3: column 3 value \"ze");
}

}  // namespace
}  // namespace cabledyn
