<?xml version="1.0"?>
<!-- The paper's meal service robot (Fig. 10) as the stack sees it: a differential drive
     (wheel base 0.40 m, wheel radius 0.075 m), the SICK NAV200 on its head, the LMS291 at
     the waist and a ring of 12 ultrasonic transducers over the front 180 deg. Mounts must
     agree with the world file's sensors (x, y, yaw of sensors.nav200; sonar ring radius
     0.2 m; LMS291 0.1 m ahead); robot_state_publisher turns this into tf. -->
<robot name="nav_robot">
  <material name="grey"><color rgba="0.7 0.7 0.75 1"/></material>
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.6" rpy="0 0 0"/>
      <geometry><cylinder radius="0.30" length="1.1"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <link name="left_wheel">
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.075" length="0.03"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.2 0.075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="right_wheel">
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.075" length="0.03"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.2 0.075" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="nav200_link"/>
  <link name="laser_link"/>
  <link name="sonar_0_link"/>
  <link name="sonar_1_link"/>
  <link name="sonar_2_link"/>
  <link name="sonar_3_link"/>
  <link name="sonar_4_link"/>
  <link name="sonar_5_link"/>
  <link name="sonar_6_link"/>
  <link name="sonar_7_link"/>
  <link name="sonar_8_link"/>
  <link name="sonar_9_link"/>
  <link name="sonar_10_link"/>
  <link name="sonar_11_link"/>
  <joint name="nav200_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="nav200_link"/>
    <origin xyz="0.0000 0.0000 1.2000" rpy="0 0 0.000000"/>
  </joint>
  <joint name="laser_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser_link"/>
    <origin xyz="0.1000 0.0000 0.4000" rpy="0 0 0.000000"/>
  </joint>
  <joint name="sonar_0_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_0_link"/>
    <origin xyz="0.0261 -0.1983 0.3000" rpy="0 0 -1.439897"/>
  </joint>
  <joint name="sonar_1_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_1_link"/>
    <origin xyz="0.0765 -0.1848 0.3000" rpy="0 0 -1.178097"/>
  </joint>
  <joint name="sonar_2_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_2_link"/>
    <origin xyz="0.1218 -0.1587 0.3000" rpy="0 0 -0.916298"/>
  </joint>
  <joint name="sonar_3_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_3_link"/>
    <origin xyz="0.1587 -0.1218 0.3000" rpy="0 0 -0.654498"/>
  </joint>
  <joint name="sonar_4_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_4_link"/>
    <origin xyz="0.1848 -0.0765 0.3000" rpy="0 0 -0.392699"/>
  </joint>
  <joint name="sonar_5_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_5_link"/>
    <origin xyz="0.1983 -0.0261 0.3000" rpy="0 0 -0.130900"/>
  </joint>
  <joint name="sonar_6_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_6_link"/>
    <origin xyz="0.1983 0.0261 0.3000" rpy="0 0 0.130900"/>
  </joint>
  <joint name="sonar_7_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_7_link"/>
    <origin xyz="0.1848 0.0765 0.3000" rpy="0 0 0.392699"/>
  </joint>
  <joint name="sonar_8_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_8_link"/>
    <origin xyz="0.1587 0.1218 0.3000" rpy="0 0 0.654498"/>
  </joint>
  <joint name="sonar_9_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_9_link"/>
    <origin xyz="0.1218 0.1587 0.3000" rpy="0 0 0.916298"/>
  </joint>
  <joint name="sonar_10_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_10_link"/>
    <origin xyz="0.0765 0.1848 0.3000" rpy="0 0 1.178097"/>
  </joint>
  <joint name="sonar_11_link_joint" type="fixed">
    <parent link="base_link"/>
    <child link="sonar_11_link"/>
    <origin xyz="0.0261 0.1983 0.3000" rpy="0 0 1.439897"/>
  </joint>
</robot>
