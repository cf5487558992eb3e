<!-- The robot's description: robot_description generated from the world file's robot and
     sensors sections (urdf_from_world: the world file is the only description of the
     robot's geometry and sensor mounts), and robot_state_publisher turning it into the
     sensor frames' tf (base_link -> nav200_link, laser_link, sonar_<i>_link) and the
     wheels' (from /joint_states). Included by nav_bringup's robot.launch and by nav_sim's
     sim.launch and replay.launch. -->
<launch>
  <arg name="world" doc="nav_world file: the robot and sensors sections"/>
  <arg name="robot_state_publisher" default="true" doc="false: robot_description only"/>
  <arg name="wheel_tf" default="true"
       doc="false: the sensor frames only (/tf_static), no wheel frames from /joint_states"/>
  <param name="robot_description" command="rosrun nav_description urdf_from_world $(arg world)"/>
  <node if="$(arg robot_state_publisher)" pkg="robot_state_publisher"
        type="robot_state_publisher" name="robot_state_publisher">
    <!-- Without wheel frames it does not listen to /joint_states at all: Debian's
         robot_state_publisher (1.15.2) looks tf_prefix up on the master for every message,
         two XML-RPC calls each. A headless run at 10x real time spent a third as much CPU
         in the master and robot_state_publisher as in the whole stack's nodelet manager. -->
    <remap unless="$(arg wheel_tf)" from="joint_states" to="joint_states_not_listened_to"/>
  </node>
</launch>
