<?xml version="1.0"?>
<package format="2">
  <name>nav_description</name>
  <version>0.1.0</version>
  <description>
    Robot side. The robot's description, generated from the world file (urdf_from_world:
    base, wheels, and the NAV200, LMS291 and ultrasonic mounts of the world's robot and
    sensors sections), and description.launch (robot_description and
    robot_state_publisher).
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>nav_world</depend>

  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rosbash</exec_depend>

  <test_depend>python3-yaml</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>tf2_msgs</test_depend>
</package>
