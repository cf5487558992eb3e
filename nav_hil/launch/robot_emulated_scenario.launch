<!-- robot_emulated.launch (nav_bringup/robot.launch unchanged on closed-loop device
     emulators) plus nav_sim's scenario_monitor (metrics.json and PNGs into out_dir), for
     nav_sim's run_scenario with its launch option set to
     nav_hil/robot_emulated_scenario.launch; takes the arguments that run_scenario passes to
     every scenario launch. Real time, in a private network namespace (the README). -->
<launch>
  <arg name="world"/>
  <arg name="out_dir"/>
  <arg name="timeout_s" default="120.0"/>
  <arg name="seed" default="1"/>
  <arg name="method" default="exact"/>
  <arg name="controller" default="track"/>
  <arg name="real_time_factor" default="1.0" doc="ignored: the emulated robot is real time"/>
  <arg name="record_bag" default="false"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <arg name="links" default="$(arg out_dir)" doc="folder of the pty links"/>
  <arg name="nav200_protocol" default="nav200" doc="nav200 | nav350_landmark"/>
  <arg name="lms291" default="true"/>
  <arg name="faults" default=""/>
  <arg name="nav200_faults" default=""/>
  <arg name="loss" default="0.0"/>
  <include file="$(find nav_hil)/launch/robot_emulated.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
    <arg name="links" value="$(arg links)"/>
    <arg name="nav200_protocol" value="$(arg nav200_protocol)"/>
    <arg name="lms291" value="$(arg lms291)"/>
    <arg name="faults" value="$(arg faults)"/>
    <arg name="nav200_faults" value="$(arg nav200_faults)"/>
    <arg name="loss" value="$(arg loss)"/>
  </include>
  <node if="$(arg record_bag)" pkg="rosbag" type="record" name="recorder"
        args="-b 1024 -O $(arg out_dir)/run.bag /joint_states /odom /nav200/reflectors /nav200/pose /scan /sonar /sim/sonar /pose /ground_truth /plan /obstacles /wheel_cmd /diagnostics"/>
  <node pkg="nav_sim" type="scenario_monitor" name="scenario_monitor" required="true" output="screen">
    <param name="world_file" value="$(arg world)"/>
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="timeout_s" value="$(arg timeout_s)"/>
    <param name="wall_clock" value="true"/>
  </node>
</launch>
