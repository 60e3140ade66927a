<?xml version="1.0"?>
<!--
  jaka_zu7: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub JakaCobot/jaka_robot
  File: jaka_robot_v2.2/src/jaka_description/urdf/jaka_zu7.urdf
  Commit read: 612a59d52ec92c85883a8bf38c7ec56281327d3a
  Variant: JAKA Zu 7 (jaka_zu7, jaka_robot_v2.2)
  License of the source: none stated (package.xml license: TODO; no LICENSE file in the repo)
  Chain: Link_0 -> Link_6, in the source's own frames, link and joint names.
  The source writes pi/2 as 1.5708 (3.7e-6 rad off). No tool0: the chain ends at Link_6.
  The source's world -> Link_0 joint is left out.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="jaka_zu7">
  <link name="Link_0"/>
  <link name="Link_1"/>
  <link name="Link_2"/>
  <link name="Link_3"/>
  <link name="Link_4"/>
  <link name="Link_5"/>
  <link name="Link_6"/>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.12015" rpy="0 0 0"/>
    <parent link="Link_0"/>
    <child link="Link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="2000" velocity="3.14"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0 0 0" rpy="1.5708 0 0"/>
    <parent link="Link_1"/>
    <child link="Link_2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.48" upper="4.62" effort="1500" velocity="3.14"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0.36 0 0" rpy="0 0 0"/>
    <parent link="Link_2"/>
    <child link="Link_3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05" upper="3.05" effort="1500" velocity="3.14"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0.30353 0 -0.11501" rpy="0 0 0"/>
    <parent link="Link_3"/>
    <child link="Link_4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.48" upper="4.62" effort="1000" velocity="3.14"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0 -0.1135 0" rpy="1.5708 0 0"/>
    <parent link="Link_4"/>
    <child link="Link_5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="1000" velocity="3.14"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0 0.107 0" rpy="-1.5708 0 0"/>
    <parent link="Link_5"/>
    <child link="Link_6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="1000" velocity="3.14"/>
  </joint>
</robot>
