<?xml version="1.0"?>
<package format="2">
  <name>nav_drivers</name>
  <version>0.1.0</version>
  <description>
    Hardware drivers of the stack: the LCM bridge to the motor/PWM microcontroller and the
    ultrasonic board (LcmBridgeNodelet, the nav_lcm types, a microcontroller emulator for
    hardware-in-the-loop runs), and the robot launch file.
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>

  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>lcm</depend>
  <depend>nav_msgs</depend>
  <depend>nav_ros_util</depend>
  <depend>nav_sim</depend>
  <depend>nav_stack_msgs</depend>
  <depend>nav_world</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2_ros</depend>

  <exec_depend>nav_fuzzy</exec_depend>
  <exec_depend>nav_kalman</exec_depend>
  <exec_depend>nav_tangent</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>

  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
