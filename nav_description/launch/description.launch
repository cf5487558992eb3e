<!-- The robot's description: robot_description generated from the world file's robot and
     sensors sections (urdf_from_world: the world file is the only description of the
     robot's geometry and sensor mounts), and robot_state_publisher turning it into the
     sensor frames' tf (base_link -> nav200_link, laser_link, sonar_<i>_link) and the
     wheels' (from /joint_states). Included by nav_bringup's robot.launch and by nav_sim's
     sim.launch. -->
<launch>
  <arg name="world" doc="nav_world file: the robot and sensors sections"/>
  <arg name="robot_state_publisher" default="true" doc="false: robot_description only"/>
  <param name="robot_description" command="rosrun nav_description urdf_from_world $(arg world)"/>
  <node if="$(arg robot_state_publisher)" pkg="robot_state_publisher"
        type="robot_state_publisher" name="robot_state_publisher"/>
</launch>
