<library path="lib/libnav_tangent_nodelet">
  <class name="nav_tangent/PlannerNodelet" type="nav_tangent::PlannerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Tangent planner: /pose, /move_base_simple/goal, /route, /obstacles in;
      /plan (nav_msgs/Path, latched), /plan_markers, /diagnostics out.
    </description>
  </class>
  <class name="nav_tangent/ObstacleDetectorNodelet" type="nav_tangent::ObstacleDetectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Obstacle detection: /scan and /sonar in (placed by tf at their stamps);
      /obstacles (nav_stack_msgs/CircleObstacleArray, latched), /obstacle_markers,
      /diagnostics out.
    </description>
  </class>
</library>
