<library path="lib/libnav_drivers_nodelet">
  <class name="nav_drivers/LcmBridgeNodelet" type="nav_drivers::LcmBridgeNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      LCM bridge to the motor/PWM microcontroller and the ultrasonic board: /wheel_cmd or
      /cmd_vel to PWM motor commands (feed-forward + PI on encoder speed), encoders to
      /joint_states, /odom and odom->base_link, sonar to /sonar, status to diagnostics.
    </description>
  </class>
  <class name="nav_drivers/Nav200DriverNodelet" type="nav_drivers::Nav200DriverNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      SICK NAV200 on a serial port, positioning mode: reflector table from the world file,
      Pv requests with the odometry speed, /nav200/pose with a covariance from quality.
    </description>
  </class>
  <class name="nav_drivers/Lms291DriverNodelet" type="nav_drivers::Lms291DriverNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      SICK LMS291 on a serial port: baud switch, continuous output, /scan.
    </description>
  </class>
</library>
