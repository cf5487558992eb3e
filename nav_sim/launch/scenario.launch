<!-- One scenario, headless, as fast as the stack keeps up: the whole stack on the
     simulator plus scenario_monitor, which writes metrics.json and PNGs into out_dir and
     ends the launch. Used by `rosrun nav_sim run_scenario`. -->
<launch>
  <arg name="world"/>
  <arg name="out_dir"/>
  <arg name="timeout_s" default="120.0" doc="sim time limit"/>
  <arg name="seed" default="1"/>
  <arg name="method" default="exact"/>
  <arg name="controller" default="track" doc="controller: track | paper"/>
  <arg name="real_time_factor" default="0.0"/>
  <!-- One worker thread: the lock-step chain (sim, localizer, controller) runs without
       hand-offs between threads, 12.9x real time on Fig. 9 vs 8.8x with four. -->
  <arg name="num_worker_threads" default="1"/>
  <arg name="robot_state_publisher" default="false"/>
  <arg name="obstacles" default="detector" doc="detector | oracle (see sim.launch)"/>
  <arg name="record_bag" default="false" doc="record the run to out_dir/run.bag"/>
  <!-- Timers (the controller's staleness check, diagnostics) need no finer clock. -->
  <arg name="clock_publish_period_s" default="0.05"/>
  <include file="$(find nav_sim)/launch/sim.launch">
    <!-- The monitor measures from its first /ground_truth: the clock waits for it (and for
         the recorder, which records /ground_truth too). -->
    <arg name="start_truth_subscribers" value="$(eval 2 if arg('record_bag') else 1)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="sync_period_s" value="0.01"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="controller" value="$(arg controller)"/>
    <!-- The laser is what detection mostly sees with; the oracle needs none. -->
    <arg name="publish_laser" value="$(eval arg('obstacles') == 'detector')"/>
    <arg name="obstacles" value="$(arg obstacles)"/>
    <arg name="num_worker_threads" value="$(arg num_worker_threads)"/>
    <arg name="robot_state_publisher" value="$(arg robot_state_publisher)"/>
    <arg name="start_subscribers" value="$(eval 2 if arg('record_bag') else 1)"/>
    <arg name="clock_publish_period_s" value="$(arg clock_publish_period_s)"/>
  </include>
  <node if="$(arg record_bag)" pkg="rosbag" type="record" name="recorder"
        args="-b 1024 -O $(arg out_dir)/run.bag /joint_states /odom /nav200/reflectors /nav200/pose /initialpose /scan /sonar /obstacles /pose /pose_predicted /ground_truth /plan /wheel_cmd /diagnostics"/>
  <node pkg="nav_sim" type="scenario_monitor" name="scenario_monitor" required="true" output="screen">
    <param name="world_file" value="$(arg world)"/>
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="timeout_s" value="$(arg timeout_s)"/>
  </node>
</launch>
