<library path="lib/libnav_hil_nodelet">
  <class name="nav_hil/SimLinkNodelet" type="nav_hil::SimLinkNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Hardware-in-the-loop glue: the microcontroller emulator's true wheel speeds drive
      nav_sim's robot, and nav_sim's ultrasonic ranges feed the emulated ultrasonic board.
    </description>
  </class>
</library>
