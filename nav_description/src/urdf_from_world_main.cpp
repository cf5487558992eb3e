// urdf_from_world WORLD.yaml: prints the robot's URDF, generated from the world file's
// robot and sensors sections (description.launch runs it for robot_description).
#include <cstdio>
#include <exception>
#include <string>

#include <nav_world/world.h>

#include "nav_description/urdf.h"

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr,
                 "usage: urdf_from_world WORLD.yaml\n"
                 "  prints the URDF of the world's robot (base, wheels, NAV200, LMS291 and\n"
                 "  sonar mounts) to stdout\n");
    return argc == 2 ? 0 : 2;
  }
  try {
    const auto world = nav_world::loadWorld(argv[1], nav_world::kRobot | nav_world::kSensors);
    std::fputs(nav_description::urdfFromWorld(world).c_str(), stdout);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "urdf_from_world: URDF_WORLD_ERROR: %s\n", e.what());
    return 1;
  }
}
