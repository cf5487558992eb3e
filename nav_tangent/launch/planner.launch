<!-- Loads the Tangent planner into a running nodelet manager. -->
<launch>
  <arg name="manager" default="nav_manager"/>
  <arg name="world_file" doc="nav_world file: the robot's radius, the room, known obstacles, the route"/>
  <arg name="route_from_world" default="false"/>
  <node pkg="nodelet" type="nodelet" name="planner" args="load nav_tangent/PlannerNodelet $(arg manager)"
        output="screen">
    <rosparam command="load" file="$(find nav_tangent)/config/planner.yaml"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="route_from_world" value="$(arg route_from_world)"/>
  </node>
</launch>
