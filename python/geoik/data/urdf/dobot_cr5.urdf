<?xml version="1.0"?>
<!--
  dobot_cr5: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub Dobot-Arm/TCP-IP-ROS-6AXis
  File: dobot_description/urdf/cr5_robot.urdf
  Commit read: 8f2ef927a517e295cfb45d6fb66ca1e035e734e7
  Variant: CR5 (cr5_robot)
  License of the source: MIT (package.xml and repo LICENSE)
  Chain: base_link -> Link6, in the source's own frames, link and joint names.
  The source writes pi/2 as 1.5708 (3.7e-6 rad off) and the limits as 3.14, 2.86, 6.28.
  No tool0: the chain ends at Link6. The source's dummy_link -> base_link joint is left out.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="dobot_cr5">
  <link name="base_link"/>
  <link name="Link1"/>
  <link name="Link2"/>
  <link name="Link3"/>
  <link name="Link4"/>
  <link name="Link5"/>
  <link name="Link6"/>
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0.147" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="Link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="0" velocity="0"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="0 0 0" rpy="1.5708 1.5708 0"/>
    <parent link="Link1"/>
    <child link="Link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="0" velocity="0"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin xyz="-0.427 0 0" rpy="0 0 0"/>
    <parent link="Link2"/>
    <child link="Link3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.86" upper="2.86" effort="0" velocity="0"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin xyz="-0.357 0 0.141" rpy="0 0 -1.5708"/>
    <parent link="Link3"/>
    <child link="Link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="0" velocity="0"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin xyz="0 -0.116 0" rpy="1.5708 0 0"/>
    <parent link="Link4"/>
    <child link="Link5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="0" velocity="0"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin xyz="0 0.105 0" rpy="-1.5708 0 0"/>
    <parent link="Link5"/>
    <child link="Link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="0" velocity="0"/>
  </joint>
</robot>
