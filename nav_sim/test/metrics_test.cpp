#include "nav_sim/metrics.h"

#include <gtest/gtest.h>
#include <nav_tangent/time_limit.h>

#include "nav_sim/render.h"

#include <cmath>
#include <fstream>

namespace nav_sim {
namespace {

nav_world::World fig9() {
  using namespace nav_world;
  return loadWorld(std::string(NAV_WORLD_DIR) + "/fig9.yaml",
                   kRoom | kRobot | kStart | kGoal | kObstacles | kReflectors | kSensors, 0);
}

TEST(Metrics, FromAHandMadeRecord) {
  auto world = fig9();
  nav_world::Disturbance d;
  d.t_s = 5.0;
  world.disturbances = {d};
  ScenarioRecord r;
  // Straight from the start to the goal in 10 s; the estimate 1 mm off, 5 cm off for
  // 0.4 s after t = 5 s.
  const double x0 = world.start.x_m, y0 = world.start.y_m, x1 = world.goal().x(),
               y1 = world.goal().y();
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.01 * i, f = t / 10.0;
    r.truth.push_back({t, x0 + f * (x1 - x0), y0 + f * (y1 - y0), 0.0});
    const double off = (t >= 5.0 && t < 5.4) ? 0.05 : 0.001;
    r.estimate.push_back({t, x0 + f * (x1 - x0) + off, y0 + f * (y1 - y0), 0.0});
  }
  r.reached = true;
  r.reached_t_s = 10.0;
  r.planned_length_m = std::hypot(x1 - x0, y1 - y0);
  r.plans = {{}, {}};
  r.plans_missed = 2;
  r.sim_s = 10.0;
  r.wall_s = 0.2;
  const Metrics m = computeMetrics(world, r);
  EXPECT_TRUE(m.reached);
  EXPECT_NEAR(m.path_length_m, r.planned_length_m, 1e-9);
  EXPECT_NEAR(m.final_position_error_m, 0.0, 1e-9);
  EXPECT_NEAR(m.loc_max_m, 0.05, 1e-9);
  ASSERT_EQ(m.recovery_s.size(), 1u);
  EXPECT_NEAR(m.recovery_s[0], 0.39, 0.011);
  EXPECT_NEAR(m.real_time_factor, 50.0, 1e-9);
  EXPECT_EQ(m.replans, 1);
  // The straight line runs through both collision circles: contact (negative clearance).
  EXPECT_LT(m.min_clearance_m, 0.0);
  const std::string json = toJson(m);
  EXPECT_NE(json.find("\"reached\": true"), std::string::npos);
  EXPECT_NE(json.find("\"recovery_s\": ["), std::string::npos);
  EXPECT_NE(json.find("\"plans_missed\": 2"), std::string::npos);  // said, not hidden

  const std::string dir = NAV_SIM_ARTIFACT_DIR;
  EXPECT_TRUE(writeOccupancyImage(world, dir + "/fig9_occupancy.png"));
  EXPECT_TRUE(writePathImage(world, r, dir + "/fig9_handmade_path.png"));
  EXPECT_TRUE(writeErrorPlot(world, r, dir + "/fig9_handmade_error.png"));
  EXPECT_TRUE(std::ifstream(dir + "/fig9_occupancy.png").good());
}

std::vector<Eigen::Vector2d> line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  std::vector<Eigen::Vector2d> out;
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.02));
  for (int i = 0; i <= n; ++i) out.emplace_back(a + (b - a) * i / n);
  return out;
}

TEST(Metrics, LocalizationFiguresLeaveOutTheFirstTwoSeconds) {
  // 10 cm off while the estimate settles (before 2 s), 2 mm off and 1 deg off after.
  const auto world = fig9();
  ScenarioRecord r;
  for (int i = 0; i <= 500; ++i) {
    const double t = 0.01 * i;
    r.truth.push_back({t, 1.0 + 0.1 * t, 1.0, 0.0});
    const double off = t < 2.0 ? 0.1 : 0.002, yaw = t < 2.0 ? 0.5 : 1.0 * nav_world::kRadPerDeg;
    r.estimate.push_back({t, 1.0 + 0.1 * t + off, 1.0, yaw});
  }
  const Metrics m = computeMetrics(world, r);
  EXPECT_NEAR(m.loc_max_m, 0.002, 1e-9);
  EXPECT_NEAR(m.loc_rms_m, 0.002, 1e-9);
  EXPECT_NEAR(m.heading_rms_deg, 1.0, 1e-9);
}

TEST(Metrics, AWrongPoseThatClaimsToBeRightIsCountedWithItsLongestStretch) {
  // The estimate 0.5 m off from t = 3 s (a kidnap): certain (sigma 1 cm) until 3.15 s, then
  // lost (sigma 0.5 m) until 4 s, then right again; from 6 s 0.2 m off and certain again
  // for 0.05 s, and 0.2 m off but honest (sigma 0.04 m: 3 sigma over 10 cm) after that.
  ScenarioRecord r;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.01 * i;
    r.truth.push_back({t, 1.0, 1.0, 0.0});
    double off = 0.0, sigma = 0.01;
    if (t >= 3.0 - 1e-9 && t < 4.0 - 1e-9) {
      off = 0.5;
      sigma = t < 3.15 - 1e-9 ? 0.01 : 0.5;
    }
    if (t >= 6.0 - 1e-9) {
      off = 0.2;
      sigma = t < 6.05 - 1e-9 ? 0.01 : 0.04;
    }
    r.estimate.push_back({t, 1.0 + off, 1.0, 0.0, sigma});
  }
  r.sim_s = 10.0;
  r.wall_s = 1.0;
  const Metrics m = computeMetrics(fig9(), r);
  EXPECT_EQ(m.overconfident_poses, 15 + 5);  // 3.00 .. 3.14 and 6.00 .. 6.04
  EXPECT_NEAR(m.overconfident_max_s, 0.14, 1e-9);
  EXPECT_NE(toJson(m).find("\"overconfident_max_s\": "), std::string::npos);
}

TEST(Metrics, TrackingAgainstThePlanInForce) {
  const auto world = fig9();
  ScenarioRecord r;
  // Plan A east along y = 0; at t = 5 s, plan B north from (1, 0). The robot 10 mm off
  // A, then 3 mm off B.
  r.plans = {line({0, 0}, {4, 0}), line({1, 0}, {1, 3})};
  r.plan_times_s = {0.0, 5.0};
  for (int i = 0; i <= 2000; ++i) {
    const double t = 0.01 * i;
    if (i < 500) {
      r.truth.push_back({t, 0.2 * t, 0.01, 0.0});
    } else {
      r.truth.push_back({t, 1.003, 0.2 * (t - 5.0), 0.0});
    }
  }
  r.reached = true;
  r.reached_t_s = 20.0;
  r.planned_length_m = 4.0;
  const Metrics m = computeMetrics(world, r);
  EXPECT_NEAR(m.cross_track_max_m, 0.01, 1e-9);
  EXPECT_LT(m.cross_track_max_t_s, 5.0);
  EXPECT_NEAR(m.cross_track_max_undisturbed_m, 0.01, 1e-9);  // after 2 s: still 10 mm off A
  EXPECT_NEAR(m.cross_track_rms_m, std::sqrt((500 * 1e-4 + 1501 * 9e-6) / 2001), 1e-9);
  // Executed: A up to x = 1 (where B came), then B: the junction turns the heading by
  // 90 deg, so it is a corner (a stop and a turn on the spot): 1 m and 3 m from rest to
  // rest, t = L / v + v / a each, and the turn.
  const double v = world.robot.max_wheel_speed_mps, a = world.robot.max_wheel_accel_mps2;
  ASSERT_GE(1.0, v * v / a);  // long enough to reach full speed
  nav_tangent::MotionLimits limits;
  limits.wheel_base_m = world.robot.wheel_base_m;
  limits.max_wheel_speed_mps = v;
  limits.max_wheel_accel_mps2 = a;
  const double expected =
      1.0 / v + v / a + nav_tangent::turnInPlaceTime(M_PI / 2, limits) + 3.0 / v + v / a;
  EXPECT_NEAR(m.time_limit_s, expected, 0.01 * expected);
  EXPECT_NEAR(m.time_ratio_to_limit, 20.0 / expected, 0.01 * 20.0 / expected);
  const std::string json = toJson(m);
  EXPECT_NE(json.find("\"cross_track_max_m\": 0.01"), std::string::npos) << json;
  EXPECT_NE(json.find("\"time_ratio_to_limit\": "), std::string::npos);
  EXPECT_TRUE(writePathImage(world, r, std::string(NAV_SIM_ARTIFACT_DIR) + "/tracking.png"));
}

TEST(Metrics, TheTimeLimitStartsWithTheTurnToThePath) {
  // The robot starts facing west, the plan goes east: the limit is the turn on the spot
  // through pi and then 3 m from rest to rest. Facing 0.1 rad off (under a corner) it
  // steers in: no turn.
  const auto world = fig9();
  const double v = world.robot.max_wheel_speed_mps, a = world.robot.max_wheel_accel_mps2;
  nav_tangent::MotionLimits limits;
  limits.wheel_base_m = world.robot.wheel_base_m;
  limits.max_wheel_speed_mps = v;
  limits.max_wheel_accel_mps2 = a;
  for (const double yaw : {M_PI, 0.1}) {
    ScenarioRecord r;
    r.plans = {line({0, 0}, {3, 0})};
    r.plan_times_s = {0.5};
    for (int i = 0; i <= 1500; ++i) r.truth.push_back({0.01 * i, 0.002 * i, 0.0, yaw});
    r.reached = true;
    r.reached_t_s = 15.0;
    r.planned_length_m = 3.0;
    const Metrics m = computeMetrics(world, r);
    const double expected =
        3.0 / v + v / a + (yaw > 1.0 ? nav_tangent::turnInPlaceTime(M_PI, limits) : 0.0);
    EXPECT_NEAR(m.time_limit_s, expected, 0.01 * expected) << "start yaw " << yaw;
  }
}

TEST(Metrics, CrossTrackAfterADisturbanceIsAlsoGivenWithout) {
  auto world = fig9();
  nav_world::Disturbance d;
  d.t_s = 3.0;
  world.disturbances = {d};
  ScenarioRecord r;
  r.plans = {line({0, 0}, {4, 0})};
  r.plan_times_s = {0.0};
  // 3 cm off in the first second (the estimate settling), 5 cm off for 1 s after the
  // disturbance, 4 mm off otherwise.
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.01 * i;
    const double off = t < 1.0 ? 0.03 : t >= 3.0 && t < 4.0 ? 0.05 : 0.004;
    r.truth.push_back({t, 0.2 * t, off, 0.0});
  }
  const Metrics m = computeMetrics(world, r);
  EXPECT_NEAR(m.cross_track_max_m, 0.05, 1e-9);
  EXPECT_NEAR(m.cross_track_max_undisturbed_m, 0.004, 1e-9);
}

TEST(Metrics, TheStartWindowBeginsWithTheFirstPlanThatHasPoints) {
  // The plan withheld (empty) until 3.9 s, while obstacle detection had not reported: the
  // robot waits, then starts 3 cm off for a second; 4 mm off afterwards.
  const auto world = fig9();
  ScenarioRecord r;
  r.plans = {{}, line({0, 0}, {4, 0})};
  r.plan_times_s = {0.1, 3.9};
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.01 * i;
    const double off = t >= 3.9 && t < 4.9 ? 0.03 : 0.004;
    r.truth.push_back({t, t < 3.9 ? 0.0 : 0.2 * (t - 3.9), off, 0.0});
  }
  const Metrics m = computeMetrics(world, r);
  EXPECT_NEAR(m.cross_track_max_m, 0.03, 1e-9);
  EXPECT_NEAR(m.cross_track_max_undisturbed_m, 0.004, 1e-9);
}

TEST(Metrics, NoTimeLimitWhenNotReached) {
  const auto world = fig9();
  ScenarioRecord r;
  r.plans = {line({0, 0}, {4, 0})};
  r.plan_times_s = {0.0};
  for (int i = 0; i <= 100; ++i) r.truth.push_back({0.01 * i, 0.002 * i, 0.02, 0.0});
  const Metrics m = computeMetrics(world, r);
  EXPECT_NEAR(m.cross_track_max_m, 0.02, 1e-9);
  EXPECT_TRUE(std::isnan(m.time_limit_s));
  EXPECT_NE(toJson(m).find("\"time_limit_s\": null"), std::string::npos);
}

TEST(Metrics, WheelCommandsAgainstTheLimits) {
  ScenarioRecord r;
  r.wheel_commands = {{0.00, 0.0, 0.0},
                      {0.02, 0.02, -0.01},   // left 1 m/s^2
                      {0.04, 0.05, 0.04},    // right 2.5 m/s^2
                      {0.04, 0.06, 0.04},    // the same stamp: against 0.02's, left 2 m/s^2
                      {0.10, -0.45, 0.25}};  // left 0.51 / 0.06 = 8.5 m/s^2, the fastest
  Metrics m;
  wheelCommandMetrics(r, &m);
  EXPECT_EQ(m.wheel_commands, 5);
  EXPECT_NEAR(m.wheel_speed_max_mps, 0.45, 1e-12);
  EXPECT_NEAR(m.wheel_accel_max_mps2, 8.5, 1e-9);
  EXPECT_DOUBLE_EQ(m.wheel_accel_max_t_s, 0.10);
  r.wheel_commands.pop_back();
  m = Metrics();
  wheelCommandMetrics(r, &m);
  EXPECT_NEAR(m.wheel_accel_max_mps2, 2.5, 1e-9);
  EXPECT_DOUBLE_EQ(m.wheel_accel_max_t_s, 0.04);
  EXPECT_NEAR(m.wheel_speed_max_mps, 0.06, 1e-12);
  // A jump at one stamp: 0.02's command replaced by one 0.3 m/s away.
  r.wheel_commands = {{0.00, 0.0, 0.0}, {0.02, 0.0, 0.0}, {0.02, 0.3, 0.0}};
  m = Metrics();
  wheelCommandMetrics(r, &m);
  EXPECT_NEAR(m.wheel_accel_max_mps2, 15.0, 1e-9);
  EXPECT_NE(toJson(m).find("\"wheel_accel_max_mps2\": 15"), std::string::npos) << toJson(m);
}

TEST(Metrics, DetectionFromAHandMadeRecord) {
  // The robot stands at the start facing +y; obstacle 1 (2.80, 2.25) is 1.3 m ahead.
  const auto world = fig9();
  ScenarioRecord r;
  r.laser_mount_x_m = world.laser.x_m;  // 0.1 m: the world format's default
  r.sonar_fov_rad = world.sonar.fov_rad;
  for (int i = 0; i <= 300; ++i) r.truth.push_back({0.01 * i, 2.55, 0.95, 1.5707963});
  // A scan at t = 1 s that ends 5 beams on obstacle 1's surface (and nothing else).
  ScanSample scan{1.0, -1.5707963, 3.14159265 / 180.0, std::vector<float>(181, INFINITY)};
  const Eigen::Vector2d laser(2.55, 0.95 + 0.1);
  const Eigen::Vector2d c = world.obstacles[1].center_m;
  for (int i = 0; i < 181; ++i) {
    const double a = 1.5707963 + scan.angle_min_rad + i * scan.increment_rad;
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    const Eigen::Vector2d f = laser - c;
    const double b = f.dot(u), disc = b * b - (f.squaredNorm() - 0.04);
    if (disc >= 0) scan.ranges[static_cast<size_t>(i)] = static_cast<float>(-b - std::sqrt(disc));
  }
  r.scans.push_back(scan);
  // Published at 1.1 s 1 cm off and 5 mm too big, refined at 1.5 s; one false circle.
  r.detections.push_back({1.1, {Eigen::Vector3d(c.x() + 0.01, c.y(), 0.205)}});
  r.detections.push_back(
      {1.5, {Eigen::Vector3d(c.x() + 0.002, c.y(), 0.199), Eigen::Vector3d(4.0, 4.0, 0.2)}});
  r.plans = {{}, {}};
  r.plan_times_s = {0.1, 1.12};
  const Metrics m = computeMetrics(world, r);
  ASSERT_EQ(m.obstacles.size(), 2u);
  const auto& o = m.obstacles[1];
  EXPECT_TRUE(o.sighted);
  EXPECT_DOUBLE_EQ(o.first_sight_s, 1.0);
  EXPECT_TRUE(o.detected);
  EXPECT_DOUBLE_EQ(o.detected_s, 1.1);
  EXPECT_DOUBLE_EQ(o.replan_s, 1.12);
  EXPECT_NEAR(o.center_error_m, 0.002, 1e-9);
  EXPECT_NEAR(o.radius_error_m, -0.001, 1e-9);
  EXPECT_FALSE(m.obstacles[0].sighted);  // behind obstacle 1 and out of the scan
  EXPECT_FALSE(m.obstacles[0].detected);
  EXPECT_EQ(m.obstacles_sighted, 1);
  EXPECT_EQ(m.obstacles_detected, 1);
  EXPECT_EQ(m.false_detections, 1);
  EXPECT_EQ(m.false_detections_at_end, 1);
  EXPECT_NEAR(m.sight_to_replan_max_s, 0.12, 1e-9);
  EXPECT_NE(toJson(m).find("\"obstacles_detected\": 1"), std::string::npos);
}

TEST(Metrics, FalseDetectionsCountOverTheWholeRunOncePerPlace) {
  const auto world = fig9();
  const Eigen::Vector2d c = world.obstacles[1].center_m;
  ScenarioRecord r;
  for (int i = 0; i <= 300; ++i) r.truth.push_back({0.01 * i, 2.55, 0.95, 1.5707963});
  const Eigen::Vector3d good(c.x(), c.y(), 0.2);
  r.detections.push_back({0.5, {good, Eigen::Vector3d(4.0, 4.0, 0.2)}});   // a transient one
  r.detections.push_back({0.6, {good, Eigen::Vector3d(4.02, 4.0, 0.2)}});  // the same, moved
  r.detections.push_back({0.7, {good, Eigen::Vector3d(c.x() + 0.05, c.y(), 0.2)}});  // twice
  r.detections.push_back({0.8, {good}});  // all fine at the end
  const Metrics m = computeMetrics(world, r);
  EXPECT_EQ(m.false_detections, 2);  // (4, 4) and the duplicate on obstacle 1
  EXPECT_EQ(m.false_detections_at_end, 0);
  EXPECT_EQ(m.obstacles_detected, 1);
  EXPECT_NE(toJson(m).find("\"false_detections\": 2"), std::string::npos);
}

TEST(Metrics, CountsSlowdownsAfterAReplan) {
  const auto world = fig9();
  ScenarioRecord r;
  // 0.4 m/s along y = 1 (far from the goal), down to 0.1 m/s for 0.5 s from t = 3 s.
  double x = 0.5;
  for (int i = 0; i <= 600; ++i) {
    const double t = 0.01 * i;
    r.truth.push_back({t, x, 1.0, 0.0});
    x += 0.01 * ((t >= 3.0 && t < 3.5) ? 0.1 : 0.4);
  }
  r.plans = {{}, {}};
  r.plan_times_s = {0.0, 2.0};  // a replan 1 s before the drop: a late detection
  Metrics m = computeMetrics(world, r);
  EXPECT_EQ(m.slowdowns, 1);
  EXPECT_EQ(m.late_detection_slowdowns, 1);
  r.plan_times_s = {0.0, 0.5};  // 2.5 s before: the drop is something else
  m = computeMetrics(world, r);
  EXPECT_EQ(m.slowdowns, 1);
  EXPECT_EQ(m.late_detection_slowdowns, 0);
}

}  // namespace
}  // namespace nav_sim
