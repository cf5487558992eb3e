<!-- Loads the fuzzy controller into a running nodelet manager. -->
<launch>
  <arg name="manager" default="nav_manager"/>
  <arg name="fll_file" default="$(find nav_fuzzy)/fll/paper_controller.fll"/>
  <arg name="world_file" doc="nav_world file: the robot's wheel base and wheel limits"/>
  <arg name="mode" default="track" doc="track (speed profile, feed-forward, fuzzy corrections) | paper"/>
  <arg name="plan" default="plan" doc="the plan topic followed (nav_msgs/Path)"/>
  <node pkg="nodelet" type="nodelet" name="controller"
        args="load nav_fuzzy/ControllerNodelet $(arg manager)" output="screen">
    <remap from="plan" to="$(arg plan)"/>
    <rosparam command="load" file="$(find nav_fuzzy)/config/controller.yaml"/>
    <param name="fll_file" value="$(arg fll_file)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="mode" value="$(arg mode)"/>
  </node>
</launch>
