<!-- Loads the EKF localizer into a running nodelet manager. -->
<launch>
  <arg name="manager" default="nav_manager"/>
  <arg name="world_file" doc="nav_world file: reflector map, robot geometry, NAV200 mount"/>
  <node pkg="nodelet" type="nodelet" name="localizer"
        args="load nav_kalman/LocalizerNodelet $(arg manager)" output="screen">
    <rosparam command="load" file="$(find nav_kalman)/config/localizer.yaml"/>
    <param name="world_file" value="$(arg world_file)"/>
  </node>
</launch>
