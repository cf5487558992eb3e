<!-- The navigation nodelets, loaded into $(arg manager): the EKF localizer, obstacle
     detection (LMS291 and the ultrasonic ring), the Tangent planner and the fuzzy
     controller. Whatever supplies the sensors and drives the wheels (robot.launch: the
     LCM bridge and the serial drivers; nav_sim's sim.launch: the simulator; nav_hil's
     hil.launch: the simulator behind the microcontroller emulator) includes this file, so
     the three configurations run the same navigation. -->
<launch>
  <arg name="manager" default="nav_manager"/>
  <arg name="world" doc="nav_world file: reflector map, room, known obstacles, robot, route"/>
  <arg name="method" default="exact" doc="planner: exact | paper"/>
  <arg name="controller" default="track" doc="controller: track | paper"/>
  <arg name="route_from_world" default="true" doc="plan the world's route once localized"/>
  <arg name="detector" default="true" doc="false: obstacles come from elsewhere (an oracle)"/>
  <arg name="use_laser" default="true" doc="detection uses the LMS291 /scan (and /sonar)"/>
  <arg name="controller_plan" default="plan"
       doc="the topic the controller follows (a replay: the recorded plans, nav_sim replay.launch)"/>

  <!-- The controller first: the plan that comes once the robot is localized (the world's
       route) is driven at once. Loaded last, it came up 0.5 s after robot.launch's first
       plan on the emulators, and the robot stood for that long. -->
  <include file="$(find nav_fuzzy)/launch/controller.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="plan" value="$(arg controller_plan)"/>
    <arg name="world_file" value="$(arg world)"/>
    <arg name="mode" value="$(arg controller)"/>
  </include>
  <include file="$(find nav_kalman)/launch/localizer.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world_file" value="$(arg world)"/>
  </include>
  <include if="$(arg detector)" file="$(find nav_tangent)/launch/obstacle_detector.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world_file" value="$(arg world)"/>
    <arg name="use_laser" value="$(arg use_laser)"/>
  </include>
  <include file="$(find nav_tangent)/launch/planner.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world_file" value="$(arg world)"/>
    <arg name="route_from_world" value="$(arg route_from_world)"/>
  </include>
  <param name="planner/method" value="$(arg method)"/>
  <!-- With the detector: no plan while it is blind (not started, or silent for 1 s). -->
  <param name="planner/obstacles_max_age_s" value="$(eval 1.0 if arg('detector') else 0.0)"/>
</launch>
