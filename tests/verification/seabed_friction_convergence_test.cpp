// Verification: observed order of the frictional catenary's anchor tension (issue 6, "H_A =
// max(H_F - CB w L_B, 0) against the closed form"). The case is that of
// SeabedFriction.CatenaryAnchorTension...: 850 m of chain, 200 m of water, CB = 0.3, friction
// applied the MAP++ / MoorPy way, against math::solve_catenary. Its error is not a smooth
// function of the element count: it oscillates, with changes of sign, with the position of the
// exact touchdown point inside its element (nodal contact puts the discrete touchdown at a
// node), so a single mesh can fall near a zero of it. The honest measure is the envelope, the
// largest error over a band of meshes [N, 1.24 N]; its observed order over N = 50 -> 200 is
// asserted to be about 2, with and without friction. Friction enters only through H_A = H_F -
// CB sum(N_i), which holds to the solver tolerance on every mesh, so the frictionless envelope of
// H_F (relative) reappears in H_A amplified by H_F / H_A.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cabledyn_core/math/catenary.hpp"
#include "cabledyn_core/statics/tension_line_statics.hpp"
#include "support/line_fixtures.hpp"

namespace cabledyn {
namespace {

struct Envelope {
  double fairlead{0.0};  // max |H_F - H_F,closed| / H_F,closed
  double anchor{0.0};    // max |H_A - H_A,closed| / H_A,closed
  double identity{0.0};  // max |H_F - CB x seabed reaction - H_A| / H_F
};

Envelope envelope(double mu, int first, int last, int stride) {
  env::Environment environment;
  environment.water_depth = 200.0;
  environment.seabed_stiffness = 1e9;
  environment.friction = env::SeabedFriction::isotropic_mu(mu);
  const line::TensionLineType chain = test::line_type(0.15, 130.0, 7.0e8);
  const Eigen::Vector3d fairlead(780.0, 0.0, -20.0);
  math::CatenaryProblem problem;
  problem.segments.push_back({850.0, 7.0e8, 0.0});
  problem.horizontal_span = 780.0;
  problem.vertical_rise = 180.0;
  problem.anchor_on_seabed = true;
  problem.seabed_friction = mu;
  Envelope out;
  for (int elements = first; elements <= last; elements += stride) {
    const auto line = test::single_section_line(chain, 850.0, elements, environment);
    const double w = line.elements()[0].submerged_weight;
    problem.segments[0].submerged_weight = w;
    const math::CatenarySolution closed = math::solve_catenary(problem);
    // The anchor at its node's static penetration, as in the single-mesh test.
    const double penetration = 0.5 * w * (850.0 / elements) / line.node_contact_stiffness().back();
    statics::StaticSettings settings;
    settings.mobilised_friction = mu > 0.0;
    const auto result = statics::solve_tension_line_statics(line, fairlead, Eigen::Vector3d(0.0, 0.0, -200.0 - penetration),
                                                            nullptr, settings);
    const double h_fairlead = std::hypot(result.end_force[0], result.end_force[1]);
    const double h_anchor = std::hypot(result.end_force[3], result.end_force[4]);
    const double seabed_reaction = w * 850.0 + result.end_force[2] + result.end_force[5];
    out.fairlead = std::max(out.fairlead, std::abs(h_fairlead / closed.horizontal_tension - 1.0));
    out.anchor = std::max(out.anchor, std::abs(h_anchor / closed.anchor_force.x - 1.0));
    out.identity = std::max(out.identity, std::abs(h_fairlead - mu * seabed_reaction - h_anchor) / h_fairlead);
  }
  return out;
}

TEST(SeabedFrictionConvergence, AnchorTensionEnvelopeConvergesAtSecondOrderWithAndWithoutFriction) {
  for (const double mu : {0.0, 0.3}) {
    const Envelope coarse = envelope(mu, 50, 62, 1), middle = envelope(mu, 100, 124, 2), fine = envelope(mu, 200, 248, 4);
    const double order_fairlead = std::log2(coarse.fairlead / fine.fairlead) / 2.0;
    const double order_anchor = std::log2(coarse.anchor / fine.anchor) / 2.0;
    std::printf("CB %.1f: envelope of |H_F error| %.2e / %.2e / %.2e, of |H_A error| %.2e / %.2e / %.2e (relative, "
                "N = 50-62 / 100-124 / 200-248); observed order %.2f (H_F), %.2f (H_A); H_F - CB sum N - H_A <= %.1e H_F\n",
                mu, coarse.fairlead, middle.fairlead, fine.fairlead, coarse.anchor, middle.anchor, fine.anchor,
                order_fairlead, order_anchor, std::max({coarse.identity, middle.identity, fine.identity}));
    EXPECT_GT(order_fairlead, 1.7);
    EXPECT_LT(order_fairlead, 2.5);
    EXPECT_GT(order_anchor, 1.7);
    EXPECT_LT(order_anchor, 2.5);
    EXPECT_LT(std::max({coarse.identity, middle.identity, fine.identity}), 1e-9);
  }
}

}  // namespace
}  // namespace cabledyn
