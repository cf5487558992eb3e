// The localizer's map health (nav_kalman/map_health.h) on the simulator (issue 22, item 3):
// the Fig. 9 room (obstacles cleared), a circle at 0.4 m/s with realistic odometry and
// unlabelled reflectors; a reflector knocked 5 cm mid-run is found moved within 10 s with
// its offset, left out of the fix, and the localization stays within 1 cm; one taken away
// is reported missing; one the map lacks is reported unmapped; an untouched map gives no
// report at all over two minutes.
#include <gtest/gtest.h>

#include <nav_kalman/localizer.h>
#include <nav_kalman/world_options.h>
#include <nav_world/common.h>
#include <nav_world/world.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "nav_sim/simulator.h"

namespace {

using nav_kalman::ReflectorHealth;
using nav_world::kPi;

struct Outcome {
  double max_error_m = 0.0;
  double first_moved_t = -1.0, first_missing_t = -1.0, first_unmapped_t = -1.0;
  Eigen::Vector2d moved_offset = Eigen::Vector2d::Zero();
  Eigen::Vector2d unmapped_at = Eigen::Vector2d::Zero();
  long excluded = 0;
  std::vector<std::string> problems;        ///< every distinct problem, as first reported
  std::vector<std::string> final_problems;  ///< at the end
};

/// Drives `duration` s; `watch` is the reflector whose state is followed.
Outcome drive(nav_world::World world, const std::map<int, Eigen::Vector2d>& map, double duration,
              int watch, unsigned seed = 1) {
  world.obstacles.clear();
  const auto& room = world.room;
  const double cx = 0.5 * (room.x_min_m + room.x_max_m), cy = 0.5 * (room.y_min_m + room.y_max_m);
  const double radius = 1.6, speed = 0.4, omega = speed / radius;
  world.start = {cx + radius, cy, kPi / 2};
  nav_sim::SimOptions so = nav_sim::simOptionsFromWorld(world, nav_sim::SimOptions{});
  so.seed = seed;
  nav_sim::Simulator sim(world, so);
  nav_kalman::LocalizerOptions lo = nav_kalman::fromWorld(world);
  lo.reflectors = map;
  nav_kalman::Localizer loc(lo);
  const double b = world.robot.wheel_base_m;
  Outcome run;
  for (double t = 0; t < duration; t += 0.01) {
    const double v = std::min(speed, t * 0.9);
    sim.command(v - 0.5 * b * omega * v / speed, v + 0.5 * b * omega * v / speed);
    sim.step(0.01);
    for (const auto& w : sim.takeWheels()) {
      loc.addWheels({w.t_s, w.left_rad, w.right_rad, w.left_radps, w.right_radps});
      if (loc.initialized() && w.t_s > 2.0) {
        const auto& s = loc.ekf().state();
        run.max_error_m =
            std::max(run.max_error_m, std::hypot(s(0) - sim.truth().x, s(1) - sim.truth().y));
      }
    }
    for (const auto& s : sim.takeScans())
      loc.addScan(
          {s.stamp_s, s.scan_time_s, s.range_m, s.bearing_rad, std::vector<int>(s.id.size(), -1)});
    sim.takePoses();
    sim.takeSonar();
    sim.takeLaser();
    const auto& h = loc.mapHealth();
    if (h.reflectors().count(watch)) {
      const auto& r = h.reflectors().at(watch);
      if (r.state == ReflectorHealth::State::kMoved && run.first_moved_t < 0) run.first_moved_t = t;
      if (r.state == ReflectorHealth::State::kMoved) run.moved_offset = r.offset;
      if (r.state == ReflectorHealth::State::kMissing && run.first_missing_t < 0)
        run.first_missing_t = t;
    }
    const auto unmapped = h.unmapped();
    if (!unmapped.empty()) {
      if (run.first_unmapped_t < 0) run.first_unmapped_t = t;
      run.unmapped_at = unmapped.front().position;
    }
    for (const auto& p : h.problems(sim.time())) {
      const std::string head = p.substr(0, p.find(" (") == std::string::npos ? 24 : p.find(" ("));
      bool known = false;
      for (const auto& q : run.problems) known |= q.substr(0, 12) == head.substr(0, 12);
      if (!known) run.problems.push_back(p);
    }
  }
  run.excluded = loc.stats().excluded_moved;
  run.final_problems = loc.mapHealth().problems(sim.time());
  return run;
}

nav_world::World fig9() {
  using namespace nav_world;
  return loadWorld(std::string(NAV_WORLD_DIR) + "/fig9.yaml",
                   kRoom | kRobot | kStart | kGoal | kObstacles | kReflectors | kSensors, 0);
}

std::map<int, Eigen::Vector2d> mapOf(const nav_world::World& w) {
  std::map<int, Eigen::Vector2d> m;
  for (const auto& r : w.reflectors) m[r.id] = r.position_m;
  return m;
}

TEST(MapHealth, AnUntouchedMapGivesNoReport) {
  const auto w = fig9();
  for (unsigned seed : {1u, 2u}) {
    const Outcome run = drive(w, mapOf(w), 120.0, 3, seed);
    EXPECT_TRUE(run.problems.empty()) << run.problems.front();
    EXPECT_EQ(run.excluded, 0);
    EXPECT_LT(run.max_error_m, 0.005);
  }
}

TEST(MapHealth, AReflectorKnockedFiveCentimetresIsFoundAndLeftOut) {
  auto w = fig9();
  const auto map = mapOf(w);
  nav_world::Disturbance d;
  d.kind = nav_world::Disturbance::Kind::kReflectorMove;
  d.t_s = 20.0;
  d.reflector_id = 3;  // (0, 5)
  d.dx_m = 0.03;
  d.dy_m = -0.04;
  w.disturbances = {d};
  // The offset is the last 4 s of placements (the forgetting), so one drive's figure is one
  // draw of the range noise along the ray (3 %, 5-10 cm per observation at 2-3.5 m): over
  // seeds 1-12 x is 30.0 +- 2.9 mm, y -39.4 +- 1.0 mm. Each drive is held to 10 mm, the
  // mean of ten to 2 mm (a bias of the estimate).
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const int seeds = 10;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Outcome run = drive(w, map, 60.0, 3, static_cast<unsigned>(seed));
    ASSERT_GT(run.first_moved_t, 0.0) << "seed " << seed << ": never found moved";
    std::printf(
        "seed %2d: moved at %.2f s, offset (%.4f, %.4f), %ld observations left out, max error "
        "%.2f mm\n",
        seed, run.first_moved_t, run.moved_offset.x(), run.moved_offset.y(), run.excluded,
        1000 * run.max_error_m);
    EXPECT_GT(run.first_moved_t, 20.0) << "seed " << seed;
    EXPECT_LT(run.first_moved_t, 30.0) << "seed " << seed << ": within 10 s";
    EXPECT_LT((run.moved_offset - Eigen::Vector2d(0.03, -0.04)).norm(), 0.01) << "seed " << seed;
    sum += run.moved_offset;
    EXPECT_GT(run.excluded, 0) << "seed " << seed << ": left out of the fix";
    EXPECT_LT(run.max_error_m, 0.01) << "seed " << seed;
    ASSERT_EQ(run.final_problems.size(), 1u) << "seed " << seed;
    EXPECT_NE(run.final_problems.front().find("reflector 3 moved 0.0"), std::string::npos)
        << run.final_problems.front();
    EXPECT_NE(run.final_problems.front().find("left out of the fix"), std::string::npos)
        << run.final_problems.front();
  }
  const Eigen::Vector2d mean = sum / seeds;
  std::printf("mean offset over %d seeds (%.4f, %.4f)\n", seeds, mean.x(), mean.y());
  EXPECT_LT((mean - Eigen::Vector2d(0.03, -0.04)).norm(), 0.002);
}

TEST(MapHealth, AReflectorTakenAwayIsReportedMissing) {
  auto w = fig9();
  const auto map = mapOf(w);
  nav_world::Disturbance d;
  d.kind = nav_world::Disturbance::Kind::kReflectorRemove;
  d.t_s = 20.0;
  d.reflector_id = 6;
  w.disturbances = {d};
  const Outcome run = drive(w, map, 40.0, 6);
  ASSERT_GT(run.first_missing_t, 0.0) << "never reported";
  std::printf("missing at %.2f s, max error %.2f mm\n", run.first_missing_t,
              1000 * run.max_error_m);
  EXPECT_GT(run.first_missing_t, 23.0);
  EXPECT_LT(run.first_missing_t, 24.5);
  EXPECT_LT(run.max_error_m, 0.01);
  ASSERT_FALSE(run.problems.empty());
  EXPECT_NE(run.problems.front().find("reflector 6 not seen"), std::string::npos)
      << run.problems.front();
}

TEST(MapHealth, AReflectorTheMapLacksIsReportedUnmapped) {
  auto w = fig9();
  const auto map = mapOf(w);
  w.reflectors.push_back({9, {3.8, 5.5}});  // on the wall, not in the localizer's map
  const Outcome run = drive(w, map, 20.0, 9);
  ASSERT_GT(run.first_unmapped_t, 0.0);
  std::printf("unmapped at %.2f s, at (%.3f, %.3f)\n", run.first_unmapped_t, run.unmapped_at.x(),
              run.unmapped_at.y());
  EXPECT_LT(run.first_unmapped_t, 10.0);
  EXPECT_LT((run.unmapped_at - Eigen::Vector2d(3.8, 5.5)).norm(), 0.1);
  EXPECT_LT(run.max_error_m, 0.01);
}

}  // namespace
