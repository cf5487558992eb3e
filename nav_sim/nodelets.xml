<library path="lib/libnav_sim_nodelet">
  <class name="nav_sim/SimulatorNodelet" type="nav_sim::SimulatorNodelet" base_class_type="nodelet::Nodelet">
    <description>
      Simulated robot: /clock, /joint_states, /odom, tf odom->base_link, /nav200/reflectors,
      /nav200/pose, /sonar, /scan, /ground_truth, /obstacles out; /wheel_cmd, /cmd_vel in.
    </description>
  </class>
</library>
