<?xml version="1.0"?>
<package format="2">
  <name>nav_sim</name>
  <version>0.1.0</version>
  <description>
    Simulator and whole-stack launch of the nav stack: the nodelet manager that hosts
    every algorithm nodelet, and (as it lands) the simulated robot and the paper's
    scenarios.
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <exec_depend>nodelet</exec_depend>

  <test_depend>nodelet</test_depend>

  <test_depend>roscpp</test_depend>
  <test_depend>rostest</test_depend>
</package>
