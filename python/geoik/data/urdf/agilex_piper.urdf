<?xml version="1.0"?>
<!--
  agilex_piper: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub agilexrobotics/Piper_ros
  File: src/piper_description/urdf/piper_description.urdf
  Commit read: 4f22c61f96b8fb3ef3f937b99b63edb697caadf0
  Variant: PiPER 6-DOF arm (piper_description, branch ros-noetic-no-aloha; the ros-humble-no-aloha
  branch, commit 8e5a68630c88, has the same joints)
  License of the source: MIT (repo LICENSE: MIT, RosenYin); package.xml says BSD
  Chain: base_link -> link6, in the source's own frames, link and joint names. The gripper's
  prismatic joint7/joint8 (link7, link8) are left out. A CAD export: pi/2 is written 1.5708
  (3.7e-6 rad off); joint2 rpy has -0.10095 and joint3 1.3826 (the upper arm's kink), joint5
  -0.087266 (5 degrees); joint4 and joint6 turn about -z. joint1 velocity is 0 in the source.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="agilex_piper">
  <link name="base_link"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <link name="link5"/>
  <link name="link6"/>
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0.123" rpy="0 0 -1.5708"/>
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.618" upper="2.618" effort="100" velocity="0"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="0 0 0" rpy="1.5708 -0.10095 -1.5708"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.14" effort="100" velocity="1"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin xyz="0.28503 0 0" rpy="0 0 1.3826"/>
    <parent link="link2"/>
    <child link="link3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967" upper="0" effort="100" velocity="1"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin xyz="0.021984 0.25075 0" rpy="-1.5708 0 0"/>
    <parent link="link3"/>
    <child link="link4"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.832" upper="1.832" effort="100" velocity="1"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin xyz="0 0 0" rpy="1.5708 -0.087266 0"/>
    <parent link="link4"/>
    <child link="link5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.22" upper="1.22" effort="100" velocity="1"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin xyz="0 0.091 0.0014165" rpy="-1.5708 -1.5708 0"/>
    <parent link="link5"/>
    <child link="link6"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.14" upper="3.14" effort="100" velocity="1"/>
  </joint>
</robot>
