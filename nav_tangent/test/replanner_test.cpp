#include "nav_tangent/replanner.h"

#include <gtest/gtest.h>

namespace nav_tangent {
namespace {

using Eigen::Vector2d;

PlannerOptions defaults() {
  PlannerOptions o;
  o.robot_radius_m = 0.30;
  o.start_inside_tolerance_m = 0.05;
  return o;
}

TEST(Replanner, ObstacleOffThePathLeavesThePlanAlone) {
  Replanner rp(defaults());
  ASSERT_TRUE(rp.setRoute({0, 0}, {{4, 0}}).ok());
  const double before = rp.result().path.length();
  // Inflated radius 0.5 at distance 0.6 from the line: does not block.
  EXPECT_FALSE(rp.setObstacles({{{2.0, 0.6}, 0.2}}));
  EXPECT_DOUBLE_EQ(rp.result().path.length(), before);
  EXPECT_EQ(rp.replans(), 0);
}

TEST(Replanner, BlockingObstacleReplansFromTheRobot) {
  Replanner rp(defaults());
  ASSERT_TRUE(rp.setRoute({0, 0}, {{4, 0}}).ok());
  rp.updateRobot({1.0, 0.0});
  EXPECT_NEAR(rp.progress(), 1.0, 1e-12);
  const std::vector<Circle> obstacles{{{2.5, 0.1}, 0.2}};
  EXPECT_TRUE(rp.setObstacles(obstacles));
  ASSERT_TRUE(rp.hasPlan());
  EXPECT_EQ(rp.replans(), 1);
  // The new plan starts at the robot and clears the new obstacle.
  EXPECT_NEAR((rp.result().path.start() - Vector2d(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_GE(rp.result().path.clearance(inflate(obstacles, 0.30)), -1e-9);
  EXPECT_NEAR(rp.progress(), 0.0, 1e-12);
}

TEST(Replanner, HalfTheMarginAbsorbsEstimatesThatSettle) {
  PlannerOptions o = defaults();
  o.clearance_margin_m = 0.04;
  Replanner rp(o);
  ASSERT_TRUE(rp.setRoute({0, 0}, {{4, 0}}).ok());
  // Found: the plan goes round it with r_R + margin.
  ASSERT_TRUE(rp.setObstacles({{{2.0, 0.1}, 0.2}}));
  ASSERT_EQ(rp.replans(), 1);
  // The estimate grows by 1.5 cm (less than half the margin): the plan stays.
  EXPECT_FALSE(rp.setObstacles({{{2.0, 0.1}, 0.215}}));
  // By 2.5 cm: plan again.
  EXPECT_TRUE(rp.setObstacles({{{2.0, 0.1}, 0.225}}));
  EXPECT_EQ(rp.replans(), 2);
  EXPECT_GE(rp.result().path.clearance(inflate({{{2.0, 0.1}, 0.225}}, 0.34)), -1e-9);
}

TEST(Replanner, ObstacleBehindTheRobotDoesNotReplan) {
  Replanner rp(defaults());
  ASSERT_TRUE(rp.setRoute({0, 0}, {{4, 0}}).ok());
  rp.updateRobot({3.0, 0.0});
  EXPECT_FALSE(rp.setObstacles({{{1.0, 0.0}, 0.2}}));
}

TEST(Replanner, PassedWaypointsAreNotVisitedAgain) {
  Replanner rp(defaults());
  ASSERT_TRUE(rp.setRoute({0, 0}, {{2, 0}, {2, 2}}).ok());
  rp.updateRobot({2.0, 0.5});
  ASSERT_EQ(rp.remainingRoute().size(), 1u);
  EXPECT_TRUE(rp.setObstacles({{{2.0, 1.2}, 0.1}}));
  ASSERT_TRUE(rp.hasPlan());
  EXPECT_NEAR((rp.result().path.end() - Vector2d(2, 2)).norm(), 0.0, 1e-12);
  // It went straight on to the goal, not back to (2, 0).
  EXPECT_LT(rp.result().path.length(), 2.5);
}

TEST(Replanner, UnreachableThenFreedAgain) {
  Replanner rp(defaults());
  ASSERT_TRUE(rp.setRoute({0, 0}, {{4, 0}}).ok());
  // A wall of obstacles around the goal.
  std::vector<Circle> ring;
  for (int k = 0; k < 12; ++k) {
    const double a = kTwoPi * k / 12;
    ring.push_back({{4.0 + 0.9 * std::cos(a), 0.9 * std::sin(a)}, 0.2});
  }
  EXPECT_TRUE(rp.setObstacles(ring));
  EXPECT_FALSE(rp.hasPlan());
  EXPECT_EQ(rp.result().status, PlanStatus::kUnreachable);
  EXPECT_TRUE(rp.setObstacles({}));
  EXPECT_TRUE(rp.hasPlan());
}

}  // namespace
}  // namespace nav_tangent
