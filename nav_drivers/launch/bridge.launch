<!-- LcmBridgeNodelet in an existing nodelet manager: the robot's base over LCM.
     Parameters: config/bridge.yaml (units and ranges there). -->
<launch>
  <arg name="manager" default="nav_manager"/>
  <arg name="world_file" doc="nav_world file: robot geometry and limits"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <arg name="max_packet_age_s" default="0.5" doc="0 when replaying an LCM log"/>
  <arg name="send_commands" default="true" doc="false when replaying an LCM log"/>
  <arg name="launch_prefix" default="" doc="e.g. a delay before the load"/>
  <node pkg="nodelet" type="nodelet" name="bridge"
        args="load nav_drivers/LcmBridgeNodelet $(arg manager)" output="screen"
        launch-prefix="$(arg launch_prefix)">
    <rosparam file="$(find nav_drivers)/config/bridge.yaml" command="load"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/>
    <param name="max_packet_age_s" value="$(arg max_packet_age_s)"/>
    <param name="send_commands" value="$(arg send_commands)"/>
  </node>
</launch>
