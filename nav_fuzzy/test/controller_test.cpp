#include "nav_fuzzy/controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "controller_test_support.h"

// The paper mode, its shared behaviour and the options (the track mode:
// controller_track_test.cpp).
namespace nav_fuzzy::testing {
namespace {

struct DriveResult {
  bool reached = false;
  double time_s = 0.0;
  double final_error_m = 0.0;
  double max_cross_track_m = 0.0;
  double min_speed_mps = 1e9;  ///< after the first second, until 0.25 m before the goal
  double max_wheel_mps = 0.0;
  double max_wheel_step_mps = 0.0;
};

/// Drives a unicycle (exact integration of the wheel speeds) with the controller at 50 Hz.
DriveResult drive(Controller& controller, const std::vector<Vector2d>& path, Pose2 pose,
                  double limit_s) {
  controller.setPath(path);
  DriveResult run;
  const double dt = 0.02;
  WheelLog wheels;
  for (double t = 0; t < limit_s; t += dt) {
    const Command c = controller.step(pose, dt);
    if (wheels.apply(c, t)) {
      run.reached = true;
      run.time_s = wheels.stopped_since;
      break;
    }
    if (t > 1.0 && c.d_g_m > 0.25 && !c.goal_reached) {
      run.min_speed_mps = std::min(run.min_speed_mps, 0.5 * (wheels.left + wheels.right));
      run.max_cross_track_m = std::max(run.max_cross_track_m, c.cross_track_m);
    }
    integrate(&pose, wheels.left, wheels.right, dt);
  }
  run.final_error_m = (Vector2d(pose.x_m, pose.y_m) - path.back()).norm();
  run.max_wheel_mps = wheels.max_wheel_mps;
  run.max_wheel_step_mps = wheels.max_wheel_step_mps;
  return run;
}

TEST(HeadingError, PaperSignIsTheOppositeOfRep103) {
  // Target 10 deg to the left of the heading (ROS error +10 deg) is -10 in the paper.
  EXPECT_NEAR(paperHeadingError(10.0 * M_PI / 180.0), -10.0, 1e-12);
  EXPECT_NEAR(paperHeadingError(-0.5), 0.5 * 180.0 / M_PI, 1e-12);
  // Wrapped to (-180, 180].
  EXPECT_NEAR(paperHeadingError(2 * M_PI - 0.1), 0.1 * 180.0 / M_PI, 1e-9);
}

TEST_F(ControllerTest, FollowsLineArcLineAndStopsAtTheGoal) {
  Controller controller(*table_, paperRobot());
  const auto path = lineArcLine();
  const DriveResult run = drive(controller, path, Pose2{0.0, 0.0, 0.0}, 30.0);
  std::cout << "time " << run.time_s << " s, final error " << run.final_error_m
            << " m, max cross-track " << run.max_cross_track_m << " m, min speed "
            << run.min_speed_mps << " m/s" << std::endl;
  ASSERT_TRUE(run.reached);
  EXPECT_LE(run.final_error_m, 0.01);
  // On an arc of 0.53 m (Fig. 9's collision circle 0.50 m plus the planner's 0.03 m
  // margin) the robot cuts inside by less than that margin.
  EXPECT_LE(run.max_cross_track_m, 0.025);
  EXPECT_GT(run.min_speed_mps, 0.1);                      // never stops on the way
  EXPECT_LE(run.max_wheel_mps, 0.5 + 1e-12);              // scaled to the maximum wheel speed
  EXPECT_LE(run.max_wheel_step_mps, 1.0 * 0.02 + 1e-12);  // acceleration limit
}

TEST_F(ControllerTest, DoesNotStopAtASharpCorner) {
  // The paper's method gives sharp corners (R -> c1 -> G); the FLC must round them.
  Controller controller(*table_, paperRobot());
  const auto path = sampled({{0, 0}, {1.5, 0}, {2.2, 1.2}}, 0.02);
  const DriveResult run = drive(controller, path, Pose2{0.0, 0.0, 0.0}, 30.0);
  ASSERT_TRUE(run.reached);
  EXPECT_LE(run.final_error_m, 0.02);
  EXPECT_GT(run.min_speed_mps, 0.1);
}

TEST_F(ControllerTest, TurnsTowardsAGoalBehind) {
  Controller controller(*table_, paperRobot());
  const auto path = sampled({{0, 0}, {-1.0, 0.0}}, 0.02);
  const DriveResult run = drive(controller, path, Pose2{0.0, 0.0, 0.0}, 30.0);
  ASSERT_TRUE(run.reached);
  EXPECT_LE(run.final_error_m, 0.02);
}

TEST_F(ControllerTest, StopsOnBadInputAndWithoutAPath) {
  Controller controller(*table_, paperRobot());
  Command c = controller.step(Pose2{0, 0, 0}, 0.02);
  EXPECT_FALSE(c.active);
  EXPECT_EQ(c.left_mps, 0.0);
  controller.setPath(sampled({{0, 0}, {2, 0}}, 0.02));
  for (int i = 0; i < 20; ++i) c = controller.step(Pose2{0.01 * i, 0, 0}, 0.02);
  EXPECT_GT(c.left_mps, 0.0);
  c = controller.step(Pose2{std::nan(""), 0, 0}, 0.02);
  EXPECT_EQ(c.left_mps, 0.0);
  EXPECT_EQ(c.right_mps, 0.0);
  c = controller.step(Pose2{0.2, 0, 0}, 0.0);  // no time passed: no guess
  EXPECT_EQ(c.left_mps, 0.0);
  controller.setPath({});
  EXPECT_FALSE(controller.step(Pose2{0.2, 0, 0}, 0.02).active);
}

TEST_F(ControllerTest, OptionsAreValidated) {
  ControllerOptions o = paperRobot();
  o.max_wheel_speed_mps = 0.0;
  EXPECT_THROW(Controller(*table_, o), ConfigError);
  EXPECT_THROW(Controller(*table_, ControllerOptions{}), ConfigError);  // no robot limits
  o = paperRobot();
  o.stop_distance_m = 0.05;  // larger than the goal tolerance
  EXPECT_THROW(Controller(*table_, o), ConfigError);
  o = paperRobot(ControllerMode::kTrack);
  o.wheel_base_m = 0.0;  // track mode needs the wheel base
  EXPECT_THROW(Controller(*table_, o), ConfigError);
  EXPECT_EQ(modeFromString("track"), ControllerMode::kTrack);
  EXPECT_EQ(modeFromString("paper"), ControllerMode::kPaper);
  EXPECT_FALSE(modeFromString("fast").has_value());
}

}  // namespace
}  // namespace nav_fuzzy::testing
