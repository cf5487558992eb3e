<?xml version="1.0"?>
<package format="2">
  <name>nav_sim</name>
  <version>0.1.0</version>
  <description>
    Workstation side. The stack's simulator (differential drive, NAV200, ultrasonic ring,
    LMS291, the paper's disturbances), the whole-stack launch files on it, run_scenario with
    its metrics and images, the soak, evaluate_localization, and rviz's configuration.
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>eigen</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_drivers</depend>
  <depend>nav_kalman</depend>
  <depend>nav_msgs</depend>
  <depend>nav_ros_util</depend>
  <depend>nav_stack_msgs</depend>
  <depend>nav_tangent</depend>
  <depend>nav_world</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>rosgraph_msgs</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <build_depend>libopencv-dev</build_depend>
  <exec_depend>libopencv-imgcodecs406</exec_depend>

  <exec_depend>nav_bringup</exec_depend>
  <exec_depend>nav_description</exec_depend>
  <exec_depend>nav_fuzzy</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
