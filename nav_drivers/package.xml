<?xml version="1.0"?>
<package format="2">
  <name>nav_drivers</name>
  <version>0.1.0</version>
  <description>
    Robot side. Hardware drivers of the stack: the LCM bridge to the motor/PWM
    microcontroller and the ultrasonic board (LcmBridgeNodelet, the nav_lcm types), and the
    SICK NAV200 / NAV350 and LMS291 serial drivers. Their emulators and the
    hardware-in-the-loop link are nav_hil's (workstation side).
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
  <depend>nav_stack_msgs</depend>
  <depend>nav_world</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2_ros</depend>

  <exec_depend>rosbag</exec_depend>

  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
