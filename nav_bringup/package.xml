<?xml version="1.0"?>
<package format="2">
  <name>nav_bringup</name>
  <version>0.1.0</version>
  <description>
    Robot side. robot.launch (the real robot: the LCM bridge, the SICK serial drivers and
    the navigation in one nodelet manager, on the wall clock) and navigation.launch (the
    localizer, obstacle detection, the planner and the controller), which nav_sim's and
    nav_hil's launch files include too. Installing this package installs everything a
    robot PC runs, and nothing of the simulator.
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <exec_depend>nav_description</exec_depend>
  <exec_depend>nav_drivers</exec_depend>
  <exec_depend>nav_fuzzy</exec_depend>
  <exec_depend>nav_kalman</exec_depend>
  <exec_depend>nav_ros_util</exec_depend>
  <exec_depend>nav_tangent</exec_depend>
  <exec_depend>nav_world</exec_depend>
  <exec_depend>nodelet</exec_depend>
</package>
