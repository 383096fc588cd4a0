// The original's lazy-wave power-cable decks through deck_to_spec, the model and its OUTPUTS
// channels (the route `cabledyn <deck> <root>` takes): the static fairlead tension and
// sag-bend curvature against OrcaFlex 11.6d's published figures (Lozon et al. 2025; the
// original's VALIDATION.md, "Reference systems"), within the 1 %; the 36 s heave deck's
// run against physical checks; and the refusals by name of what the route does not run yet.
// Verification, in the unit tier because it reads the shared decks (CABLEDYN_SHARED_DIR).
// The 1024-element statics take about a second each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/motion_file.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/io/channels.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/model/model_outputs.hpp"
#include "support/motion_samples.hpp"
#include "support/scratch_dir.hpp"

namespace cabledyn::model {
namespace {

std::filesystem::path shared_deck(const char* name) {
  return std::filesystem::path(CABLEDYN_SHARED_DIR) / "cabledyn_decks/examples" / name;
}

std::vector<MotionSample> motion_of(const deck::Deck& deck) { return test::motion_samples(deck); }

// The deck's OUTPUTS channels, checked against the model as the driver checks them.
std::vector<io::ChannelSpec> channels_of(const deck::Deck& deck, const Model& model) {
  std::vector<io::ChannelToken> tokens;
  for (const deck::OutputChannel& channel : deck.outputs) tokens.push_back({channel.name, channel.line});
  return io::parse_channels(tokens, output_catalog(model));
}

double value_of(const Model& model, const std::vector<io::ChannelSpec>& channels, const std::string& name) {
  for (const io::ChannelSpec& channel : channels)
    if (channel.token == name) return channel_value(model, channel);
  ADD_FAILURE() << "no channel " << name;
  return 0.0;
}

struct StaticFigures {
  double fairlead_tension{0.0};
  double peak_curvature{0.0};
};

StaticFigures solve_deck(const char* name, const char* curvature_channel, double* channel_curvature = nullptr) {
  const deck::Deck deck = deck::read_deck(shared_deck(name));
  Model model(deck_to_spec(deck, motion_of(deck)));
  EXPECT_TRUE(model.lines().empty());
  EXPECT_EQ(model.hermite_lines().size(), 1u);
  model.solve_statics();
  const std::vector<io::ChannelSpec> channels = channels_of(deck, model);
  const HermiteLineResult& cable = model.hermite_lines().front();
  StaticFigures out;
  out.fairlead_tension = value_of(model, channels, "FairTen1");
  out.peak_curvature = *std::max_element(cable.node_curvature.begin(), cable.node_curvature.end());
  const std::string bend = std::string("BendMom1") + (curvature_channel + 5);  // "Curv1N383" -> "BendMom1N383"
  const double curvature = value_of(model, channels, curvature_channel);
  EXPECT_NEAR(value_of(model, channels, bend), 1.99e4 * curvature, 1e-9 * 1.99e4 * curvature);
  if (channel_curvature) *channel_curvature = curvature;
  // FairTen is the line-end force the line exerts on its fairlead; Point1's force is the same.
  const Eigen::Vector3d point_force = model.points()[model.point_index(1)].force;
  EXPECT_NEAR(point_force.norm(), out.fairlead_tension, 1e-9 * out.fairlead_tension);
  for (const io::ChannelSpec& channel : channels) EXPECT_TRUE(std::isfinite(channel_value(model, channel)));
  return out;
}

TEST(HermiteDeck, Gomex80DeckMatchesOrcaFlexThroughTheChannels) {
  if (!std::filesystem::exists(shared_deck("lozon_gomex80_power_cable.dat"))) GTEST_SKIP() << "no shared decks";
  double curv_383 = 0.0;
  const StaticFigures figures = solve_deck("lozon_gomex80_power_cable.dat", "Curv1N383", &curv_383);
  // OrcaFlex 11.6d: hang-off tension 9.32 kN, sag-bend curvature 0.0968 1/m (1 %, the issue).
  EXPECT_NEAR(figures.fairlead_tension, 9320.0, 0.01 * 9320.0);
  EXPECT_NEAR(curv_383, 0.0968, 0.01 * 0.0968);
  // N383 is the sag-bend peak the deck asks for (channel nodes count from 1 at End A).
  EXPECT_NEAR(curv_383, figures.peak_curvature, 1e-12);
  RecordProperty("FairTen1_N", std::to_string(figures.fairlead_tension));
  RecordProperty("Curv1N383", std::to_string(curv_383));
}

TEST(HermiteDeck, Gomaine200DeckMatchesOrcaFlex) {
  if (!std::filesystem::exists(shared_deck("lozon_gomaine200_power_cable.dat"))) GTEST_SKIP() << "no shared decks";
  const StaticFigures figures = solve_deck("lozon_gomaine200_power_cable.dat", "Curv1N429");
  // OrcaFlex 11.6d (the original's VALIDATION.md): 25.16 kN, 0.0831 1/m.
  EXPECT_NEAR(figures.fairlead_tension, 25160.0, 0.01 * 25160.0);
  EXPECT_NEAR(figures.peak_curvature, 0.0831, 0.01 * 0.0831);
  RecordProperty("FairTen1_N", std::to_string(figures.fairlead_tension));
  RecordProperty("peak_curvature", std::to_string(figures.peak_curvature));
}

TEST(HermiteDeck, Humboldt800DeckMatchesOrcaFlexInstalledCable) {
  if (!std::filesystem::exists(shared_deck("lozon_humboldt800_power_cable.dat"))) GTEST_SKIP() << "no shared decks";
  const StaticFigures figures = solve_deck("lozon_humboldt800_power_cable.dat", "Curv1N250");
  // OrcaFlex 11.6d, the installed cable: hang-off tension 56.535 kN, peak curvature 0.02802 1/m.
  EXPECT_NEAR(figures.fairlead_tension, 56535.0, 0.01 * 56535.0);
  EXPECT_NEAR(figures.peak_curvature, 0.02802, 0.01 * 0.02802);
  RecordProperty("FairTen1_N", std::to_string(figures.fairlead_tension));
  RecordProperty("peak_curvature", std::to_string(figures.peak_curvature));
}

TEST(HermiteDeck, Gomex80HeaveDeckRunsAboutItsStaticTension) {
  // The original's 36 s heave deck (64 elements, 3 m / 12 s heave after a 12 s quintic ramp,
  // dt 0.05 s): no published series, so physical checks. Over the two full periods after the
  // ramp the mean fairlead tension stays within 1 % of the static one (the drag and the
  // touchdown make the response slightly nonlinear), every channel is finite, the tension
  // swings (the heave does reach the cable) and the tensile audit (tensile_safety True) passes.
  // About 5 s on the shared machine.
  if (!std::filesystem::exists(shared_deck("lozon_gomex80_power_cable_motion.dat"))) GTEST_SKIP() << "no shared decks";
  const deck::Deck deck = deck::read_deck(shared_deck("lozon_gomex80_power_cable_motion.dat"));
  ModelSpec spec = deck_to_spec(deck, motion_of(deck));
  ASSERT_EQ(spec.hermite_lines.size(), 1u);
  EXPECT_EQ(spec.hermite.tensile_safety, dynamics::TensileSafety::kError);
  Model model(std::move(spec));
  model.solve_statics();
  model.start_dynamics();
  const std::vector<io::ChannelSpec> channels = channels_of(deck, model);
  const double static_tension = value_of(model, channels, "FairTen1");
  const double dt = *model.spec().clock.dt;
  const long steps = std::lround(*model.spec().clock.t_max / dt);
  double sum = 0.0, low = 1e300, high = 0.0;
  long samples = 0;
  std::vector<double> values;
  for (long step = 1; step <= steps; ++step) {
    model.advance(dt);
    channel_values(model, channels, values);
    for (double value : values) ASSERT_TRUE(std::isfinite(value)) << "t = " << model.time();
    if (model.time() > 12.0 + 1e-9) {
      sum += values[0];
      ++samples;
      low = std::min(low, values[0]);
      high = std::max(high, values[0]);
    }
  }
  const double mean = sum / static_cast<double>(samples);
  EXPECT_NEAR(mean, static_tension, 0.01 * static_tension);
  EXPECT_GT(high - low, 0.3 * static_tension);
  const HermiteRunStats stats = model.hermite_stats();
  EXPECT_FALSE(stats.worst_tensile.occurred);
  RecordProperty("static_FairTen1_N", std::to_string(static_tension));
  RecordProperty("mean_FairTen1_N", std::to_string(mean));
  RecordProperty("range_FairTen1_N", std::to_string(low) + " " + std::to_string(high));
  RecordProperty("subdivided_intervals", std::to_string(stats.subdivided_intervals));
}

TEST(HermiteDeck, ClampedHangOffOnAPitchingVesselFollowsItsTurningRay) {
  // lazy_wave_vessel_motion.dat: End A clamped (Rigid) along (0.1461, 0, -0.9893) on a vessel in
  // a surge, heave and pitch record. At t = 0 the clamp direction is the static hang-off
  // tangent, so the clamp carries almost no moment (BendMom1N1); in the march the end tangent
  // stays on the ray R(t) d0 exactly, the clamp moment grows with the pitch, and it equals
  // EI kappa at the next node to the mesh's resolution. The first 4 s (80 steps).
  if (!std::filesystem::exists(shared_deck("lazy_wave_vessel_motion.dat"))) GTEST_SKIP() << "no shared decks";
  const deck::Deck deck = deck::read_deck(shared_deck("lazy_wave_vessel_motion.dat"));
  ModelSpec spec = deck_to_spec(deck, motion_of(deck));
  ASSERT_EQ(spec.hermite_lines.size(), 1u);
  ASSERT_EQ(spec.hermite_lines[0].connections.a.kind, line::HermiteEndKind::kRigid);
  ASSERT_TRUE(spec.vessel);
  Model model(std::move(spec));
  model.solve_statics();
  const std::vector<io::ChannelSpec> channels = channels_of(deck, model);
  EXPECT_LT(value_of(model, channels, "BendMom1N1"), 5.0);  // N m; sqrt(EI T) x 1 deg is 230
  EXPECT_NEAR(value_of(model, channels, "FairTen1"), 9320.17, 0.01 * 9320.17);
  model.start_dynamics();
  const Eigen::Vector3d d0 = Eigen::Vector3d(0.1461, 0.0, -0.9893).normalized();
  double worst_off_ray = 0.0, largest_moment = 0.0;
  for (int step = 1; step <= 80; ++step) {
    model.advance(0.05);
    const Eigen::VectorXd& q = model.hermite_lines()[0].state->q;
    const Eigen::Vector3d ray = model.spec().vessel->at(model.time()).rotation * d0;
    worst_off_ray = std::max(worst_off_ray, q.segment<3>(3).normalized().cross(ray).norm());
    largest_moment = std::max(largest_moment, value_of(model, channels, "BendMom1N1"));
  }
  EXPECT_LT(worst_off_ray, 1e-13);
  EXPECT_GT(largest_moment, 50.0);
  RecordProperty("largest_BendMom1N1_first_4s_Nm", std::to_string(largest_moment));
}

// The gomex80 deck with `from` replaced by `to` (each must occur), written to a temporary file.
std::filesystem::path variant(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(shared_deck("lozon_gomex80_power_cable.dat"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const std::filesystem::path path = test::scratch_dir("hermite") / (name + ".dat");
  std::ofstream(path) << text;
  return path;
}

std::string refusal(const std::filesystem::path& path) {
  try {
    const deck::Deck deck = deck::read_deck(path);
    (void)deck_to_spec(deck);
  } catch (const Error& error) {
    return error.what();
  }
  return "(accepted)";
}

// The gomex80 deck on the heave deck's 64-element mesh (its own statics in a fraction of a second).
std::vector<std::pair<std::string, std::string>> coarse_mesh() {
  return {{"1       bare      68.114   448", "1       bare      68.114   28"},
          {"1       buoy      50.000   320", "1       buoy      50.000   20"},
          {"1       bare      52.101   256", "1       bare      52.101   16"},
          {"\"Curv1N383\"", "\"Curv1N25\""},
          {"\"BendMom1N383\"", "\"BendMom1N25\""}};
}

TEST(HermiteDeck, MixedDeckRunsBothKindsOfLineSideBySide) {
  // A chain (EI = 0) beside the cable in one deck: each line's statics is that of its own
  // deck (the lines share nothing), the static profile lists both by id, and a held march keeps
  // both at their static tensions (every line committed at every step).
  if (!std::filesystem::exists(shared_deck("lozon_gomex80_power_cable.dat"))) GTEST_SKIP() << "no shared decks";
  const deck::Deck alone = deck::read_deck(variant("alone", coarse_mesh()));
  Model cable_only(deck_to_spec(alone));
  cable_only.solve_statics();
  const std::string buoy_row = "buoy      0.290  59.53         4.69e8   0.0  1.99e4   1.2   0.1   1.0   0.0\n";
  std::vector<std::pair<std::string, std::string>> edits = coarse_mesh();
  edits.push_back({buoy_row, buoy_row + "chain 0.160 150.0 1.0e9 0.0 0.0 1.2 0.1 1.0 0.0\n"});
  edits.push_back({"2   Fixed    125.0   0.0  -80.0\n", "2   Fixed    125.0   0.0  -80.0\n3 Coupled -5.0 0.0 -14.0\n4 Fixed -300.0 0.0 -80.0\n"});
  edits.push_back({"1   1      2      -\n", "1   1      2      -\n2   3      4      -\n"});
  edits.push_back({"1       bare      52.101   16\n", "1       bare      52.101   16\n2 chain 330.0 30\n"});
  const deck::Deck deck = deck::read_deck(variant("mixed_lines", edits));
  Model model(deck_to_spec(deck));
  ASSERT_EQ(model.lines().size(), 1u);
  ASSERT_EQ(model.hermite_lines().size(), 1u);
  model.solve_statics();
  const HermiteLineResult& cable = model.hermite_lines().front();
  const HermiteLineResult& reference = cable_only.hermite_lines().front();
  EXPECT_NEAR((cable.end_force - reference.end_force).norm(), 0.0, 1e-9 * reference.end_force.norm());
  const std::vector<io::StaticProfileLine> profile = static_profile(model);
  ASSERT_EQ(profile.size(), 2u);
  EXPECT_EQ(profile[0].line_id, 1);
  EXPECT_EQ(profile[1].line_id, 2);
  EXPECT_EQ(profile[0].tension.size(), 65u);
  EXPECT_EQ(profile[1].tension.size(), 31u);
  const double chain_tension = model.lines().front().end_force.head<3>().norm();
  const double cable_tension = cable.end_force.head<3>().norm();
  model.start_dynamics();
  for (int step = 0; step < 20; ++step) model.advance(0.05);
  EXPECT_NEAR(model.time(), 1.0, 1e-12);
  EXPECT_NEAR(model.lines().front().end_force.head<3>().norm(), chain_tension, 1e-6 * chain_tension);
  EXPECT_NEAR(model.hermite_lines().front().end_force.head<3>().norm(), cable_tension, 1e-6 * cable_tension);
}

TEST(HermiteDeck, LineTooShortOrTooLongForItsSpanStopsByName) {
  // No wrong state reaches the dynamics: a line stretched past maxStrain across its span is
  // refused naming the line, and one too long to hang without folding on the bed stops in
  // its catenary seed naming the line.
  if (!std::filesystem::exists(shared_deck("lozon_gomex80_power_cable.dat"))) GTEST_SKIP() << "no shared decks";
  const auto statics_error = [](std::vector<std::pair<std::string, std::string>> edits) -> std::string {
    try {
      Model model(deck_to_spec(deck::read_deck(variant("span", edits))));
      model.solve_statics();
    } catch (const Error& error) {
      return error.what();
    }
    return "(solved)";
  };
  std::vector<std::pair<std::string, std::string>> too_short = coarse_mesh();
  too_short.push_back({"2   Fixed    125.0   0.0  -80.0", "2   Fixed    300.0   0.0  -80.0"});
  const std::string short_error = statics_error(too_short);
  EXPECT_NE(short_error.find("line 1"), std::string::npos) << short_error;
  EXPECT_NE(short_error.find("exceeds maxStrain 0.5: the line (unstretched"), std::string::npos) << short_error;
  EXPECT_NE(short_error.find("is too short for its span"), std::string::npos)
      << short_error;
  std::vector<std::pair<std::string, std::string>> too_long = coarse_mesh();
  too_long.push_back({"2   Fixed    125.0   0.0  -80.0", "2   Fixed    15.0   0.0  -80.0"});
  const std::string long_error = statics_error(too_long);
  EXPECT_NE(long_error.find("line 1"), std::string::npos) << long_error;
  EXPECT_NE(long_error.find("(solved)"), 0u) << long_error;
}

TEST(HermiteDeck, UnbuiltFiniteEiFeaturesAreRefusedByName) {
  if (!std::filesystem::exists(shared_deck("lozon_gomex80_power_cable.dat"))) GTEST_SKIP() << "no shared decks";
  const std::string buoy_row = "buoy      0.290  59.53         4.69e8   0.0  1.99e4   1.2   0.1   1.0   0.0\n";
  EXPECT_NE(refusal(variant("mixed", {{buoy_row, buoy_row + "chain 0.160 36.70 4.69e8 0.0 0.0 1.2 0.1 1.0 0.0\n"},
                                      {"1       bare      52.101   256", "1       chain     52.101   256"}}))
                .find("LINE 1 mixes EI = 0 and EI > 0 sections"),
            std::string::npos);
  EXPECT_NE(refusal(variant("current", {{"none      current", "uniform 0.5 0 0 current"}}))
                .find("the static equilibrium of a finite-EI line in a current (OPTION current) is not supported yet"),
            std::string::npos);
  // Seabed friction runs (tests/unit/model/hermite_friction_deck_test.cpp); in a current it is refused.
  EXPECT_EQ(refusal(variant("friction", {{"none      frictionMu", "0.5 frictionMu"}})), "(accepted)");
  EXPECT_EQ(refusal(variant("adaptive", {{"False     adaptive_mesh", "True adaptive_mesh"}})), "(accepted)");
  const std::string end_connections =
      "--------------------- END CONNECTIONS ---------------------------------------\n"
      "LineID  End  Stiffness  EzX     EzY  EzZ\n"
      "(-)     (-)  (N-m/rad)  (-)     (-)  (-)\n";
  const std::string options = "--------------------- OPTIONS";
  // Rigid and rotational-spring ends run; the torsion columns are refused by name.
  EXPECT_EQ(refusal(variant("rigid", {{options, end_connections + "1 A Rigid 0.1461 0.0 -0.9893\n" + options}})),
            "(accepted)");
  EXPECT_EQ(refusal(variant("spring", {{options, end_connections + "1 A 5.0e3 0.1461 0.0 -0.9893\n" + options}})),
            "(accepted)");
  EXPECT_NE(refusal(variant("torsion", {{options, end_connections + "1 A Rigid 0.1461 0.0 -0.9893 Rigid 0 1 0\n" +
                                                      options}}))
                .find("torsion columns (no torsion model)"),
            std::string::npos);
  // Stiffness 0 is the pinned end, the default: the deck runs as without the row.
  const std::filesystem::path pinned =
      variant("pinned", {{options, end_connections + "1 A 0 0.1461 0.0 -0.9893\n1 B Pinned 1 0 0\n" + options}});
  EXPECT_EQ(refusal(pinned), "(accepted)");
}

}  // namespace
}  // namespace cabledyn::model
