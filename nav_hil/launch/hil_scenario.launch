<!-- hil.launch plus nav_sim's scenario_monitor (metrics.json and PNGs into out_dir) and
     optionally an lcm-logger log of the link. Started by nav_sim's run_scenario with its
     launch option set to nav_hil/hil_scenario.launch; takes the arguments that
     run_scenario passes to every scenario launch. -->
<launch>
  <arg name="world"/>
  <arg name="out_dir"/>
  <arg name="timeout_s" default="120.0"/>
  <arg name="seed" default="1"/>
  <arg name="method" default="exact"/>
  <arg name="real_time_factor" default="1.0" doc="ignored: hardware in the loop is real time"/>
  <arg name="record_bag" default="false"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <arg name="loss" default="0.0"/>
  <arg name="lcm_log" default="false" doc="write out_dir/link.lcmlog with lcm-logger"/>
  <include file="$(find nav_hil)/launch/hil.launch">
    <!-- sim_link, the recorder, and the monitor, which listens once the planner is
         connected -->
    <arg name="start_truth_subscribers" value="$(eval 3 if arg('record_bag') else 2)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
    <arg name="loss" value="$(arg loss)"/>
  </include>
  <node if="$(arg lcm_log)" pkg="nav_drivers" type="lcm_logger" name="lcm_logger"
        args="$(arg lcm_url) $(arg out_dir)/link.lcmlog"/>
  <node if="$(arg record_bag)" pkg="rosbag" type="record" name="recorder"
        args="-b 1024 -O $(arg out_dir)/run.bag /joint_states /odom /nav200/reflectors /nav200/pose /pose /ground_truth /plan /wheel_cmd /diagnostics"/>
  <node pkg="nav_sim" type="scenario_monitor" name="scenario_monitor" required="true" output="screen">
    <param name="world_file" value="$(arg world)"/>
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="timeout_s" value="$(arg timeout_s)"/>
  </node>
</launch>
