<?xml version="1.0"?>
<package format="2">
  <name>nav_stack_msgs</name>
  <version>0.1.0</version>
  <description>
    Messages of the nav stack: NAV200 reflector scans, circular obstacles and
    differential-drive wheel speed commands.
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>

  <test_depend>roscpp</test_depend>
  <test_depend>rosunit</test_depend>
</package>
