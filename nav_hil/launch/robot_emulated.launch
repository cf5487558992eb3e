<!-- The robot PC's own configuration, nav_bringup/robot.launch unchanged, on emulated
     devices: the motor microcontroller and the ultrasonic board (mcu_emulator, over real
     LCM UDP: run it in a private network namespace, or with ttl=0 on a network of your
     own, ../shared/ROS_ON_DEBIAN.md item 9), and the NAV200 (positioning mode, or a
     NAV350-class device in landmark mode) and the LMS291 on pseudo-terminals
     (sick_emulator). Wall-clock time, as on the robot.

     The serial emulators answer from a simulator of their own in the world (the robot on
     a slow circle from the world's start), not yet from where the emulated base drives:
     this configuration shows that robot.launch comes up as a whole (nodes, parameters,
     tf, drivers feeding the localizer; test/robot_launch.test), not a route. -->
<launch>
  <arg name="world" default="$(find nav_world)/worlds/fig9.yaml"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <arg name="links" default="$(optenv ROS_HOME /tmp)"
       doc="folder of the pty links (robot_nav200_pty, robot_lms291_pty: not the names the driver rostests use beside it)"/>
  <arg name="nav200_protocol" default="nav200" doc="nav200 | nav350_landmark"/>
  <arg name="lms291" default="true"/>
  <arg name="seed" default="1"/>
  <arg name="faults" default="" doc="sick_emulator fault options, e.g. --corrupt 0.03"/>
  <arg name="nav350_device_ids" default="false"
       doc="landmark mode: true: the emulated device numbers the reflectors as the world does; false: unlabelled (a device without a landmark layout), the localizer matches the constellation against the map"/>
  <arg name="nav200_device" value="$(eval 'nav200' if arg('nav200_protocol') == 'nav200' else 'nav350')"/>

  <node pkg="nav_hil" type="mcu_emulator" name="mcu_emulator" output="screen"
        args="--lcm-url $(arg lcm_url) --seed $(arg seed)" required="true"/>
  <node pkg="nav_hil" type="sick_emulator" name="nav200_emulator" output="screen" required="true"
        args="--device $(arg nav200_device) --link $(arg links)/robot_nav200_pty --world $(arg world) --seed $(arg seed) $(arg faults)"/>
  <node if="$(arg lms291)" pkg="nav_hil" type="sick_emulator" name="lms291_emulator"
        output="screen" required="true"
        args="--device lms291 --link $(arg links)/robot_lms291_pty --world $(arg world) --seed $(arg seed) $(arg faults)"/>

  <include file="$(find nav_bringup)/launch/robot.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
    <arg name="nav200_port" value="$(arg links)/robot_nav200_pty"/>
    <arg name="lms291_port" value="$(arg links)/robot_lms291_pty"/>
    <arg name="nav200_protocol" value="$(arg nav200_protocol)"/>
    <arg name="lms291" value="$(arg lms291)"/>
  </include>
  <param name="nav200/use_device_ids" value="$(arg nav350_device_ids)"/>
</launch>
