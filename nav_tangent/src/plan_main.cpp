// rosrun nav_tangent plan --world W.yaml [--method exact|paper] [--known-only]
//
// Plans from the world's start through its route (or to its goal) around its obstacles,
// inflated by the robot radius, and prints one JSON object (nav_tangent/json.h) with the
// path sampled at most 1 cm apart. No ROS master needed. On bad input: one line on stderr
// ("plan: TAG: reason") and exit code 1 (2 for bad arguments).
#include <cstring>
#include <iostream>
#include <string>

#include <nav_world/world.h>

#include "nav_tangent/json.h"
#include "nav_tangent/planner.h"

namespace {

int usage(const std::string& why) {
  std::cerr << "plan: " << why
            << " (usage: plan --world W.yaml [--method exact|paper] [--known-only])" << std::endl;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string world_path;
  std::string method = "exact";
  bool known_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--world" && i + 1 < argc) {
      world_path = argv[++i];
    } else if (arg == "--method" && i + 1 < argc) {
      method = argv[++i];
    } else if (arg == "--known-only") {
      known_only = true;
    } else if (arg == "-h" || arg == "--help") {
      std::cout << "plan --world W.yaml [--method exact|paper] [--known-only]\n"
                   "  Prints the planned path as JSON: length, path (<= 1 cm apart), segments.\n";
      return 0;
    } else {
      return usage("unknown argument '" + arg + "'");
    }
  }
  if (world_path.empty()) return usage("--world is required");
  if (method != "exact" && method != "paper") return usage("--method must be exact or paper");

  try {
    using namespace nav_world;
    const World world = loadWorld(world_path, kRobot | kStart | kGoal | kObstacles | kRoom, kRoom);
    nav_tangent::PlannerOptions options;
    options.method = method == "exact" ? nav_tangent::Method::kExact : nav_tangent::Method::kPaper;
    options.robot_radius_m = world.robot.radius_m;
    if (world.has(kRoom)) {
      options.room_xmin_ymin_xmax_ymax = {world.room.x_min_m, world.room.y_min_m,
                                          world.room.x_max_m, world.room.y_max_m};
    }
    std::vector<nav_tangent::Circle> obstacles;
    for (const auto& o : world.obstacles) {
      if (!known_only || o.known) obstacles.push_back({o.center_m, o.radius_m});
    }
    const nav_tangent::Planner planner(options);
    const auto result = planner.plan(world.start.position(), world.route, obstacles);
    if (!result.ok()) {
      std::cerr << "plan: " << nav_tangent::toString(result.status) << ": " << result.message
                << std::endl;
      return 1;
    }
    std::cout << nav_tangent::toJson(result.path, 0.01) << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "plan: TANGENT_BAD_WORLD: " << e.what() << std::endl;
    return 1;
  }
}
