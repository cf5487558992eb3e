<!-- Loads obstacle detection into a running nodelet manager: /scan and /sonar in,
     /obstacles out (what the planner reads). Needs tf from map to the sensor frames. -->
<launch>
  <arg name="manager" default="nav_manager"/>
  <arg name="world_file" default="" doc="nav_world file: the room's walls and known obstacles"/>
  <arg name="use_laser" default="true"/>
  <arg name="use_sonar" default="true"/>
  <node pkg="nodelet" type="nodelet" name="obstacle_detector"
        args="load nav_tangent/ObstacleDetectorNodelet $(arg manager)" output="screen">
    <rosparam command="load" file="$(find nav_tangent)/config/obstacle_detector.yaml"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="use_laser" value="$(arg use_laser)"/>
    <param name="use_sonar" value="$(arg use_sonar)"/>
  </node>
</launch>
