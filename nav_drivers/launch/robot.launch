<!-- The real robot: the LCM bridge to the motor microcontroller and the ultrasonic board,
     the EKF localizer, the Tangent planner and the fuzzy controller in one nodelet manager,
     wall-clock time. Mirrors nav_sim/launch/sim.launch, with the bridge in the simulator's
     place. The NAV200 and LMS291 serial drivers join here when they land (issue 8); until
     then /nav200/* must come from elsewhere (a bag, or the simulator's HIL launch). -->
<launch>
  <arg name="world" doc="nav_world file: room, reflector map, robot geometry, route"/>
  <arg name="manager" default="nav_manager"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <arg name="method" default="exact" doc="planner: exact | paper"/>
  <arg name="route_from_world" default="true" doc="plan the world's route once localized"/>
  <arg name="num_worker_threads" default="4"/>

  <param name="/use_sim_time" value="false"/>
  <param name="robot_description" textfile="$(find nav_sim)/urdf/robot.urdf"/>

  <include file="$(find nav_sim)/launch/manager.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </include>
  <include file="$(find nav_drivers)/launch/bridge.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world_file" value="$(arg world)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
  </include>
  <include file="$(find nav_kalman)/launch/localizer.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world_file" value="$(arg world)"/>
  </include>
  <include file="$(find nav_tangent)/launch/planner.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="world_file" value="$(arg world)"/>
    <arg name="route_from_world" value="$(arg route_from_world)"/>
  </include>
  <param name="planner/method" value="$(arg method)"/>
  <include file="$(find nav_fuzzy)/launch/controller.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
</launch>
