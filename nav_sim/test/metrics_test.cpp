#include "nav_sim/metrics.h"
#include "nav_sim/render.h"

#include <gtest/gtest.h>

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

  const std::string dir = NAV_SIM_ARTIFACT_DIR;
  EXPECT_TRUE(writeOccupancyImage(world, dir + "/fig9_occupancy.png"));
  EXPECT_TRUE(writePathImage(world, r, dir + "/fig9_handmade_path.png"));
  EXPECT_TRUE(writeErrorPlot(world, r, dir + "/fig9_handmade_error.png"));
  EXPECT_TRUE(std::ifstream(dir + "/fig9_occupancy.png").good());
}

}  // namespace
}  // namespace nav_sim
