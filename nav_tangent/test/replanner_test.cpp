#include "nav_tangent/replanner.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <tuple>
#include <utility>

namespace nav_tangent {
namespace {

using Eigen::Vector2d;

/// The robot driven from a to b in 1 cm steps, as the poses come (100 Hz).
void driveAlong(Replanner* rp, const Vector2d& a, const Vector2d& b) {
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.01));
  for (int i = 1; i <= n; ++i) rp->updateRobot(a + (b - a) * i / n);
}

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

TEST(Replanner, AReplanWhileMovingStartsAlongTheHeadingForTheBrakingDistance) {
  // Driving east at 0.5 m/s, braking at 1 m/s^2: 0.125 m to stop, plus kLeadInExtraM.
  Replanner rp(defaults());
  rp.setBrakingDeceleration(1.0);
  ASSERT_TRUE(rp.setRoute({0, 0}, {{4, 0}}).ok());
  EXPECT_DOUBLE_EQ(rp.leadIn(), 0.0);    // set standing still: from the robot
  rp.updateRobot({1.0, 0.0}, 0.3, 0.5);  // heading 0.3 rad off the line (a swing)
  ASSERT_TRUE(rp.setObstacles({{{2.5, 0.1}, 0.2}}));
  const auto& r = rp.result();
  ASSERT_TRUE(r.ok());
  const double lead = 0.5 * 0.5 / 2.0 + Replanner::kLeadInExtraM;
  EXPECT_NEAR(rp.leadIn(), lead, 1e-12);
  const Segment& first = r.path.segments.front();
  ASSERT_EQ(first.type, Segment::Type::kLine);
  EXPECT_LT((first.start - Vector2d(1.0, 0.0)).norm(), 1e-12);  // where the robot is
  EXPECT_LT((first.end - Vector2d(1.0 + lead * std::cos(0.3), lead * std::sin(0.3))).norm(), 1e-12);
  EXPECT_LT((r.path.end() - Vector2d(4, 0)).norm(), 1e-9);
  EXPECT_NEAR(r.waypoint_s_m.back(), r.path.length(), 1e-9);
  EXPECT_GE(r.path.clearance(inflate({{{2.5, 0.1}, 0.2}}, 0.30)), -1e-9);
}

TEST(Replanner, NoLeadInStandingStillOffOrIntoACollisionCircleOrAWall) {
  const std::vector<Circle> blocking{{{2.5, 0.1}, 0.2}};
  {  // slower than kMovingMps: standing still
    Replanner rp(defaults());
    rp.setBrakingDeceleration(1.0);
    ASSERT_TRUE(rp.setRoute({0, 0}, {{4, 0}}).ok());
    rp.updateRobot({1.0, 0.0}, 0.0, 0.5 * Replanner::kMovingMps);
    ASSERT_TRUE(rp.setObstacles(blocking));
    EXPECT_DOUBLE_EQ(rp.leadIn(), 0.0);
    EXPECT_LT((rp.result().path.start() - Vector2d(1.0, 0.0)).norm(), 1e-12);
  }
  {  // off (the default)
    Replanner rp(defaults());
    ASSERT_TRUE(rp.setRoute({0, 0}, {{4, 0}}).ok());
    rp.updateRobot({1.0, 0.0}, 0.0, 0.5);
    ASSERT_TRUE(rp.setObstacles(blocking));
    EXPECT_DOUBLE_EQ(rp.leadIn(), 0.0);
  }
  {  // the lead-in (to x = 1.145) would enter the new collision circle (edge at x = 1.05)
    Replanner rp(defaults());
    rp.setBrakingDeceleration(1.0);
    ASSERT_TRUE(rp.setRoute({0, 0}, {{4, 0}}).ok());
    rp.updateRobot({1.0, 0.0}, 0.0, 0.5);
    ASSERT_TRUE(rp.setObstacles({{{1.55, 0.0}, 0.2}}));
    EXPECT_DOUBLE_EQ(rp.leadIn(), 0.0);
    ASSERT_TRUE(rp.result().ok()) << rp.result().message;
  }
  {  // the lead-in would leave the room (robot radius inside the walls)
    PlannerOptions o = defaults();
    o.room_xmin_ymin_xmax_ymax = std::array<double, 4>{-1.0, -1.0, 5.0, 1.0};
    Replanner rp(o);
    rp.setBrakingDeceleration(1.0);
    ASSERT_TRUE(rp.setRoute({0, 0.5}, {{4, 0.5}}).ok());
    rp.updateRobot({1.0, 0.6}, M_PI / 2, 0.5);  // heading for the wall at y = 1, 0.1 m away
    ASSERT_TRUE(rp.setObstacles({{{2.5, 0.5}, 0.1}}));
    EXPECT_DOUBLE_EQ(rp.leadIn(), 0.0);
  }
}

TEST(MotionTracker, SpeedAlongTheHeadingAndJumpsInAnyDirection) {
  MotionTracker m(0.5);
  MotionTracker::Motion out;
  for (int i = 0; i <= 30; ++i) out = m.update(0.01 * i, {0.004 * i, 0.0}, 0.0);  // 0.4 m/s east
  EXPECT_NEAR(out.speed_mps, 0.4, 1e-9);
  EXPECT_FALSE(out.jumped);
  // Facing backwards while moving east: negative along the heading.
  EXPECT_LT(m.update(0.31, {0.124, 0.0}, M_PI).speed_mps, -0.3);
  // 0.3 m sideways between two poses: a jump, measured afresh after it.
  out = m.update(0.32, {0.128, 0.3}, 0.0);
  EXPECT_TRUE(out.jumped);
  EXPECT_DOUBLE_EQ(out.speed_mps, 0.0);
  out = m.update(0.33, {0.132, 0.3}, 0.0);
  EXPECT_FALSE(out.jumped);
  EXPECT_NEAR(out.speed_mps, 0.4, 1e-9);
  // A NAV200 correction of 5 mm is no jump (not over kJumpM), a stamp going back restarts.
  EXPECT_FALSE(m.update(0.34, {0.141, 0.3}, 0.0).jumped);
  EXPECT_DOUBLE_EQ(m.update(0.2, {0.141, 0.3}, 0.0).speed_mps, 0.0);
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

/// The point and heading at arc length s along p.
std::pair<Vector2d, double> poseAlong(const Path& p, double s) {
  for (const auto& g : p.segments) {
    if (s <= g.length()) {
      const Vector2d a = g.pointAt(s), b = g.pointAt(s + 1e-4);
      return {a, std::atan2(b.y() - a.y(), b.x() - a.x())};
    }
    s -= g.length();
  }
  return {p.end(), 0.0};
}

/// A robot driving at 0.5 m/s round an obstacle found on its way, `fraction` of the way
/// along the plan's arc round it (margin 3 cm, braking at 1 m/s^2).
struct RoundAnObstacle {
  explicit RoundAnObstacle(double fraction) : rp(options()) {
    rp.setBrakingDeceleration(1.0);
    EXPECT_TRUE(rp.setRoute({0, 0}, {{4, 0}}).ok());
    EXPECT_TRUE(rp.setObstacles({obstacle(0.0)}));
    const Path plan = rp.result().path;
    double arc_start = 0.0;
    const Segment* arc = nullptr;
    for (const auto& g : plan.segments) {
      if (g.type != Segment::Type::kLine) {
        arc = &g;
        break;
      }
      arc_start += g.length();
    }
    EXPECT_NE(arc, nullptr);
    const double s = arc_start + fraction * arc->length();
    for (double d = 0.0; d < s; d += 0.01) {
      const auto pose = poseAlong(plan, d);
      rp.updateRobot(pose.first, pose.second, 0.5);
    }
    std::tie(robot, heading) = poseAlong(plan, s);
    rp.updateRobot(robot, heading, 0.5);
  }
  static PlannerOptions options() {
    PlannerOptions o = defaults();
    o.clearance_margin_m = 0.03;
    return o;
  }
  /// The obstacle, its estimate grown by growth_m.
  static Circle obstacle(double growth_m) { return {{2.0, 0.25}, 0.2 + growth_m}; }
  /// The robot's clearance from the grown obstacle's r_B + r_R now.
  double clearance(double growth_m) const {
    return (robot - obstacle(growth_m).center).norm() - 0.3 - obstacle(growth_m).radius;
  }
  /// The direction the current plan starts in, against the robot's heading (rad).
  double headingJump() const {
    const Path& p = rp.result().path;
    const Vector2d a = p.segments.front().pointAt(0.0), b = p.segments.front().pointAt(1e-3);
    return std::remainder(std::atan2(b.y() - a.y(), b.x() - a.x()) - heading, kTwoPi);
  }

  Replanner rp;
  Vector2d robot;
  double heading = 0.0;
};

TEST(Replanner, AnEstimateThatGrowsUnderTheRobotKeepsThePlanUntilItTouches) {
  for (const double fraction : {0.3, 0.5, 0.7}) {
    SCOPED_TRACE(testing::Message() << "at " << fraction);
    RoundAnObstacle g(fraction);
    // Grown by up to the margin: the arc ahead keeps the clearance the robot has, which is
    // all that a replan from here could keep; kept, also from 3 mm nearer (tracking).
    for (const double growth : {0.01, 0.02, 0.029}) {
      EXPECT_FALSE(g.rp.setObstacles({RoundAnObstacle::obstacle(growth)})) << growth;
      EXPECT_GE(g.rp.result().path.clearance(inflate({RoundAnObstacle::obstacle(growth)}, 0.3),
                                             g.rp.progress()),
                g.clearance(growth) - 1e-9);
    }
    const Vector2d inward = (RoundAnObstacle::obstacle(0).center - g.robot).normalized();
    g.rp.updateRobot(g.robot + 0.003 * inward, g.heading, 0.5);
    EXPECT_FALSE(g.rp.setObstacles({RoundAnObstacle::obstacle(0.029)}));
    // Past the margin, into r_B + r_R: the plan first backs straight out of it. On the
    // boundary exactly, rounding put that start inside as often as not, and the replan
    // failed ("the goal is enclosed").
    g.rp.updateRobot(g.robot, g.heading, 0.5);
    ASSERT_TRUE(g.rp.setObstacles({RoundAnObstacle::obstacle(0.04)}));
    ASSERT_TRUE(g.rp.result().ok()) << g.rp.result().message;
    EXPECT_DOUBLE_EQ(g.rp.leadIn(), 0.0);
    EXPECT_NEAR(std::abs(g.headingJump()), M_PI / 2, 1e-3);
  }
}

TEST(Replanner, AReplanFromInsideTheMarginOfAnObstacleGoesOnRoundItAlongTheHeading) {
  // The estimate grew 2 cm under the robot (kept, above), then a second obstacle blocks
  // the way out: the plan starts along the heading, as far from the first obstacle as the
  // robot is, and round the second with the whole margin. It left the first obstacle's
  // margin straight out from its centre before (90 deg off the heading: a stop and a turn
  // on the spot, and 1.41 x the time limit in a robot.launch Fig. 9 run).
  const Circle blocker{{3.2, -0.1}, 0.1};
  for (const double fraction : {0.3, 0.5, 0.7}) {
    SCOPED_TRACE(testing::Message() << "at " << fraction);
    RoundAnObstacle g(fraction);
    const Circle grown = RoundAnObstacle::obstacle(0.02);
    EXPECT_FALSE(g.rp.setObstacles({grown}));
    ASSERT_TRUE(g.rp.setObstacles({grown, blocker}));
    ASSERT_TRUE(g.rp.result().ok()) << g.rp.result().message;
    EXPECT_NEAR(g.rp.leadIn(), 0.5 * 0.5 / 2.0 + Replanner::kLeadInExtraM, 1e-9);
    EXPECT_NEAR(g.headingJump(), 0.0, 1e-6);
    const Path& p = g.rp.result().path;
    EXPECT_GE(p.clearance(inflate({grown}, 0.3)), g.clearance(0.02) - 0.001 - 1e-9);
    EXPECT_GE(p.clearance(inflate({blocker}, 0.33)), -1e-9);
    EXPECT_LT((p.end() - Vector2d(4, 0)).norm(), 1e-9);
    EXPECT_FALSE(g.rp.setObstacles({grown, blocker}));  // and kept
  }
}

TEST(Replanner, AReplanFromTheEdgeOfTheMarginNeverComesInsideTheContactCircle) {
  // The robot 0.5 mm outside r_B + r_R (the estimate grew 2.95 cm: kept), stopped (no
  // lead-in, which would take the plan out first), then given the goal again early on the
  // arc: the plan goes on round the obstacle. 1 mm inside the robot's distance would be
  // 0.5 mm inside r_B + r_R; it goes round r_B + r_R itself, and is kept.
  for (const double fraction : {0.05, 0.2}) {
    SCOPED_TRACE(testing::Message() << "at " << fraction);
    RoundAnObstacle g(fraction);
    const Circle grown = RoundAnObstacle::obstacle(0.0295);
    ASSERT_NEAR(g.clearance(0.0295), 0.0005, 1e-6);
    EXPECT_FALSE(g.rp.setObstacles({grown}));
    g.rp.updateRobot(g.robot, g.heading, 0.0);
    ASSERT_TRUE(g.rp.setRoute(g.robot, {{4, 0}}).ok()) << g.rp.result().message;
    const Path& p = g.rp.result().path;
    EXPECT_GE(p.clearance(inflate({grown}, 0.3)), -1e-9);
    EXPECT_LT(p.clearance(inflate({grown}, 0.3)), 0.0005 - 1e-4);  // it does go round
    EXPECT_FALSE(g.rp.setObstacles({grown}));
  }
}

TEST(Replanner, ObstacleBehindTheRobotDoesNotReplan) {
  Replanner rp(defaults());
  ASSERT_TRUE(rp.setRoute({0, 0}, {{4, 0}}).ok());
  driveAlong(&rp, {0.0, 0.0}, {3.0, 0.0});
  EXPECT_FALSE(rp.setObstacles({{{1.0, 0.0}, 0.2}}));
}

TEST(Replanner, PassedWaypointsAreNotVisitedAgain) {
  Replanner rp(defaults());
  ASSERT_TRUE(rp.setRoute({0, 0}, {{2, 0}, {2, 2}}).ok());
  driveAlong(&rp, {0.0, 0.0}, {2.0, 0.0});
  driveAlong(&rp, {2.0, 0.0}, {2.0, 0.5});
  ASSERT_EQ(rp.remainingRoute().size(), 1u);
  EXPECT_TRUE(rp.setObstacles({{{2.0, 1.2}, 0.1}}));
  ASSERT_TRUE(rp.hasPlan());
  EXPECT_NEAR((rp.result().path.end() - Vector2d(2, 2)).norm(), 0.0, 1e-12);
  // It went straight on to the goal, not back to (2, 0).
  EXPECT_LT(rp.result().path.length(), 2.5);
}

// The Fig. 7 crash (a nodelet manager's SIGSEGV at the 0.3 m pose jump): a route of laps
// passes each corner once a lap. (1) A position off the plan used to be projected onto
// whichever lap rounding preferred, often the last, so the progress jumped to the end of
// the route and every waypoint counted as passed; (2) an obstacle reported then checked
// the plan's clearance from its very end, where front() of an empty suffix crashed.
TEST(Replanner, LapsAreCountedOneByOneAndTheEndIsSafe) {
  PlannerOptions o = defaults();
  Replanner rp(o);
  const std::vector<Vector2d> lap{{3.8, 1.2}, {3.8, 4.3}, {1.2, 4.3}, {1.2, 1.2}};
  std::vector<Vector2d> route;
  for (int k = 0; k < 7; ++k) route.insert(route.end(), lap.begin(), lap.end());
  ASSERT_TRUE(rp.setRoute({1.2, 1.2}, route).ok());
  const double length = rp.result().path.length();
  ASSERT_NEAR(length, 7 * 2 * (2.6 + 3.1), 1e-9);
  // Along the first leg, then the estimate corrected by 0.3 m / 10 deg at a corner.
  driveAlong(&rp, {1.2, 1.2}, {3.8, 1.2});
  rp.updateRobot({3.5, 1.2});
  rp.updateRobot({3.8 + 0.3, 1.25});
  EXPECT_NEAR(rp.progress(), 2.6 + 0.05, 1e-9);
  EXPECT_EQ(rp.remainingRoute().size(), route.size() - 1);
  // A whole lap, then on to the corner where the route began.
  driveAlong(&rp, {3.8, 1.25}, {3.8, 4.3});
  driveAlong(&rp, {3.8, 4.3}, {1.2, 4.3});
  driveAlong(&rp, {1.2, 4.3}, {1.2, 1.2});
  EXPECT_NEAR(rp.progress(), 2 * (2.6 + 3.1), 1e-9);
  EXPECT_EQ(rp.remainingRoute().size(), route.size() - 4);
  // At the goal: the progress is the whole length, and an obstacle report is safe.
  for (int k = 1; k < 7; ++k) {
    driveAlong(&rp, {1.2, 1.2}, {3.8, 1.2});
    driveAlong(&rp, {3.8, 1.2}, {3.8, 4.3});
    driveAlong(&rp, {3.8, 4.3}, {1.2, 4.3});
    driveAlong(&rp, {1.2, 4.3}, {1.2, 1.2});
  }
  EXPECT_NEAR(rp.progress(), length, 1e-6);
  EXPECT_EQ(rp.remainingRoute().size(), 1u);
  EXPECT_FALSE(rp.setObstacles({{{2.5, 2.75}, 0.2}}));  // inside the loop, off the path
  EXPECT_TRUE(rp.setObstacles({{{1.2, 1.5}, 0.1}}));    // on the goal's doorstep
}

TEST(Path, ClearanceFromAnyArcLengthUpToAndPastTheEnd) {
  Path p;
  p.segments = {Segment::line({0, 0}, {1, 0}), Segment::arc({1, 1}, 1.0, -kPi / 2, kPi / 2),
                Segment::line({2, 1}, {2, 2})};
  const double length = p.length();
  const std::vector<Circle> c{{{3.0, 2.0}, 0.5}};
  // Every segment boundary, exactly and a rounding step either side, and the end.
  for (double s : {0.0, 1.0, std::nextafter(1.0, 0.0), std::nextafter(1.0, 2.0), 1.0 + kPi / 2,
                   length - 1e-12, length, std::nextafter(length, 10.0), length + 1.0}) {
    SCOPED_TRACE(s);
    EXPECT_NEAR(p.clearance(c, s), 0.5, 1e-9);  // (2, 2) is 1 m from the centre
  }
  EXPECT_NEAR(p.clearance({{{0.5, -0.5}, 0.2}}, 0.0), 0.3, 1e-9);
  EXPECT_NEAR(p.clearance({{{0.5, -0.5}, 0.2}}, length), std::hypot(1.5, 2.5) - 0.2, 1e-12);
  EXPECT_TRUE(std::isinf(Path{}.clearance(c, 0.0)));
}

TEST(Path, ProjectionStaysInItsWindow) {
  Path p;
  p.segments = {Segment::line({0, 0}, {4, 0}), Segment::line({4, 0}, {0, 0}),
                Segment::line({0, 0}, {4, 0})};
  EXPECT_NEAR(p.project({1.0, 0.1}, 0.0, 2.0), 1.0, 1e-12);
  EXPECT_NEAR(p.project({1.0, 0.1}, 2.0, 8.0), 7.0, 1e-12);  // the way back
  EXPECT_NEAR(p.project({3.0, 0.1}, 0.0, 2.0), 2.0, 1e-12);  // clamped to the window
  EXPECT_NEAR(p.project({3.0, 0.1}, 9.0), 11.0, 1e-12);      // the third pass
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
