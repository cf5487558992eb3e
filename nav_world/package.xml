<?xml version="1.0"?>
<package format="2">
  <name>nav_world</name>
  <version>0.1.0</version>
  <description>
    The world file loader shared by the planner, the localizer and the simulator:
    room, robot geometry, start, goal or route, obstacles, reflector map, sensors and
    disturbances, in metres and radians. ROS-free (yaml-cpp, Eigen).
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>eigen</depend>
  <depend>yaml-cpp</depend>

  <test_depend>rosunit</test_depend>
</package>
