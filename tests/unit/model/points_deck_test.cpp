// Unit: the original's Connect-point deck through deck_to_spec and the model: the weighted
// Connect point balances its net weight (m - rho V) g against the two legs' end forces, at the
// symmetry plane, and a march from that balance holds it.
#include <gtest/gtest.h>

#include <filesystem>

#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model.hpp"

namespace cabledyn::model {
namespace {

TEST(PointsDeck, WeightedConnectPointBalancesItsNetWeight) {
  const std::filesystem::path path =
      std::filesystem::path(CABLEDYN_SHARED_DIR) / "cabledyn_decks/examples/connect_weighted_point.dat";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared decks not found: " << path;
  Model model(deck_to_spec(deck::read_deck(path)));
  model.solve_statics();
  const PointResult& connect = model.points()[model.point_index(2)];
  ASSERT_EQ(connect.kind, PointKind::kFree);
  const double net_weight = (50000.0 - 1025.0 * 2.0) * 9.80665;
  EXPECT_NEAR(connect.force.z(), net_weight, 1e-9 * model.lines()[0].end_force.norm());
  EXPECT_NEAR(connect.force.x(), 0.0, 1e-9 * model.lines()[0].end_force.norm());
  EXPECT_NEAR(connect.motion.position.x(), 0.0, 1e-6);
  model.start_dynamics();
  const Eigen::Vector3d start = connect.motion.position;
  for (int step = 0; step < 20; ++step) model.advance(0.01);
  EXPECT_LT((model.points()[model.point_index(2)].motion.position - start).norm(), 1e-6);
}

}  // namespace
}  // namespace cabledyn::model
