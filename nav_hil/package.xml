<?xml version="1.0"?>
<package format="2">
  <name>nav_hil</name>
  <version>0.1.0</version>
  <description>
    Workstation side. The device emulators (the motor/sonar microcontroller on LCM, the
    SICK NAV200, NAV350 and LMS291 on pseudo-terminals, fed by nav_sim's simulator or by a
    recording of a real run), the hardware-in-the-loop link (SimLinkNodelet) and launch
    files, and the tests of nav_drivers' drivers against the emulators.
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>

  <depend>lcm</depend>
  <depend>nav_drivers</depend>
  <depend>nav_msgs</depend>
  <depend>nav_ros_util</depend>
  <depend>nav_sim</depend>
  <depend>nav_stack_msgs</depend>
  <depend>nav_world</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>

  <exec_depend>nav_bringup</exec_depend>
  <!-- scripts/footprint -->
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rospy</exec_depend>

  <test_depend>diagnostic_msgs</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>rosnode</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>tf2_msgs</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
