<!-- The robot's description: robot_description from the URDF, and robot_state_publisher
     turning it into the sensor frames' tf (base_link -> nav200_link, laser_link,
     sonar_<i>_link) and the wheels' (from /joint_states). Included by nav_bringup's
     robot.launch and by nav_sim's sim.launch. -->
<launch>
  <arg name="robot_state_publisher" default="true" doc="false: robot_description only"/>
  <param name="robot_description" textfile="$(find nav_description)/urdf/robot.urdf"/>
  <node if="$(arg robot_state_publisher)" pkg="robot_state_publisher"
        type="robot_state_publisher" name="robot_state_publisher"/>
</launch>
