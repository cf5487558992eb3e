<!-- The whole stack on the simulator, in one nodelet manager: simulator, EKF localizer,
     obstacle detection, Tangent planner (planning the world's route once the robot is
     localized, replanning as obstacles are found) and fuzzy controller, with sim time. The
     navigation is nav_bringup's navigation.launch, as on the robot (nav_bringup's
     robot.launch, with the bridge and the drivers in the simulator's place). -->
<launch>
  <arg name="world" default="$(find nav_world)/worlds/fig9.yaml" doc="nav_world file"/>
  <arg name="manager" default="nav_manager"/>
  <arg name="real_time_factor" default="1.0" doc="0: as fast as the stack keeps up"/>
  <arg name="sync_period_s" default="0.0" doc="lock-step with the controller every this many s (0: off)"/>
  <arg name="seed" default="1"/>
  <arg name="method" default="exact" doc="planner: exact | paper"/>
  <arg name="controller" default="track" doc="controller: track | paper"/>
  <arg name="route_from_world" default="true"
       doc="plan the world's route once localized (false: wait for a goal on /move_base_simple/goal)"/>
  <arg name="publish_laser" default="true"/>
  <arg name="num_worker_threads" default="4"/>
  <arg name="start_subscribers" default="1" doc="the clock starts when this many listen to the sensors"/>
  <arg name="start_truth_subscribers" default="0" doc="... and this many to /ground_truth (a monitor)"/>
  <arg name="clock_publish_period_s" default="0.01" doc="/clock at most this often (sim s)"/>
  <arg name="robot_state_publisher" default="true"
       doc="the wheel frames (tf) from /joint_states; the sensor frames come whenever detection runs"/>
  <arg name="obstacles" default="detector"
       doc="detector: nav_tangent's detection on /scan and /sonar; oracle: the simulator publishes them from the world"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find nav_ros_util)/launch/manager.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </include>

  <node pkg="nodelet" type="nodelet" name="simulator" args="load nav_sim/SimulatorNodelet $(arg manager)" output="screen">
    <param name="world_file" value="$(arg world)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="sync_period_s" value="$(arg sync_period_s)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="publish_laser" value="$(arg publish_laser)"/>
    <param name="start_subscribers" value="$(arg start_subscribers)"/>
    <!-- robot_state_publisher (below) listens to /joint_states as well, for the wheel
         frames (robot_state_publisher:=true). -->
    <param name="start_joint_state_subscribers"
           value="$(eval arg('start_subscribers') + (1 if arg('robot_state_publisher') else 0))"/>
    <param name="start_truth_subscribers" value="$(arg start_truth_subscribers)"/>
    <!-- The detector too, when it runs: under load it can join after the clock started. -->
    <param name="start_detector_subscribers" value="$(eval 1 if arg('obstacles') == 'detector' else 0)"/>
    <param name="clock_publish_period_s" value="$(arg clock_publish_period_s)"/>
    <!-- Lock-step (sync_period_s > 0) waits for the detector's report as well. -->
    <param name="detector_lag_s" value="$(eval 0.3 if arg('obstacles') == 'detector' else 0.0)"/>
    <param name="obstacle_oracle" value="$(eval arg('obstacles') == 'oracle')"/>
  </node>

  <include file="$(find nav_bringup)/launch/navigation.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="route_from_world" value="$(arg route_from_world)"/>
    <arg name="detector" value="$(eval arg('obstacles') == 'detector')"/>
    <arg name="use_laser" value="$(arg publish_laser)"/>
  </include>

  <!-- Detection places readings through the sensor frames: it needs them. -->
  <include file="$(find nav_description)/launch/description.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="robot_state_publisher" value="$(eval arg('robot_state_publisher') or arg('obstacles') == 'detector')"/>
    <arg name="wheel_tf" value="$(arg robot_state_publisher)"/>
  </include>
</launch>
