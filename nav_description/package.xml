<?xml version="1.0"?>
<package format="2">
  <name>nav_description</name>
  <version>0.1.0</version>
  <description>
    Robot side. The robot's description: its URDF (base, wheels, the NAV200, LMS291 and
    ultrasonic mounts) and description.launch (robot_description and
    robot_state_publisher).
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <exec_depend>robot_state_publisher</exec_depend>
</package>
