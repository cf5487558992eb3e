#include "nav_tangent/planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "brute_force_reference.h"
#include "slow_reference.h"

namespace nav_tangent {
namespace {

using Eigen::Vector2d;

PlannerOptions options(Method method = Method::kExact, double robot_radius = 0.30) {
  PlannerOptions o;
  o.method = method;
  o.robot_radius_m = robot_radius;
  return o;
}

/// Every sampled point of the path is outside every collision circle (to 1e-9 m), and the
/// samples are at most `spacing` apart.
void expectCollisionFree(const Path& path, const std::vector<Circle>& circles) {
  EXPECT_GE(path.clearance(circles), -1e-9);
  const auto pts = path.sample(0.01);
  for (size_t i = 1; i < pts.size(); ++i) {
    ASSERT_LE((pts[i] - pts[i - 1]).norm(), 0.01 + 1e-12);
  }
  for (const auto& p : pts) {
    for (const auto& c : circles) ASSERT_GE((p - c.center).norm(), c.radius - 1e-9);
  }
}

/// The segments join up: each starts where the previous ended.
void expectContinuous(const Path& path, const Vector2d& start, const Vector2d& goal) {
  ASSERT_FALSE(path.empty());
  EXPECT_NEAR((path.start() - start).norm(), 0.0, 1e-9);
  EXPECT_NEAR((path.end() - goal).norm(), 0.0, 1e-9);
  for (size_t i = 1; i < path.segments.size(); ++i) {
    EXPECT_NEAR((path.segments[i].start - path.segments[i - 1].end).norm(), 0.0, 1e-9);
  }
}

/// A random world for the planner comparisons: 2 to 10 collision circles in a 6 m square
/// with radii 0.1 to 0.8 m (overlapping ones included), the start near the left edge and
/// the goal near the right one (so the path has circles to go round), both outside them.
struct RandomWorld {
  Vector2d start, goal;
  std::vector<Circle> circles;
};

std::vector<RandomWorld> randomWorlds(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 6.0);
  std::uniform_real_distribution<double> rad(0.1, 0.8);
  std::uniform_real_distribution<double> edge(0.0, 0.8);
  std::uniform_int_distribution<int> how_many(2, 10);
  std::vector<RandomWorld> worlds;
  while (static_cast<int>(worlds.size()) < count) {
    RandomWorld w;
    const int n = how_many(rng);
    for (int i = 0; i < n; ++i) w.circles.push_back(Circle{{pos(rng), pos(rng)}, rad(rng)});
    w.start = Vector2d(edge(rng), pos(rng));
    w.goal = Vector2d(6.0 - edge(rng), pos(rng));
    bool inside = false;
    for (const auto& c : w.circles) {
      inside |= (w.start - c.center).norm() < c.radius + 1e-6 ||
                (w.goal - c.center).norm() < c.radius + 1e-6;
    }
    if (!inside) worlds.push_back(std::move(w));
  }
  return worlds;
}

TEST(ExactPlanner, StraightWhenNothingBlocks) {
  const auto r = planExact({0, 0}, {3, 4}, {Circle{{5, 0}, 1.0}}, 1e-9);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.path.segments.size(), 1u);
  EXPECT_NEAR(r.path.length(), 5.0, 1e-12);
}

TEST(ExactPlanner, OneCircleClosedForm) {
  // L = sqrt(d_r^2 - r^2) + sqrt(d_g^2 - r^2) + r dphi,
  // dphi = angle RCG - acos(r/d_r) - acos(r/d_g).
  const Circle c{{0.0, 0.0}, 1.0};
  for (const auto& [R, G] : std::vector<std::pair<Vector2d, Vector2d>>{
           {{-3.0, 0.2}, {2.5, -0.1}}, {{-2.0, -1.5}, {1.2, 2.0}}, {{0.0, -1.0}, {0.0, 4.0}}}) {
    const double d_r = (R - c.center).norm();
    const double d_g = (G - c.center).norm();
    const double angle = std::acos((R - c.center).normalized().dot((G - c.center).normalized()));
    const double dphi = angle - std::acos(c.radius / d_r) - std::acos(c.radius / d_g);
    ASSERT_GT(dphi, 0.0);
    const double expected = std::sqrt(d_r * d_r - 1.0) + std::sqrt(d_g * d_g - 1.0) + dphi;
    const auto r = planExact(R, G, {c}, 1e-9);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NEAR(r.path.length(), expected, 1e-9);
    expectContinuous(r.path, R, G);
    expectCollisionFree(r.path, {c});
  }
}

TEST(ExactPlanner, PaperFig9GoesAroundBothObstacles) {
  const Planner planner(options());
  const std::vector<Circle> obstacles{{{2.10, 3.45}, 0.20}, {{2.80, 2.25}, 0.20}};
  const Vector2d start(2.55, 0.95), goal(2.30, 4.40);
  const auto r = planner.plan(start, {goal}, obstacles);
  ASSERT_TRUE(r.ok()) << r.message;
  const auto circles = inflate(obstacles, 0.30);
  expectContinuous(r.path, start, goal);
  expectCollisionFree(r.path, circles);
  // Both obstacles block the straight line, so the path is longer than it but touches
  // both collision circles (clearance 0 at the arcs).
  EXPECT_GT(r.path.length(), (goal - start).norm() + 1e-3);
  EXPECT_NEAR(r.path.clearance(circles), 0.0, 1e-9);
  const double slow = testing::slowShortestPath(start, goal, circles, 360);
  EXPECT_LE(r.path.length(), slow + 1e-9);
  EXPECT_GE(r.path.length(), slow * (1.0 - 1e-4));
}

TEST(ExactPlanner, MatchesSlowReferenceOnRandomWorlds) {
  const unsigned seed = 20261213;
  std::cout << "seed " << seed << std::endl;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 6.0);
  std::uniform_real_distribution<double> rad(0.1, 0.7);
  int compared = 0;
  int unreachable = 0;
  for (int world = 0; world < 40; ++world) {
    std::vector<Circle> circles;
    circles.reserve(6);
    for (int i = 0; i < 6; ++i) circles.push_back(Circle{{pos(rng), pos(rng)}, rad(rng)});
    const Vector2d start(pos(rng), pos(rng)), goal(pos(rng), pos(rng));
    bool inside = false;
    for (const auto& c : circles) {
      inside |= (start - c.center).norm() < c.radius || (goal - c.center).norm() < c.radius;
    }
    if (inside) continue;
    const auto r = planExact(start, goal, circles, 1e-9);
    const double slow = testing::slowShortestPath(start, goal, circles, 180);
    SCOPED_TRACE("world " + std::to_string(world));
    if (!r.ok()) {
      // Only when the slow method finds no path either.
      EXPECT_EQ(r.status, PlanStatus::kUnreachable);
      EXPECT_FALSE(std::isfinite(slow)) << "slow reference found " << slow;
      ++unreachable;
      continue;
    }
    ASSERT_TRUE(std::isfinite(slow));
    expectContinuous(r.path, start, goal);
    expectCollisionFree(r.path, circles);
    // Never longer than a collision-free upper bound, and within its convergence margin.
    EXPECT_LE(r.path.length(), slow + 1e-9);
    EXPECT_GE(r.path.length(), slow - 5e-4 * slow - 1e-9);
    ++compared;
  }
  std::cout << compared << " worlds compared, " << unreachable << " unreachable" << std::endl;
  EXPECT_GE(compared, 20);
}

// SPEC: the exact planner's length within 1e-6 m of the true shortest path. The reference
// tries every sequence of wrapped circles in closed form (brute_force_reference.h), pruned
// by the polygon method's upper bound (slow_reference.h), both independent of the planner.
TEST(ExactPlanner, MatchesTheBruteForceOptimumTo1e6OnRandomWorlds) {
  const unsigned seed = 20261217;
  std::cout << "seed " << seed << std::endl;
  int compared = 0;
  int unreachable = 0;
  int wrapping_two_or_more = 0;
  long long tried = 0;
  double largest_difference = 0.0;
  const auto worlds = randomWorlds(seed, 200);
  for (size_t k = 0; k < worlds.size(); ++k) {
    const auto& w = worlds[k];
    SCOPED_TRACE("world " + std::to_string(k));
    const double bound = testing::slowShortestPath(w.start, w.goal, w.circles, 90);
    testing::BruteForceShortestPath brute(w.start, w.goal, w.circles,
                                          std::isfinite(bound) ? bound + 1e-9 : bound);
    const double optimum = brute.solve();
    tried += brute.tried();
    const auto r = planExact(w.start, w.goal, w.circles, 1e-9);
    if (!r.ok()) {
      EXPECT_EQ(r.status, PlanStatus::kUnreachable) << r.message;
      EXPECT_FALSE(std::isfinite(optimum)) << "a path of " << optimum << " m exists";
      ++unreachable;
      continue;
    }
    ASSERT_TRUE(std::isfinite(optimum)) << "planner found " << r.path.length() << " m";
    expectContinuous(r.path, w.start, w.goal);
    expectCollisionFree(r.path, w.circles);
    EXPECT_NEAR(r.path.length(), optimum, 1e-6) << brute.sequence().size() << " circles wrapped";
    largest_difference = std::max(largest_difference, std::abs(r.path.length() - optimum));
    wrapping_two_or_more += brute.sequence().size() >= 2 ? 1 : 0;
    ++compared;
  }
  std::cout << compared << " worlds compared (" << wrapping_two_or_more
            << " wrapping two circles or more), " << unreachable << " unreachable, " << tried
            << " partial paths tried, largest difference " << largest_difference << " m"
            << std::endl;
  EXPECT_GE(compared, 150);
  EXPECT_GE(wrapping_two_or_more, 30);
}

TEST(ExactPlanner, OverlappingCirclesActAsOneObstacle) {
  // Two overlapping circles across the straight line: the path may not cut through the
  // lens where they overlap, nor run along an arc inside the other circle.
  const std::vector<Circle> circles{{{0.0, -0.4}, 0.6}, {{0.0, 0.4}, 0.6}};
  const Vector2d start(-2.0, 0.1), goal(2.0, -0.1);
  const auto r = planExact(start, goal, circles, 1e-9);
  ASSERT_TRUE(r.ok()) << r.message;
  expectContinuous(r.path, start, goal);
  expectCollisionFree(r.path, circles);
  const double slow = testing::slowShortestPath(start, goal, circles, 360);
  EXPECT_LE(r.path.length(), slow + 1e-9);
  EXPECT_GE(r.path.length(), slow * (1.0 - 2e-4));
}

TEST(ExactPlanner, Enclosed_goalIsUnreachable) {
  // Eight overlapping circles in a ring around the goal.
  std::vector<Circle> ring;
  for (int k = 0; k < 8; ++k) {
    const double a = kTwoPi * k / 8;
    ring.push_back(Circle{{2.0 * std::cos(a), 2.0 * std::sin(a)}, 1.0});
  }
  const auto r = planExact({5.0, 0.3}, {0.0, 0.0}, ring, 1e-9);
  EXPECT_EQ(r.status, PlanStatus::kUnreachable);
  EXPECT_TRUE(r.path.empty());
  // Opening a gap (one circle removed) makes it reachable, through the gap.
  ring.erase(ring.begin());
  const auto open = planExact({5.0, 0.3}, {0.0, 0.0}, ring, 1e-9);
  ASSERT_TRUE(open.ok());
  expectCollisionFree(open.path, ring);
}

TEST(Planner, RejectsBadInputWithAReason) {
  const Planner planner(options());
  const std::vector<Circle> obstacle{{{1.0, 0.0}, 0.2}};
  const double nan = std::nan("");
  EXPECT_EQ(planner.plan({nan, 0}, {{2, 0}}, {}).status, PlanStatus::kInvalidInput);
  EXPECT_EQ(planner.plan({0, 0}, {{2, INFINITY}}, {}).status, PlanStatus::kInvalidInput);
  EXPECT_EQ(planner.plan({0, 0}, {}, {}).status, PlanStatus::kInvalidInput);
  EXPECT_EQ(planner.plan({0, 0}, {{2, 0}}, {{{1, 0}, 0.0}}).status, PlanStatus::kInvalidInput);
  EXPECT_EQ(planner.plan({0, 0}, {{2, 0}}, {{{1, 0}, -1.0}}).status, PlanStatus::kInvalidInput);
  // Inflated radius 0.5: a start at 0.45 from the centre is inside, 0.55 is not.
  const auto in = planner.plan({1.45, 0.0}, {{3, 0}}, obstacle);
  EXPECT_EQ(in.status, PlanStatus::kStartInObstacle);
  EXPECT_NE(in.message.find("inside obstacle 0"), std::string::npos) << in.message;
  EXPECT_TRUE(planner.plan({1.55, 0.0}, {{3, 0}}, obstacle).ok());
  const auto goal_in = planner.plan({-1, 0}, {{1.0, 0.49}}, obstacle);
  EXPECT_EQ(goal_in.status, PlanStatus::kGoalInObstacle);
  EXPECT_TRUE(goal_in.path.empty());
  const auto waypoint_in = planner.plan({-1, 0}, {{1.0, 0.3}, {3, 3}}, obstacle);
  EXPECT_EQ(waypoint_in.status, PlanStatus::kGoalInObstacle);
  EXPECT_NE(waypoint_in.message.find("waypoint 0"), std::string::npos);
  EXPECT_STREQ(toString(PlanStatus::kUnreachable), "TANGENT_UNREACHABLE");
}

TEST(Planner, DuplicateObstaclesCountOnce) {
  const Planner planner(options());
  const std::vector<Circle> once{{{2.0, 0.05}, 0.2}};
  const std::vector<Circle> twice{{{2.0, 0.05}, 0.2}, {{2.0, 0.05}, 0.2}};
  const auto a = planner.plan({0, 0}, {{4, 0}}, once);
  const auto b = planner.plan({0, 0}, {{4, 0}}, twice);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_NEAR(a.path.length(), b.path.length(), 1e-12);
}

TEST(Planner, StartJustInsideIsMovedOutWithinTolerance) {
  PlannerOptions o = options();
  o.start_inside_tolerance_m = 0.05;
  const Planner planner(o);
  const std::vector<Circle> obstacle{{{1.0, 0.0}, 0.2}};
  // 0.03 m inside the collision circle: allowed, the path starts with the way out.
  const auto r = planner.plan({1.0, -0.47}, {{1.0, -2.0}}, obstacle);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.path.length(), 1.53, 1e-9);
  // 0.06 m inside: refused.
  EXPECT_EQ(planner.plan({1.0, -0.44}, {{1.0, -2.0}}, obstacle).status,
            PlanStatus::kStartInObstacle);
}

TEST(Planner, OptionsAreValidated) {
  PlannerOptions o = options();
  EXPECT_NO_THROW(Planner{o});
  o.robot_radius_m = 0.0;
  EXPECT_THROW(Planner{o}, ConfigError);
  EXPECT_THROW(Planner{PlannerOptions{}}, ConfigError);  // no robot radius: the world's
  o = options();
  o.clearance_margin_m = -0.1;
  EXPECT_THROW(Planner{o}, ConfigError);
  o = options();
  o.tolerance_m = std::nan("");
  EXPECT_THROW(Planner{o}, ConfigError);
}

TEST(Planner, RoutePlansLegByLeg) {
  // Paper Fig. 8: no obstacle, 1 -> 2 -> 3: two straight legs.
  const Planner planner(options());
  const Vector2d p1(1.80, 3.60), p2(2.35, 1.15), p3(2.70, 4.25);
  const auto r = planner.plan(p1, {p2, p3}, {});
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.path.segments.size(), 2u);
  EXPECT_NEAR(r.path.length(), (p2 - p1).norm() + (p3 - p2).norm(), 1e-12);
  ASSERT_EQ(r.waypoint_s_m.size(), 2u);
  EXPECT_NEAR(r.waypoint_s_m[0], (p2 - p1).norm(), 1e-12);
}

TEST(Planner, RoomWallsAreRespected) {
  PlannerOptions o = options();
  o.room_xmin_ymin_xmax_ymax = std::array<double, 4>{0.0, 0.0, 5.0, 5.5};
  const Planner planner(o);
  EXPECT_TRUE(planner.plan({1, 1}, {{4, 4}}, {}).ok());
  // The only way round this obstacle is along the wall: too close.
  const auto r = planner.plan({0.5, 2.0}, {{0.5, 4.0}}, {{{0.75, 3.0}, 0.2}});
  EXPECT_EQ(r.status, PlanStatus::kLeavesRoom);
}

TEST(PaperPlanner, StraightOrCornerAroundTheFirstObstacle) {
  const Circle c{{0.0, 0.0}, 1.0};
  EXPECT_NEAR(planPaper({-3, 2}, {3, 2}, {c}, 1e-9, 10).path.length(), 6.0, 1e-12);
  // Symmetric case: R = (-3, 0), G = (3, 0). The tangents from R and G meet above and
  // below the circle at (0, +-h) with h = 3 tan(asin(1/3)) ... = 3 / sqrt(8).
  const auto r = planPaper({-3, 0}, {3, 0}, {c}, 1e-9, 10);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.path.segments.size(), 2u);
  const Vector2d corner = r.path.segments[0].end;
  EXPECT_NEAR(corner.x(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(corner.y()), 3.0 / std::sqrt(8.0), 1e-9);
  expectCollisionFree(r.path, {c});
  // Longer than the exact path around the same circle.
  EXPECT_GT(r.path.length(), planExact({-3, 0}, {3, 0}, {c}, 1e-9).path.length());
}

TEST(PaperPlanner, Fig9NeverShorterThanExact) {
  const std::vector<Circle> circles = inflate({{{2.10, 3.45}, 0.20}, {{2.80, 2.25}, 0.20}}, 0.30);
  const Vector2d start(2.55, 0.95), goal(2.30, 4.40);
  const auto paper = planPaper(start, goal, circles, 1e-9, 64);
  const auto exact = planExact(start, goal, circles, 1e-9);
  ASSERT_TRUE(paper.ok()) << paper.message;
  ASSERT_TRUE(exact.ok());
  expectContinuous(paper.path, start, goal);
  expectCollisionFree(paper.path, circles);
  EXPECT_GE(paper.path.length(), exact.path.length() - 1e-12);
  // Two corners: one for each obstacle, the near one first.
  EXPECT_EQ(paper.path.segments.size(), 3u);
}

// The paper's method on the same kind of random worlds: a path whenever it returns one is
// continuous and collision-free and never shorter than the exact optimum; when it finds no
// corner it says so with its tag, and it never claims a path where none exists.
TEST(PaperPlanner, RandomWorldsValidNeverShorterAndFailureTagged) {
  const unsigned seed = 20261218;
  std::cout << "seed " << seed << std::endl;
  int planned = 0;
  int failed = 0;
  int longer = 0;
  const auto worlds = randomWorlds(seed, 200);
  for (size_t k = 0; k < worlds.size(); ++k) {
    const auto& w = worlds[k];
    SCOPED_TRACE("world " + std::to_string(k));
    const auto exact = planExact(w.start, w.goal, w.circles, 1e-9);
    const auto paper = planPaper(w.start, w.goal, w.circles, 1e-9, 64);
    if (!paper.ok()) {
      EXPECT_EQ(paper.status, PlanStatus::kNoCorner);
      EXPECT_STREQ(toString(paper.status), "TANGENT_NO_CORNER");
      EXPECT_NE(paper.message.find("no admissible corner route around obstacle"), std::string::npos)
          << paper.message;
      ++failed;
      continue;
    }
    ASSERT_TRUE(exact.ok()) << "paper method found a path where none exists";
    expectContinuous(paper.path, w.start, w.goal);
    expectCollisionFree(paper.path, w.circles);
    EXPECT_GE(paper.path.length(), exact.path.length() - 1e-9);
    longer += paper.path.length() > exact.path.length() + 1e-6 ? 1 : 0;
    ++planned;
  }
  std::cout << planned << " planned (" << longer << " longer than exact), " << failed
            << " without a corner" << std::endl;
  EXPECT_GE(planned, 150);
  EXPECT_GE(longer, 30);  // corners instead of arcs: the paper's path is longer when it bends
}

TEST(PaperPlanner, EnclosedGoalIsNoCornerWithTheBlockingObstacle) {
  // A ring of overlapping circles round the goal: no corner of the ring's first circle is
  // outside the others, so the method stops and names the obstacle.
  std::vector<Circle> ring;
  for (int k = 0; k < 8; ++k) {
    const double a = kTwoPi * k / 8;
    ring.push_back(Circle{{3.0 + 1.0 * std::cos(a), 3.0 + 1.0 * std::sin(a)}, 0.5});
  }
  const auto r = planPaper({0.0, 3.0}, {3.0, 3.0}, ring, 1e-9, 64);
  EXPECT_EQ(r.status, PlanStatus::kNoCorner);
  EXPECT_NE(r.message.find("around obstacle"), std::string::npos) << r.message;
  EXPECT_EQ(planExact({0.0, 3.0}, {3.0, 3.0}, ring, 1e-9).status, PlanStatus::kUnreachable);
}

}  // namespace
}  // namespace nav_tangent
