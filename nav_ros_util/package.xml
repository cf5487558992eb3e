<?xml version="1.0"?>
<package format="2">
  <name>nav_ros_util</name>
  <version>0.1.0</version>
  <description>
    ROS-side helpers shared by the stack's nodelets: strict parameter loading that fails
    on a missing, unknown or out-of-range parameter and names it (from the parameter
    server, or from a node's parameter files without a master), and the nodelet that
    wraps one ROS wrapper object; the nodelet manager launch that hosts every nodelet
    (launch/manager.launch), on the robot and on the simulator.
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>nodelet</depend>
  <depend>roscpp</depend>
  <depend>xmlrpcpp</depend>
  <depend>yaml-cpp</depend>

  <!-- scripts/check_network -->
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
</package>
