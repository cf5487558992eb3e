#include "nav_sim/scenario_judge.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nav_sim {
namespace {

using Eigen::Vector2d;

/// Points from a to b at most 2 cm apart (a /plan).
std::vector<Vector2d> line(const Vector2d& a, const Vector2d& b) {
  std::vector<Vector2d> out;
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.02));
  for (int i = 0; i <= n; ++i) out.emplace_back(a + (b - a) * i / n);
  return out;
}

JudgeOptions options() {
  JudgeOptions o;
  o.timeout_s = 100.0;
  return o;
}

/// Drives from a to b at 0.5 m/s, poses at 100 Hz; returns the verdict if the run ended.
std::optional<Verdict> drive(ScenarioJudge* judge, double* t, const Vector2d& a,
                             const Vector2d& b) {
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.005));
  for (int i = 1; i <= n; ++i) {
    *t += 0.01;
    if (auto v = judge->onTruth(*t, a + (b - a) * i / n, 0.5)) return v;
  }
  return std::nullopt;
}

std::optional<Verdict> stand(ScenarioJudge* judge, double* t, const Vector2d& p, double for_s) {
  for (double end = *t + for_s; *t < end;) {
    *t += 0.01;
    if (auto v = judge->onTruth(*t, p, 0.0)) return v;
  }
  return std::nullopt;
}

TEST(ScenarioJudge, ReachedAfterSettlingAtTheGoal) {
  ScenarioJudge judge({{2.0, 0.0}}, options());
  double t = 0.0;
  judge.onPlan(t, line({0, 0}, {2, 0}));
  EXPECT_NEAR(judge.distanceToGo(), 2.0, 1e-9);
  ASSERT_FALSE(drive(&judge, &t, {0, 0}, {1.995, 0}));
  EXPECT_NEAR(judge.distanceToGo(), 0.005, 1e-9);
  const double stopped = t + 0.01;
  const auto v = stand(&judge, &t, {1.995, 0}, 1.0);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->reached);
  EXPECT_EQ(v->reason, "reached");
  EXPECT_NEAR(v->t_s, stopped, 1e-9);
  EXPECT_NEAR(t - stopped, 0.2, 0.011);  // settle_s
  // Over: the same verdict from then on.
  EXPECT_TRUE(judge.onTruth(t + 50.0, {5, 5}, 1.0)->reached);
}

TEST(ScenarioJudge, LapsCountWaypointsInOrderAndTheGoalOnlyAfterThem) {
  // Two laps of a square that ends where it began.
  const std::vector<Vector2d> lap{{2, 0}, {2, 2}, {0, 2}, {0, 0}};
  std::vector<Vector2d> route = lap;
  route.insert(route.end(), lap.begin(), lap.end());
  ScenarioJudge judge(route, options());
  std::vector<Vector2d> plan;
  Vector2d from(0, 0);
  for (const auto& w : route) {
    auto leg = line(from, w);
    plan.insert(plan.end(), leg.begin() + (plan.empty() ? 0 : 1), leg.end());
    from = w;
  }
  double t = 0.0;
  judge.onPlan(t, plan);
  EXPECT_NEAR(judge.distanceToGo(), 16.0, 1e-9);
  for (int k = 0; k < 4; ++k)
    ASSERT_FALSE(drive(&judge, &t, k ? lap[k - 1] : Vector2d(0, 0), lap[k]));
  // At the start point after one lap: not the goal yet (waypoints of lap 2 are left),
  // and the distance is counted on this lap, not the last.
  EXPECT_NEAR(judge.distanceToGo(), 8.0, 1e-9);
  EXPECT_EQ(judge.waypointsPassed(), 4u);
  EXPECT_FALSE(stand(&judge, &t, {0, 0}, 1.0));
  for (int k = 0; k < 4; ++k)
    ASSERT_FALSE(drive(&judge, &t, k ? lap[k - 1] : Vector2d(0, 0), lap[k]));
  const auto v = stand(&judge, &t, {0, 0}, 1.0);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->reached);
}

TEST(ScenarioJudge, AWaypointOnThePlanCountsWhenDrivenPastEvenWide) {
  // The plan turns at (2, 0); the robot cuts the corner, never nearer to it than 0.4 m
  // (the paper's controller swings wide at sharp turns), but drives the plan to its end.
  ScenarioJudge judge({{2.0, 0.0}, {2.0, 2.0}}, options());
  std::vector<Vector2d> plan = line({0, 0}, {2, 0});
  const auto up = line({2, 0}, {2, 2});
  plan.insert(plan.end(), up.begin() + 1, up.end());
  double t = 0.0;
  judge.onPlan(t, plan);
  ASSERT_FALSE(drive(&judge, &t, {0, 0}, {1.6, 0}));
  EXPECT_EQ(judge.waypointsPassed(), 0u);
  ASSERT_FALSE(drive(&judge, &t, {1.6, 0}, {1.75, 0.35}));  // nearer the leg after it
  EXPECT_EQ(judge.waypointsPassed(), 1u);
  ASSERT_FALSE(drive(&judge, &t, {1.75, 0.35}, {2.0, 0.45}));
  ASSERT_FALSE(drive(&judge, &t, {2.0, 0.45}, {2.0, 1.995}));
  const auto v = stand(&judge, &t, {2.0, 1.995}, 1.0);
  ASSERT_TRUE(v);
  EXPECT_TRUE(v->reached) << v->reason;
}

TEST(ScenarioJudge, NoPlanEndsTheRunAfterItsTimeout) {
  ScenarioJudge judge({{2.0, 0.0}}, options());
  double t = 0.0;
  judge.onPlan(t, line({0, 0}, {2, 0}));
  ASSERT_FALSE(drive(&judge, &t, {0, 0}, {1, 0}));
  judge.onPlan(t, {});  // the planner found no path
  ASSERT_FALSE(stand(&judge, &t, {1, 0}, 4.9));
  const auto v = stand(&judge, &t, {1, 0}, 0.2);
  ASSERT_TRUE(v);
  EXPECT_FALSE(v->reached);
  EXPECT_EQ(v->reason.rfind("no plan:", 0), 0u) << v->reason;
}

TEST(ScenarioJudge, APlanBackInTimeKeepsTheRunGoing) {
  ScenarioJudge judge({{2.0, 0.0}}, options());
  double t = 0.0;
  judge.onPlan(t, {});
  ASSERT_FALSE(stand(&judge, &t, {0, 0}, 4.0));
  judge.onPlan(t, line({0, 0}, {2, 0}));
  ASSERT_FALSE(stand(&judge, &t, {0, 0}, 10.0));
}

TEST(ScenarioJudge, StandingStillWithAPlanIsStoppedShort) {
  ScenarioJudge judge({{2.0, 0.0}}, options());
  double t = 0.0;
  // Standing before the first plan (not localized yet) is not a stall.
  ASSERT_FALSE(stand(&judge, &t, {0, 0}, 30.0));
  judge.onPlan(t, line({0, 0}, {2, 0}));
  ASSERT_FALSE(drive(&judge, &t, {0, 0}, {1.97, 0}));  // 3 cm short: outside the tolerance
  ASSERT_FALSE(stand(&judge, &t, {1.97, 0}, 19.9));
  const auto v = stand(&judge, &t, {1.97, 0}, 0.2);
  ASSERT_TRUE(v);
  EXPECT_FALSE(v->reached);
  EXPECT_EQ(v->reason.rfind("stopped short:", 0), 0u) << v->reason;
  EXPECT_NE(v->reason.find("0.030 m from the goal"), std::string::npos) << v->reason;
}

TEST(ScenarioJudge, TimeLimitNamesTheWaypointNeverPassed) {
  JudgeOptions o = options();
  o.stall_timeout_s = 1e5;
  ScenarioJudge judge({{1.0, 1.0}, {2.0, 0.0}}, o);
  double t = 0.0;
  judge.onPlan(t, line({0, 0}, {2, 0}));  // a plan that cuts the corner
  ASSERT_FALSE(drive(&judge, &t, {0, 0}, {2, 0}));
  const auto v = stand(&judge, &t, {2, 0}, 200.0);
  ASSERT_TRUE(v);
  EXPECT_FALSE(v->reached);
  EXPECT_NEAR(v->t_s, 100.0, 0.011);
  EXPECT_NE(v->reason.find("time limit"), std::string::npos) << v->reason;
  EXPECT_NE(v->reason.find("waypoint 1 of 2 (1.00, 1.00) never passed"), std::string::npos)
      << v->reason;
}

TEST(ScenarioJudge, OptionsAreChecked) {
  JudgeOptions o;
  o.stall_timeout_s = 0.0;
  EXPECT_THROW(ScenarioJudge({{1, 0}}, o), std::invalid_argument);
  EXPECT_THROW(ScenarioJudge({}, JudgeOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace nav_sim
