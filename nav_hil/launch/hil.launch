<!-- Hardware in the loop: the whole stack drives through the real LCM bridge and real LCM
     (UDP multicast between processes) to the microcontroller emulator, which supplies the
     motors, encoders and sonar board. nav_sim supplies only the world: it moves the robot
     with the emulator's true wheel speeds (via SimLinkNodelet), and measures the NAV200
     and the sonar ranges there. Real time (the emulator runs on the wall clock).
     Run it in a private network namespace, or with ttl=0 on a network of your own
     (../shared/ROS_ON_DEBIAN.md, item 9). -->
<launch>
  <arg name="world" default="$(find nav_world)/worlds/fig8.yaml"/>
  <arg name="manager" default="nav_manager"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <arg name="loss" default="0.0" doc="emulated link loss, both ways, [0, 1)"/>
  <arg name="watchdog_s" default="0.3" doc="the microcontroller's watchdog period"/>
  <arg name="seed" default="1"/>
  <arg name="start_truth_subscribers" default="1"
       doc="the world's clock starts once this many listen to ground_truth: sim_link, and a scenario monitor and its recorder (hil_scenario.launch sets 2, or 3 with record_bag)"/>
  <arg name="method" default="exact"/>
  <arg name="num_worker_threads" default="4"/>
  <arg name="emulator" default="true" doc="false: start mcu_emulator yourself"/>

  <param name="/use_sim_time" value="true"/>
  <include file="$(find nav_ros_util)/launch/manager.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </include>

  <node pkg="nodelet" type="nodelet" name="simulator" args="load nav_sim/SimulatorNodelet $(arg manager)" output="screen">
    <param name="world_file" value="$(arg world)"/>
    <param name="real_time_factor" value="1.0"/>
    <param name="sync_period_s" value="0.0"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="publish_laser" value="false"/>
    <param name="start_subscribers" value="0"/>
    <param name="start_truth_subscribers" value="$(arg start_truth_subscribers)"/>
    <param name="hardware_in_the_loop" value="true"/>
    <!-- No laser here: obstacles come from the world as they come into sighting range. -->
    <param name="obstacle_oracle" value="true"/>
    <!-- the base is the bridge's: the simulator's own base outputs go aside -->
    <remap from="wheel_cmd" to="sim/wheel_truth"/>
    <remap from="cmd_vel" to="sim/cmd_vel"/>
    <remap from="joint_states" to="sim/joint_states"/>
    <remap from="odom" to="sim/odom"/>
    <remap from="sonar" to="sim/sonar"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="sim_link" args="load nav_hil/SimLinkNodelet $(arg manager)" output="screen">
    <param name="lcm_url" value="$(arg lcm_url)"/>
    <param name="world_file" value="$(arg world)"/>
  </node>
  <node if="$(arg emulator)" pkg="nav_hil" type="mcu_emulator" name="mcu_emulator" output="screen"
        args="--sim --lcm-url $(arg lcm_url) --loss $(arg loss) --seed $(arg seed) --watchdog-s $(arg watchdog_s)"/>

  <include file="$(find nav_drivers)/launch/bridge.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world_file" value="$(arg world)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
  </include>
  <include file="$(find nav_bringup)/launch/navigation.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="detector" value="false"/>
  </include>
</launch>
