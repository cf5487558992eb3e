<!-- The robot PC's own configuration, nav_bringup/robot.launch unchanged, on emulated
     devices in closed loop: the motor microcontroller and the ultrasonic board
     (mcu_emulator, over real LCM UDP: run it in a private network namespace, or with ttl=0
     on a network of your own, ../shared/ROS_ON_DEBIAN.md item 9), and the NAV200
     (positioning mode, or a NAV350-class device in landmark mode) and the LMS291 on
     pseudo-terminals (sick_emulator).

     nav_sim's simulator is physics only, in a manager of its own: it moves the robot with
     the emulated motors' true wheel speeds (nav_hil/SimLinkNodelet, as in hil.launch),
     measures the sonar ranges for the emulated ultrasonic board, and sends where the robot
     is (NAV_SIM_TRUTH) to the SICK emulators, which answer from there: the NAV200 with its
     pose at the instant of each request, the NAV350 with its head's sweep, the LMS291 with
     the scan ray-cast in the world. Its own sensor outputs go aside (sim/...): everything
     the stack sees comes through robot.launch's drivers. Everything runs on the wall clock,
     as on the robot: the simulator stamps its truth with the wall time of its sim time
     (wall_clock, the epoch latched on /sim/epoch for the scenario monitor) and publishes no
     /clock. (On a simulated clock, a stall of the machine stopped ROS time while the
     emulated devices' clocks ran on: the drivers then stamped what came in meanwhile at
     the stalled time, 2-5 cm off the truth for a moment.) -->
<launch>
  <arg name="world" default="$(find nav_world)/worlds/fig9.yaml"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <arg name="links" default="$(optenv ROS_HOME /tmp)"
       doc="folder of the pty links (robot_nav200_pty, robot_lms291_pty: not the names the driver rostests use beside it)"/>
  <arg name="nav200_protocol" default="nav200" doc="nav200 | nav350_landmark"/>
  <arg name="lms291" default="true"/>
  <arg name="seed" default="1"/>
  <arg name="method" default="exact" doc="planner: exact | paper"/>
  <arg name="controller" default="track" doc="controller: track | paper"/>
  <arg name="faults" default="" doc="sick_emulator fault options for both devices, e.g. --corrupt 0.03"/>
  <arg name="nav200_faults" default="" doc="more for the NAV200's emulator alone, e.g. --vanish-at 5 --vanish-for 1"/>
  <arg name="loss" default="0.0" doc="emulated LCM link loss, both ways, [0, 1)"/>
  <arg name="nav350_device_ids" default="false"
       doc="landmark mode: true: the emulated device numbers the reflectors as the world does; false: unlabelled (a device without a landmark layout), the localizer matches the constellation against the map"/>
  <arg name="nav200_device" value="$(eval 'nav200' if arg('nav200_protocol') == 'nav200' else 'nav350')"/>

  <!-- The world: physics only. -->
  <!-- nav_ros_util's manager.launch: under scripts/sanitize.sh it preloads the sanitizer
       runtime (NAV_MANAGER_PREFIX), which the instrumented nodelets need. If it dies, the
       simulator's loader below (required) ends with it. -->
  <include file="$(find nav_ros_util)/launch/manager.launch">
    <arg name="manager" value="sim_manager"/>
    <arg name="num_worker_threads" value="2"/>
  </include>
  <node pkg="nodelet" type="nodelet" name="simulator" output="screen" required="true"
        args="load nav_sim/SimulatorNodelet sim_manager">
    <param name="world_file" value="$(arg world)"/>
    <param name="real_time_factor" value="1.0"/>
    <param name="sync_period_s" value="0.0"/>
    <param name="clock_step_s" value="0.002"/>
    <param name="wall_clock" value="true"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="publish_laser" value="false"/>
    <param name="start_subscribers" value="0"/>
    <param name="hardware_in_the_loop" value="true"/>
    <param name="obstacle_oracle" value="false"/>
    <remap from="wheel_cmd" to="sim/wheel_truth"/>
    <remap from="cmd_vel" to="sim/cmd_vel"/>
    <remap from="joint_states" to="sim/joint_states"/>
    <remap from="odom" to="sim/odom"/>
    <remap from="sonar" to="sim/sonar"/>
    <remap from="scan" to="sim/scan"/>
    <remap from="nav200/reflectors" to="sim/nav200/reflectors"/>
    <remap from="nav200/pose" to="sim/nav200/pose"/>
    <remap from="obstacles" to="sim/obstacles"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="sim_link" output="screen" required="true"
        args="load nav_hil/SimLinkNodelet sim_manager">
    <param name="lcm_url" value="$(arg lcm_url)"/>
    <param name="world_file" value="$(arg world)"/>
  </node>

  <!-- The devices. -->
  <node pkg="nav_hil" type="mcu_emulator" name="mcu_emulator" output="screen" required="true"
        args="--sim --lcm-url $(arg lcm_url) --loss $(arg loss) --seed $(arg seed)"/>
  <node pkg="nav_hil" type="sick_emulator" name="nav200_emulator" output="screen" required="true"
        args="--device $(arg nav200_device) --link $(arg links)/robot_nav200_pty --world $(arg world) --truth-lcm $(arg lcm_url) --seed $(arg seed) $(arg faults) $(arg nav200_faults)"/>
  <node if="$(arg lms291)" pkg="nav_hil" type="sick_emulator" name="lms291_emulator"
        output="screen" required="true"
        args="--device lms291 --link $(arg links)/robot_lms291_pty --world $(arg world) --truth-lcm $(arg lcm_url) --seed $(arg seed) $(arg faults)"/>

  <!-- The robot PC. -->
  <include file="$(find nav_bringup)/launch/robot.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="nav200_port" value="$(arg links)/robot_nav200_pty"/>
    <arg name="lms291_port" value="$(arg links)/robot_lms291_pty"/>
    <arg name="nav200_protocol" value="$(arg nav200_protocol)"/>
    <arg name="lms291" value="$(arg lms291)"/>
  </include>
  <param name="nav200/use_device_ids" value="$(arg nav350_device_ids)"/>
</launch>
