<?xml version="1.0"?>
<package format="2">
  <name>nav_fuzzy</name>
  <version>0.1.0</version>
  <description>
    The paper's fuzzy logic controller (Table 1) on fuzzylite, compiled to a look-up
    table, steering the two wheels along the plan; the `table` tool and the
    ControllerNodelet.
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>diagnostic_updater</depend>
  <depend>eigen</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>nav_ros_util</depend>
  <depend>nav_stack_msgs</depend>
  <depend>nav_tangent</depend>
  <depend>nav_world</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <build_depend>libfuzzylite-dev</build_depend>
  <exec_depend>libfuzzylite6.0</exec_depend>

  <test_depend>libopencv-dev</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
