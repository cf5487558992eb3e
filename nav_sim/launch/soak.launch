<!-- A soak run (scripts/soak.sh, through run_scenario with this launch file): the
     whole stack on the simulator, driving the world's route as laps for `minutes` of wall
     time, watched by soak_monitor (the required node: writes metrics.json, soak.png). -->
<launch>
  <arg name="world"/>
  <arg name="out_dir"/>
  <arg name="minutes" default="60" doc="wall time"/>
  <arg name="lap_timeout_s" default="180" doc="sim time a lap may take"/>
  <arg name="real_time_factor" default="0.0"/>
  <arg name="num_worker_threads" default="1"/>
  <!-- run_scenario passes these to every scenario launch. -->
  <arg name="timeout_s" default="0" doc="unused: the soak ends after `minutes`"/>
  <arg name="seed" default="1"/>
  <arg name="method" default="exact"/>
  <arg name="record_bag" default="false" doc="unused"/>
  <include file="$(find nav_sim)/launch/sim.launch">
    <!-- The monitor measures from its first /ground_truth: the clock waits for it. -->
    <arg name="start_truth_subscribers" value="1"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="sync_period_s" value="0.01"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="num_worker_threads" value="$(arg num_worker_threads)"/>
    <arg name="robot_state_publisher" value="false"/>
    <arg name="clock_publish_period_s" value="0.05"/>
  </include>
  <node pkg="nav_sim" type="soak_monitor" name="soak_monitor" required="true" output="screen">
    <param name="world_file" value="$(arg world)"/>
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="minutes" value="$(arg minutes)"/>
    <param name="lap_timeout_s" value="$(arg lap_timeout_s)"/>
  </node>
</launch>
