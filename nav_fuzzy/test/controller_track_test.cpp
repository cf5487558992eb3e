#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "controller_test_support.h"
#include "nav_fuzzy/controller.h"

// The track mode (the default): speed profile, corners, pose jumps, replans.
namespace nav_fuzzy::testing {
namespace {

TEST_F(ControllerTest, TrackRunsALineAtTheLimit) {
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  const auto path = sampled({{0, 0}, {3, 0}}, 0.02);
  const TrackRun run = driveTrack(controller, path, Pose2{0, 0, 0}, 30.0);
  report("line", run);
  ASSERT_TRUE(run.reached);
  EXPECT_LE(run.final_error_m, 0.02);
  EXPECT_LE(run.cross_track_max_m, 0.002);
  EXPECT_LE(run.time_s, 1.10 * run.limit_s);
  expectWithinLimits(run, o);
}

TEST_F(ControllerTest, TrackFollowsLineArcLineWithinTwoCentimetres) {
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  const auto path = lineArcLine();
  const TrackRun run = driveTrack(controller, path, Pose2{0, 0, 0}, 30.0);
  report("line-arc-line", run);
  ASSERT_TRUE(run.reached);
  EXPECT_LE(run.final_error_m, 0.02);
  EXPECT_LE(run.cross_track_max_m, 0.02);
  EXPECT_LE(run.time_s, 1.10 * run.limit_s);
  expectWithinLimits(run, o);
}

TEST_F(ControllerTest, TrackFollowsAnSBendAroundTwoCircles) {
  using nav_tangent::Segment;
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  const auto path = planOf(
      {Segment::line({0, 0}, {1, 0}), Segment::arc({1, 0.6}, 0.6, -M_PI / 2, M_PI / 2),
       Segment::arc({2.2, 0.6}, 0.6, M_PI, -M_PI / 2), Segment::line({2.2, 1.2}, {3.2, 1.2})});
  const TrackRun run = driveTrack(controller, path, Pose2{0, 0, 0}, 30.0);
  report("S-bend", run);
  ASSERT_TRUE(run.reached);
  EXPECT_LE(run.final_error_m, 0.02);
  EXPECT_LE(run.cross_track_max_m, 0.02);
  EXPECT_LE(run.time_s, 1.10 * run.limit_s);
  expectWithinLimits(run, o);
}

TEST_F(ControllerTest, TrackStopsAndTurnsOnTheSpotAtA170DegreeCorner) {
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  const double a = 170.0 * M_PI / 180.0;
  const auto path =
      sampled({{0, 0}, {2, 0}, {2 - 1.5 * std::cos(M_PI - a), 1.5 * std::sin(a)}}, 0.02);
  const TrackRun run = driveTrack(controller, path, Pose2{0, 0, 0}, 30.0);
  report("170 deg corner", run);
  ASSERT_TRUE(run.reached);
  EXPECT_LE(run.final_error_m, 0.02);
  EXPECT_LE(run.cross_track_max_m, 0.02);
  EXPECT_LE(run.time_s, 1.10 * run.limit_s);
  expectWithinLimits(run, o);
}

TEST_F(ControllerTest, TrackSpeedsUpAfterACornerWhenTheTurnMovesThePoseBack) {
  // robot.launch's Fig. 8 at its 158 deg waypoint: during the turn on the spot the NAV200's
  // poses move the estimate 9 mm back along the way in. The projection then stayed on the
  // way in, at the corner, where the profile's speed is the stop's 0: the robot crept at
  // 2 cm/s for a second before its progress moved (1.10 x the limit). Past a corner it has
  // turned at, the profile's stop there no longer holds it back.
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  const double a = 158.0 * M_PI / 180.0;
  const auto path = sampled({{0, 0}, {2, 0}, {2 + 1.5 * std::cos(a), 1.5 * std::sin(a)}}, 0.02);
  const PoseSeen shifted = [](const Pose2& p, double) {
    return std::abs(p.yaw_rad) > 0.3 ? Pose2{p.x_m - 0.0089, p.y_m - 0.0063, p.yaw_rad} : p;
  };
  const TrackRun run = driveTrack(controller, path, Pose2{0, 0, 0}, 30.0, shifted);
  report("158 deg corner, pose moved back in the turn", run);
  ASSERT_TRUE(run.reached);
  EXPECT_LE(run.final_error_m, 0.02);
  EXPECT_LE(run.cross_track_max_m, 0.02);
  EXPECT_LE(run.time_s, 1.05 * run.limit_s);
  expectWithinLimits(run, o);
}

TEST_F(ControllerTest, TrackGoesBackToTheCornerAfterAPoseJumpBackAlongThePlan) {
  // Fig. 7's wheel slip: the true pose jumps 0.3 m back along the plan and 10 deg, as
  // the robot turns at a 90 deg corner (seeds 1-3 and 5 once the robot was faster) or
  // drives between corners (seed 4). The progress along the plan only moved forward: the
  // robot finished its turn 0.3 m short of the corner and drove off beside the plan
  // (0.24 m off). Now the progress is put back where the robot is (Controller::rejoin).
  const auto o = paperRobot(ControllerMode::kTrack);
  const Vector2d corner(2, 0);
  const auto path = sampled({{0, 0}, corner, {2, 2}}, 0.02);
  for (const bool in_the_turn : {true, false}) {
    Controller controller(*table_, o);
    bool jumped = false;
    size_t steps = 0, jump_step = 0;
    Pose2 q;
    const Disturb slip = [&](Pose2* p) {
      if (!jumped && (in_the_turn ? p->yaw_rad > 0.3 : p->x_m > 1.0)) {
        p->x_m -= 0.3;
        p->yaw_rad += 10.0 * M_PI / 180.0;
        jumped = true;
        jump_step = steps;
        q = *p;
      }
      ++steps;
    };
    // The localizer finds the jump 0.38 s later (the scenario's Fig. 7); until then it
    // runs on from the old pose by odometry.
    int since = 0;
    const PoseSeen late = [&](const Pose2& p, double) {
      if (!jumped || since++ >= 38) return p;
      const double a = -10.0 * M_PI / 180.0;
      const double dx = p.x_m - q.x_m, dy = p.y_m - q.y_m;
      return Pose2{q.x_m + 0.3 + std::cos(a) * dx - std::sin(a) * dy,
                   q.y_m + std::sin(a) * dx + std::cos(a) * dy, p.yaw_rad + a};
    };
    const TrackRun run = driveTrack(controller, path, Pose2{0, 0, 0}, 30.0, late, slip);
    double off_plan = 0, closest = 1e9, off_later = 0;
    for (size_t k = jump_step; jumped && k < run.trail.size(); ++k) {
      const double off = distanceTo(path, run.trail[k]);
      off_plan = std::max(off_plan, off);
      if (k > jump_step + 200) off_later = std::max(off_later, off);  // 2 s after the jump
      closest = std::min(closest, (run.trail[k] - corner).norm());
    }
    SCOPED_TRACE(in_the_turn ? "jump in the turn" : "jump between corners");
    std::cout << (in_the_turn ? "jump in the turn" : "jump between corners") << ": off the plan "
              << off_plan * 1000 << " mm, 2 s later " << off_later * 1000 << " mm" << std::endl;
    ASSERT_TRUE(jumped);
    EXPECT_TRUE(run.reached);
    EXPECT_EQ(controller.rejoins(), 1);
    EXPECT_LT(closest, 0.01);  // back to the corner, and the turn there
    // Between corners the robot drives 0.38 s on the old pose, 10 deg off the plan (0.19 m
    // at 0.5 m/s: 33 mm), then back onto it without swinging over (17 mm before the
    // steering target moved ahead with the distance off the plan).
    EXPECT_LT(off_plan, in_the_turn ? 0.02 : 0.06);
    EXPECT_LT(off_later, 0.005);
    EXPECT_LT(run.final_error_m, 0.02);
    expectWithinLimits(run, o);
  }
}

TEST_F(ControllerTest, TrackGoesAllTheWayToAWaypointItComesBackFrom) {
  // Out to a waypoint and back along nearly the same line (179 deg): the way back runs
  // within millimetres of the way out, so the progress along the plan, projected onto the
  // nearest piece within a metre ahead, jumped onto the way back 0.3 m before the
  // waypoint, and the robot turned there: it never went to the waypoint and beat the
  // time limit (random_routes' route 3: 0.67 m of its plan left out, 0.96 x the limit).
  // The progress does not pass the next corner before the robot has turned at it.
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  const double back = M_PI / 180.0;  // the way back's angle from the way out
  const Vector2d corner(3, 0);
  const auto path =
      sampled({{0, 0}, corner, corner - 3.0 * Vector2d(std::cos(back), -std::sin(back))}, 0.02);
  // The localizer's noise, 1 mm in x and y: the robot sees itself on either side of the
  // way out, and near the waypoint the way back is as close.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.001);
  const PoseSeen noisy = [&](const Pose2& p, double) {
    return Pose2{p.x_m + noise(rng), p.y_m + noise(rng), p.yaw_rad};
  };
  const TrackRun run = driveTrack(controller, path, Pose2{0, 0, 0}, 40.0, noisy);
  report("179 deg waypoint", run);
  ASSERT_TRUE(run.reached);
  double closest = 1e9;
  for (const auto& q : run.trail) closest = std::min(closest, (q - corner).norm());
  EXPECT_LT(closest, 0.01);
  EXPECT_GE(run.time_s, 0.99 * run.limit_s);  // no way round the limit but a short cut
  EXPECT_LE(run.time_s, 1.10 * run.limit_s);
  EXPECT_LE(run.cross_track_max_m, 0.02);
  expectWithinLimits(run, o);
}

TEST_F(ControllerTest, TrackTurnsFirstWhenThePlanStartsBehind) {
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  const auto path = sampled({{0, 0}, {-1.5, 0.5}}, 0.02);
  const TrackRun run = driveTrack(controller, path, Pose2{0, 0, 0}, 30.0);
  report("start behind", run);
  ASSERT_TRUE(run.reached);
  EXPECT_LE(run.final_error_m, 0.02);
  EXPECT_LE(run.cross_track_max_m, 0.02);
  expectWithinLimits(run, o);
}

TEST_F(ControllerTest, TrackDrivesRoutesOfRandomWaypoints) {
  const auto o = paperRobot(ControllerMode::kTrack);
  std::srand(7);
  auto uniform = [] { return static_cast<double>(std::rand()) / RAND_MAX; };
  for (int route = 0; route < 10; ++route) {
    std::vector<Vector2d> corners{{0, 0}};
    for (int k = 0; k < 4; ++k) {
      const double heading = 2.0 * M_PI * uniform(), len = 0.3 + 1.5 * uniform();
      corners.emplace_back(corners.back() + len * Vector2d(std::cos(heading), std::sin(heading)));
    }
    Controller controller(*table_, o);
    const auto path = sampled(corners, 0.02);
    const TrackRun run = driveTrack(controller, path, Pose2{0, 0, 0}, 60.0);
    report(("random " + std::to_string(route)).c_str(), run);
    ASSERT_TRUE(run.reached) << route;
    EXPECT_LE(run.final_error_m, 0.02) << route;
    EXPECT_LE(run.cross_track_max_m, 0.02) << route;
    EXPECT_LE(run.time_s, 1.10 * run.limit_s) << route;
    expectWithinLimits(run, o);
  }
}

TEST_F(ControllerTest, TrackReachesAGoalItIsPastOrBesideAndAOnePointPlan) {
  // Put beyond the end of the plan, 6 cm to its side (a disturbance near the goal): the
  // goal test never fires there, so the robot drives to the goal point itself.
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  const auto path = sampled({{0, 0}, {2, 0}}, 0.02);
  TrackRun run = driveTrack(controller, path, Pose2{2.1, 0.06, 0.0}, 20.0);
  ASSERT_TRUE(run.reached);
  EXPECT_LE(run.final_error_m, 0.02);
  expectWithinLimits(run, o);
  Controller point(*table_, o);
  run = driveTrack(point, {{1.0, -0.5}}, Pose2{0, 0, 0}, 20.0);
  ASSERT_TRUE(run.reached);
  EXPECT_LE(run.final_error_m, 0.02);
  expectWithinLimits(run, o);
}

TEST_F(ControllerTest, StoppedShortOfTheGoalDrivesOnToIt) {
  // A localizer that runs 0.3 s ahead of the robot while it moves (a late odometry
  // packet extrapolated, a prediction one step ahead) and is right at rest: the braking
  // into the goal starts early and the robot stops short by more than the tolerance. At
  // rest the controller sees that and drives on; both modes end within goal_tolerance_m.
  const PoseSeen ahead = [](const Pose2& p, double v) {
    return Pose2{p.x_m + 0.3 * v * std::cos(p.yaw_rad), p.y_m + 0.3 * v * std::sin(p.yaw_rad),
                 p.yaw_rad};
  };
  for (const auto mode : {ControllerMode::kTrack, ControllerMode::kPaper}) {
    const auto o = paperRobot(mode);
    Controller controller(*table_, o);
    const auto path = sampled({{0, 0}, {2, 0}}, 0.02);
    const TrackRun run = driveTrack(controller, path, Pose2{0, 0, 0}, 30.0, ahead);
    report(mode == ControllerMode::kTrack ? "track, pose 0.3 s ahead" : "paper, pose 0.3 s ahead",
           run);
    ASSERT_TRUE(run.reached);
    EXPECT_LE(run.final_error_m, o.goal_tolerance_m);
    EXPECT_GE(controller.goalRetries(), 1);  // it did stop short first
    expectWithinLimits(run, o);
  }
}

struct ReplanRun {
  std::vector<Vector2d> replan;
  Pose2 pose;
  double speed_mps = 0.0;     ///< commanded, after the last step
  double max_step_mps = 0.0;  ///< the largest change of a wheel's command in one step
  bool reached = false;
};

/// A plan east from rest; at step `replan_step` (default 300: after 3 s, at full speed) a
/// new plan 2 m long from where the robot is, `angle_rad` to the left of east. `steps`
/// steps of 10 ms on the unicycle; `after(k, run)` sees every step from the replan on (the
/// pose after the step).
ReplanRun driveThroughAReplan(Controller& controller, double angle_rad, int steps,
                              const std::function<void(int, const ReplanRun&)>& after,
                              int replan_step = 300) {
  controller.setPath(sampled({{0, 0}, {4, 0}}, 0.02));
  ReplanRun run;
  run.pose = Pose2{0, 0, 0};
  const double dt = 0.01;
  double left = 0, right = 0;
  for (int k = 0; k < steps; ++k) {
    if (k == replan_step) {
      const Vector2d from(run.pose.x_m, run.pose.y_m);
      run.replan =
          sampled({from, from + 2.0 * Vector2d(std::cos(angle_rad), std::sin(angle_rad))}, 0.02);
      controller.setPath(run.replan);
    }
    const Command c = controller.step(run.pose, dt);
    run.max_step_mps =
        std::max({run.max_step_mps, std::abs(c.left_mps - left), std::abs(c.right_mps - right)});
    left = c.left_mps;
    right = c.right_mps;
    run.reached = run.reached || c.goal_reached;
    integrate(&run.pose, left, right, dt);
    run.speed_mps = 0.5 * (left + right);
    if (k >= replan_step) after(k, run);
  }
  return run;
}

TEST_F(ControllerTest, TrackKeepsItsSpeedThroughAReplanWhileMoving) {
  // The new plan bends 8 deg to the left (below corner_rad): no stop, wheel steps within
  // the limit.
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  double min_speed_after = 1e9;
  const ReplanRun run =
      driveThroughAReplan(controller, 8.0 * M_PI / 180.0, 700, [&](int k, const ReplanRun& r) {
        if (k < 400) min_speed_after = std::min(min_speed_after, r.speed_mps);
      });
  EXPECT_GT(min_speed_after, 0.4);  // full speed is 0.5 m/s; the bend costs a little
  EXPECT_LE(run.max_step_mps, o.max_wheel_accel_mps2 * 0.01 + 1e-12);
}

TEST_F(ControllerTest, TrackBrakesAndTurnsWhenAReplanPointsFarOffTheHeading) {
  // A kidnapped robot found again: the new plan leaves 135 deg to the left. Steering
  // round at speed swung out in a loop through space no plan had checked (0.5 m off the
  // plan in the Fig. 9 kidnap); now it brakes at the limit (0.125 m from 0.5 m/s), turns
  // on the spot, and follows the plan.
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  double off_plan = 0.0;
  const ReplanRun run =
      driveThroughAReplan(controller, 0.75 * M_PI, 2000, [&](int, const ReplanRun& r) {
        off_plan = std::max(off_plan, distanceTo(r.replan, {r.pose.x_m, r.pose.y_m}));
      });
  EXPECT_TRUE(run.reached);
  EXPECT_LT(off_plan, 0.125 + 0.02);
  EXPECT_LE(run.max_step_mps, o.max_wheel_accel_mps2 * 0.01 + 1e-12);
  EXPECT_LT((Vector2d(run.pose.x_m, run.pose.y_m) - run.replan.back()).norm(), 0.02);
}

TEST_F(ControllerTest, TrackTurnsOnTheSpotWhenAReplanJustAfterTheStartPointsOffTheHeading) {
  // Moving off at 0.05 m/s, a new plan 17 deg to the left: more than corner_rad, less than
  // the braking rule's 0.45 rad at speed (the replanner plans without a lead-in below
  // 0.05 m/s, so a replan as the robot moves off can point anywhere). Steering into it
  // while speeding up put the robot 29 mm off the plan. Braking from that speed costs
  // 1 mm; then the turn on the spot.
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  double off_plan = 0.0;
  const ReplanRun run = driveThroughAReplan(
      controller, 0.3, 1000,
      [&](int, const ReplanRun& r) {
        off_plan = std::max(off_plan, distanceTo(r.replan, {r.pose.x_m, r.pose.y_m}));
      },
      5);
  EXPECT_TRUE(run.reached);
  EXPECT_LT(off_plan, 0.005);
  EXPECT_LE(run.max_step_mps, o.max_wheel_accel_mps2 * 0.01 + 1e-12);
}

TEST_F(ControllerTest, TrackFinishesATurnOnTheSpotThatAReplanInterrupts) {
  // Facing south, a plan east: the robot turns on the spot. 0.05 rad before the end of
  // the turn, the wheels still spinning, a new plan 1 deg to the right of the old one
  // (obstacles found at the start refine the first plan). The turn was dropped, the new
  // plan's direction was within corner_rad, and the spin ran on into the drive: the
  // heading overshot by 0.15 rad and the robot left the plan by 20 mm (random_routes'
  // route 10). Now it finishes the turn, to the new plan's direction, first.
  const auto o = paperRobot(ControllerMode::kTrack);
  Controller controller(*table_, o);
  controller.setPath(sampled({{0, 0}, {3, 0}}, 0.02));
  Pose2 pose{0, 0, -M_PI / 2};
  const double dt = 0.01;
  double left = 0, right = 0, max_step = 0, off_plan = 0;
  std::vector<Vector2d> replan;
  bool reached = false;
  for (int k = 0; k < 1500 && !reached; ++k) {
    if (replan.empty() && pose.yaw_rad > -0.05) {
      ASSERT_GT(std::abs(right - left), 0.1);  // braking the spin
      const double a = -M_PI / 180.0;
      replan = sampled({{pose.x_m, pose.y_m},
                        Vector2d(pose.x_m, pose.y_m) + 3.0 * Vector2d(std::cos(a), std::sin(a))},
                       0.02);
      controller.setPath(replan);
    }
    const Command c = controller.step(pose, dt);
    max_step = std::max({max_step, std::abs(c.left_mps - left), std::abs(c.right_mps - right)});
    left = c.left_mps;
    right = c.right_mps;
    reached = c.goal_reached;
    integrate(&pose, left, right, dt);
    if (!replan.empty()) off_plan = std::max(off_plan, distanceTo(replan, {pose.x_m, pose.y_m}));
  }
  ASSERT_FALSE(replan.empty());
  EXPECT_TRUE(reached);
  EXPECT_LT(off_plan, 0.003);
  EXPECT_LE(max_step, o.max_wheel_accel_mps2 * dt + 1e-12);
}

}  // namespace
}  // namespace nav_fuzzy::testing
