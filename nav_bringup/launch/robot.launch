<!-- The real robot: the LCM bridge to the motor microcontroller and the ultrasonic board,
     the EKF localizer, obstacle detection (sonar ring and LMS291), the Tangent planner and
     the fuzzy controller in one nodelet manager,
     the SICK NAV200 and LMS291 serial drivers, wall-clock time. The navigation is
     navigation.launch, as in nav_sim's sim.launch, with the bridge and the drivers in the
     simulator's place. Parameters: nav_drivers/config/bridge.yaml, nav200.yaml,
     lms291.yaml. Needs nothing of the workstation side (nav_sim, nav_hil). -->
<launch>
  <arg name="world" doc="nav_world file: room, reflector map, robot geometry, route"/>
  <arg name="manager" default="nav_manager"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <arg name="method" default="exact" doc="planner: exact | paper"/>
  <arg name="controller" default="track" doc="controller: track | paper"/>
  <arg name="route_from_world" default="true" doc="plan the world's route once localized"/>
  <arg name="num_worker_threads" default="4"/>
  <arg name="nav200_port" default="/dev/ttyS0"/>
  <arg name="lms291_port" default="/dev/ttyS1"/>
  <arg name="lms291" default="true" doc="false: no laser scanner"/>
  <arg name="nav200_protocol" default="nav200"
       doc="nav200: its positioning-mode pose; nav350_landmark: raw reflectors (the localizer's own triangulation)"/>

  <param name="/use_sim_time" value="false"/>

  <include file="$(find nav_ros_util)/launch/manager.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </include>
  <include file="$(find nav_drivers)/launch/bridge.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world_file" value="$(arg world)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
  </include>
  <node pkg="nodelet" type="nodelet" name="nav200"
        args="load nav_drivers/Nav200DriverNodelet $(arg manager)" output="screen">
    <rosparam file="$(find nav_drivers)/config/nav200.yaml" command="load"/>
    <param name="port" value="$(arg nav200_port)"/>
    <param name="protocol" value="$(arg nav200_protocol)"/>
    <param name="world_file" value="$(arg world)"/>
  </node>
  <node if="$(arg lms291)" pkg="nodelet" type="nodelet" name="lms291"
        args="load nav_drivers/Lms291DriverNodelet $(arg manager)" output="screen">
    <rosparam file="$(find nav_drivers)/config/lms291.yaml" command="load"/>
    <param name="port" value="$(arg lms291_port)"/>
  </node>
  <include file="$(find nav_bringup)/launch/navigation.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="route_from_world" value="$(arg route_from_world)"/>
    <arg name="use_laser" value="$(arg lms291)"/>
  </include>
  <!-- A NAV200 in positioning mode: the localizer uses its poses. A landmark-mode device:
       the localizer fuses the raw reflectors itself. -->
  <param name="localizer/nav200_pose_mode" value="$(eval 'always' if arg('nav200_protocol') == 'nav200' else 'never')"/>
  <include file="$(find nav_description)/launch/description.launch">
    <arg name="world" value="$(arg world)"/>
  </include>
</launch>
