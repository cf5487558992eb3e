<!-- test_hil.py: a nodelet manager with only the LCM bridge (the watchdog test kills the
     manager) or the bridge replaying an lcm-logger log (file:// URL, listen only). -->
<launch>
  <arg name="world" default="$(find nav_world)/worlds/fig8.yaml"/>
  <arg name="lcm_url"/>
  <arg name="max_packet_age_s" default="0.5"/>
  <arg name="send_commands" default="true"/>
  <arg name="launch_prefix" default=""/>
  <param name="/use_sim_time" value="false"/>
  <include file="$(find nav_ros_util)/launch/manager.launch"/>
  <include file="$(find nav_drivers)/launch/bridge.launch">
    <arg name="world_file" value="$(arg world)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
    <arg name="max_packet_age_s" value="$(arg max_packet_age_s)"/>
    <arg name="send_commands" value="$(arg send_commands)"/>
    <arg name="launch_prefix" value="$(arg launch_prefix)"/>
  </include>
</launch>
