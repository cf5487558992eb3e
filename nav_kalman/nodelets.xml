<library path="lib/libnav_kalman_nodelet">
  <class name="nav_kalman/LocalizerNodelet" type="nav_kalman::LocalizerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      EKF localizer: /joint_states, /odom, /nav200/reflectors, /nav200/pose, /initialpose in;
      /pose, /pose_predicted, tf map->odom, /diagnostics out.
    </description>
  </class>
</library>
