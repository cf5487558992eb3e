// The robot's URDF from its world file: the world's robot and sensors sections are the
// only description of the robot's geometry and of the sensor mounts; robot_state_publisher
// turns this URDF into their tf. ROS-free.
#pragma once

#include <string>

#include <nav_world/world.h>

namespace nav_description {

/// The URDF of the world's robot: base_link (a cylinder of the robot's safety radius, for
/// rviz), the two wheels (continuous joints at +-wheel_base/2, wheel_radius), and fixed
/// joints to nav200_link (sensors.nav200), laser_link (sensors.lms291) and sonar_<i>_link
/// (sensors.sonar, nav_world::sonarMount). `world` must have been read with
/// nav_world::kRobot | nav_world::kSensors and have a sensors.nav200 section; throws
/// nav_world::WorldError otherwise.
std::string urdfFromWorld(const nav_world::World& world);

}  // namespace nav_description
