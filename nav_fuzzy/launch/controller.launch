<!-- Loads the fuzzy controller into a running nodelet manager. -->
<launch>
  <arg name="manager" default="nav_manager"/>
  <arg name="fll_file" default="$(find nav_fuzzy)/fll/paper_controller.fll"/>
  <node pkg="nodelet" type="nodelet" name="controller"
        args="load nav_fuzzy/ControllerNodelet $(arg manager)" output="screen">
    <rosparam command="load" file="$(find nav_fuzzy)/config/controller.yaml"/>
    <param name="fll_file" value="$(arg fll_file)"/>
  </node>
</launch>
