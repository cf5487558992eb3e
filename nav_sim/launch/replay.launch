<!-- A recorded run (the run.bag of run_scenario with its record option) through the robot's own navigation
     (localizer, obstacle detector, planner, controller: nav_bringup's navigation.launch, no
     simulator): rosbag play of the recorded sensors on the bag's clock, the stack's outputs
     recorded to out_bag. The player is required: its end is the replay's end. Used by
     `rosrun nav_sim replay_run`. -->
<launch>
  <arg name="world" doc="the run's world file (run_scenario keeps a copy beside the bag)"/>
  <arg name="bag" doc="the recorded run"/>
  <arg name="out_bag" doc="the replay's outputs"/>
  <arg name="method" default="exact"/>
  <arg name="controller" default="track"/>
  <arg name="obstacles" default="detector"
       doc="detector: detection runs on the recorded /scan and /sonar; oracle: the recorded /obstacles are played"/>
  <arg name="rate" default="1.0" doc="playback rate (1: the recorded pace)"/>
  <arg name="inputs" default="/joint_states /odom /nav200/reflectors /nav200/pose /initialpose /scan /sonar /plan"
       doc="the recorded topics played (with the oracle: /obstacles in place of /scan /sonar)"/>
  <arg name="manager" default="nav_manager"/>
  <arg name="num_worker_threads" default="1"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find nav_ros_util)/launch/manager.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </include>
  <include file="$(find nav_bringup)/launch/navigation.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="detector" value="$(eval arg('obstacles') == 'detector')"/>
    <!-- The controller follows the recorded plans (played on /recorded/plan), so that its
         commands are compared on the inputs the live controller had; the replayed
         planner's /plan is compared with the recorded plans. -->
    <arg name="controller_plan" value="/recorded/plan"/>
  </include>
  <!-- The sensor frames, from the URDF, as in the live run (scenario.launch: no wheel
       frames). -->
  <include file="$(find nav_description)/launch/description.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="robot_state_publisher" value="true"/>
    <arg name="wheel_tf" value="false"/>
  </include>

  <!-- odom -> base_link, which the simulator (or the LCM bridge) broadcast live. -->
  <node pkg="nav_sim" type="odom_tf_relay" name="odom_tf_relay"/>

  <node pkg="rosbag" type="record" name="replay_recorder"
        args="-O $(arg out_bag) /pose /obstacles /plan /wheel_cmd /diagnostics"/>
  <!-- The recorded inputs of the stack, on the recorded clock; it starts once the stack
       and the recorder listen (the 2 s delay: the recorder subscribes to outputs only). -->
  <node pkg="rosbag" type="play" name="player" required="true"
        args="-q --clock --wait-for-subscribers -d 2 -r $(arg rate) $(arg bag) --topics $(arg inputs) /plan:=/recorded/plan"/>
</launch>
