<?xml version="1.0"?>
<package format="2">
  <name>nav_tangent</name>
  <version>0.1.0</version>
  <description>
    The Tangent planner: exact shortest paths around circular obstacles (tangent graph,
    A*) and the paper's greedy Tangent method, with incremental replanning; the `plan`
    command-line tool and the PlannerNodelet.
  </description>
  <maintainer email="nav-stack@example.org">nav stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>eigen</depend>
  <depend>nav_world</depend>
  <build_depend>nlohmann-json-dev</build_depend>

  <test_depend>rosunit</test_depend>
</package>
