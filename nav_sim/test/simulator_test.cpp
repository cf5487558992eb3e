#include "nav_sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace nav_sim {
namespace {

nav_world::World fig9() {
  using namespace nav_world;
  return loadWorld(
      std::string(NAV_WORLD_DIR) + "/fig9.yaml",
      kRoom | kRobot | kStart | kGoal | kObstacles | kReflectors | kSensors | kDisturbances,
      kDisturbances);
}

TEST(Simulator, DrivesStraightWithinTheLimits) {
  Simulator sim(fig9(), SimOptions{});
  const Pose2 start = sim.truth();
  sim.command(5.0, 5.0);  // clamped to max_wheel_speed 0.5
  sim.step(2.0);
  // 0.5 s to accelerate at 1 m/s^2 (0.125 m), then 1.5 s at 0.5 m/s.
  const double moved = std::hypot(sim.truth().x - start.x, sim.truth().y - start.y);
  EXPECT_NEAR(moved, 0.125 + 0.75, 2e-3);
  EXPECT_NEAR(sim.trueSpeed(), 0.5, 1e-9);
  EXPECT_NEAR(std::remainder(sim.truth().yaw - start.yaw, 2 * M_PI), 0.0, 1e-9);
  // Encoders at 100 Hz, whole ticks: odometry agrees with the truth to the tick.
  const auto wheels = sim.takeWheels();
  ASSERT_NEAR(static_cast<double>(wheels.size()), 200.0, 1.0);
  const double per_tick = 2 * M_PI / 2048 * 0.075;
  EXPECT_NEAR(std::hypot(wheels.back().odom.x, wheels.back().odom.y), moved, 2 * per_tick);
  EXPECT_NEAR(std::fmod(wheels.back().left_rad / (2 * M_PI / 2048), 1.0), 0.0, 1e-6);
}

TEST(Simulator, HardwareInTheLoopTakesTheWheelsTrueSpeedsAsTheyAre) {
  // The emulated motors' speeds: past max_wheel_speed (0.5) too, and at once.
  SimOptions hil;
  hil.wheels_follow_command = true;
  Simulator sim(fig9(), hil);
  const Pose2 start = sim.truth();
  sim.command(0.6, 0.6);
  sim.step(1.0);
  EXPECT_NEAR(std::hypot(sim.truth().x - start.x, sim.truth().y - start.y), 0.6, 1e-9);
  EXPECT_NEAR(sim.trueSpeed(), 0.6, 1e-9);
  // On the spot at 0.55 m/s a wheel: (0.55 + 0.55) / 0.40 = 2.75 rad/s for 1 s.
  const double yaw = sim.truth().yaw;
  sim.command(-0.55, 0.55);
  sim.step(1.0);
  EXPECT_NEAR(std::remainder(sim.truth().yaw - yaw, 2 * M_PI), std::remainder(2.75, 2 * M_PI),
              1e-9);
}

TEST(Simulator, Nav200SeesEachReflectorAtItsInstantOncePerRevolution) {
  SimOptions labelled;
  labelled.nav200_report_ids = true;
  Simulator sim(fig9(), labelled);
  sim.step(1.0);
  const auto scans = sim.takeScans();
  ASSERT_EQ(scans.size(), 8u);  // 8 Hz
  for (const auto& s : scans) {
    EXPECT_NEAR(s.scan_time_s, 0.125, 1e-12);
    EXPECT_GE(s.range_m.size(), 6u);  // 8 reflectors on the walls, obstacles hide few
    for (size_t i = 0; i < s.range_m.size(); ++i) {
      EXPECT_GE(s.bearing_rad[i], 0.0);
      EXPECT_LT(s.bearing_rad[i], 2 * M_PI);
      EXPECT_GE(s.id[i], 1);
      if (i > 0) {
        EXPECT_GE(s.bearing_rad[i], s.bearing_rad[i - 1] - 0.01);  // counter-clockwise order
      }
    }
  }
  EXPECT_NEAR(scans[1].stamp_s - scans[0].stamp_s, 0.125, 1e-9);
  // By default unlabelled, as a device without a landmark layout reports them.
  Simulator plain(fig9(), SimOptions{});
  plain.step(0.2);
  for (const auto& s : plain.takeScans()) {
    for (int id : s.id) EXPECT_EQ(id, -1);
  }
}

TEST(Simulator, Nav200SensesFromThePoseAtTheHeadsInstantWhileSpinning) {
  // Spinning on the spot at 2.5 rad/s the robot turns 2.5 mrad per 1 ms physics step: each
  // reflector must be sensed from the pose at the instant the head passed it (the localizer
  // and the survey put it there: stamp + bearing / 2 pi of the revolution), seen once per
  // pass of the head over it, in the scan of the revolution it was passed in.
  auto world = fig9();
  world.obstacles.clear();
  world.nav200->x_m = 0.1;  // off the centre of rotation, so the sensor moves too
  world.nav200->range_noise_pct = 0.0;
  world.nav200->bearing_noise_deg = 0.0;
  for (const double turn : {1.0, -1.0}) {  // counter-clockwise, clockwise
    SimOptions o;
    o.nav200_report_ids = true;
    o.wheels_follow_command = true;
    Simulator sim(world, o);
    const Pose2 start = sim.truth();
    const double omega = turn * 2.0 * 0.5 / world.robot.wheel_base_m;  // 2.5 rad/s
    sim.command(-turn * 0.5, turn * 0.5);
    const double duration = 2.0;
    sim.step(duration);
    std::map<int, int> seen;
    double worst = 0.0;
    for (const auto& s : sim.takeScans()) {
      for (size_t i = 0; i < s.range_m.size(); ++i) {
        ASSERT_GE(s.bearing_rad[i], 0.0);
        ASSERT_LT(s.bearing_rad[i], 2 * M_PI);
        const double t = s.stamp_s + s.scan_time_s * s.bearing_rad[i] / (2 * M_PI);
        const double yaw = start.yaw + omega * t;
        const Eigen::Vector2d sensor(start.x + 0.1 * std::cos(yaw), start.y + 0.1 * std::sin(yaw));
        Eigen::Vector2d r = Eigen::Vector2d::Zero();
        for (const auto& ref : world.reflectors)
          if (ref.id == s.id[i]) r = ref.position_m;
        const Eigen::Vector2d d = r - sensor;
        worst = std::max(worst, std::abs(std::remainder(
                                    std::atan2(d.y(), d.x()) - yaw - s.bearing_rad[i], 2 * M_PI)));
        EXPECT_NEAR(s.range_m[i], d.norm(), 1e-4);
        ++seen[s.id[i]];
      }
    }
    SCOPED_TRACE(turn > 0 ? "counter-clockwise" : "clockwise");
    EXPECT_LT(worst, 2e-5) << "rad";
    // The head sweeps past a fixed direction at 2 pi 8 Hz + omega.
    const double passes = duration * (2 * M_PI * 8.0 + omega) / (2 * M_PI);
    ASSERT_EQ(seen.size(), world.reflectors.size());
    for (const auto& [id, n] : seen) {
      EXPECT_GE(n, std::floor(passes) - 1) << "reflector " << id << " missed";
      EXPECT_LE(n, std::ceil(passes)) << "reflector " << id << " seen twice in a pass";
    }
  }
}

TEST(Simulator, SeededRunsAreIdentical) {
  auto run = [](unsigned seed) {
    SimOptions o;
    o.seed = seed;
    o.slip_sigma = 0.01;
    Simulator sim(fig9(), o);
    sim.command(0.3, 0.35);
    sim.step(3.0);
    const auto scans = sim.takeScans();
    return std::make_pair(sim.truth().x, scans.back().range_m.front());
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(Simulator, DisturbancesFromTheWorld) {
  auto world = fig9();
  nav_world::Disturbance jump;
  jump.t_s = 0.5;
  jump.kind = nav_world::Disturbance::Kind::kPoseJump;
  jump.dx_m = 0.3;
  jump.dyaw_rad = 0.1;
  world.disturbances = {jump};
  Simulator sim(world, SimOptions{});
  const Pose2 before = sim.truth();
  sim.step(1.0);
  EXPECT_NEAR(sim.truth().x - before.x, 0.3, 1e-12);
  EXPECT_NEAR(sim.truth().yaw - before.yaw, 0.1, 1e-12);
  // Odometry did not see it.
  EXPECT_NEAR(sim.takeWheels().back().odom.x, 0.0, 1e-12);
}

TEST(Simulator, DisturbancesAddedWhileRunning) {
  // What the soak sets off through ~disturb: world-file syntax, t counted from now.
  const auto added = nav_world::parseDisturbances(
      "[{t: 0.0, kind: pose_jump, dx: 0.0, dy: 0.2, dyaw_deg: 0.0}]", "test");
  ASSERT_EQ(added.size(), 1u);
  Simulator sim(fig9(), SimOptions{});
  sim.step(1.0);
  const Pose2 before = sim.truth();
  auto d = added.front();
  d.t_s += sim.time();
  sim.addDisturbance(d);
  sim.step(0.01);
  EXPECT_NEAR(sim.truth().y - before.y, 0.2, 1e-9);
  sim.step(1.0);  // applied once
  EXPECT_NEAR(sim.truth().y - before.y, 0.2, 1e-9);
  EXPECT_THROW(nav_world::parseDisturbances("[{t: 0, kind: jump}]", "test"), nav_world::WorldError);
  EXPECT_THROW(nav_world::parseDisturbances("[{t: 0", "test"), nav_world::WorldError);
}

TEST(Simulator, SonarAndLaserFollowRep117) {
  Simulator sim(fig9(), SimOptions{});
  sim.step(0.2);
  const auto sonar = sim.takeSonar();
  ASSERT_GE(sonar.size(), 12u);
  for (const auto& s : sonar)
    EXPECT_TRUE(std::isinf(s.range_m) || (s.range_m >= 0.05 && s.range_m <= 3.0));
  const auto laser = sim.takeLaser();
  ASSERT_FALSE(laser.empty());
  EXPECT_EQ(laser.front().ranges.size(), 181u);
  // From the start (2.55, 0.95, yaw 1.64 rad = 94 deg), the laser 0.1 m ahead: the nearer
  // obstacle, (2.80, 2.25) r 0.20, lies 16 deg to the right, 1.23 m away: beam 74 (1 deg).
  const float obstacle = laser.front().ranges[74];
  EXPECT_NEAR(obstacle, 1.03f, 0.05f);
  // Straight ahead it misses the obstacle; the far wall (y = 5.5, 4.45 m) is beyond the
  // world's 2 m scanner range (fig9.yaml, sensors.lms291): no return, +inf (REP 117).
  EXPECT_TRUE(std::isinf(laser.front().ranges[90]) && laser.front().ranges[90] > 0);
  // The simulator takes the scanner's range from the world: at 8 m the wall is there.
  auto world = fig9();
  world.laser.max_range_m = 8.0;
  Simulator far(world, SimOptions{});
  far.step(0.2);
  const auto far_laser = far.takeLaser();
  ASSERT_FALSE(far_laser.empty());
  EXPECT_NEAR(far_laser.front().ranges[90], 4.45f, 0.05f);
}

}  // namespace
}  // namespace nav_sim
