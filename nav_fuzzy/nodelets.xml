<library path="lib/libnav_fuzzy_nodelet">
  <class name="nav_fuzzy/ControllerNodelet" type="nav_fuzzy::ControllerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Fuzzy controller (paper Table 1): /plan, /pose, /pose_predicted in;
      /wheel_cmd (nav_stack_msgs/WheelSpeeds), /cmd_vel, /diagnostics out.
    </description>
  </class>
</library>
