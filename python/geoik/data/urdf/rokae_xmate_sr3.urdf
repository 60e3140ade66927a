<?xml version="1.0"?>
<!--
  rokae_xmate_sr3: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub RokaeRobot/rokae_ros2
  File: rokae_description/urdf/xMateSR3.urdf.xacro
  Commit read: d6a508c38513d4c39b2f10f14275d0e26df7fb43
  Variant: xMate SR3 (xMateSR3); the package also has xMateCR12/18/20/35, xMateSR4/5, AR5 and xMatePro7
  License of the source: Apache-2.0 (repo LICENSE; package.xml: Apache License 2.0)
  Chain: xMateSR3_base -> xMateSR3_link6, in the source's own frames, link and joint names.
  No flange or tool0 link: the chain ends at xMateSR3_link6. The world link and its fixed joint are
  left out.
  joint3 and joint4 are +0.05 and -0.05 m along x (the elbow offset), so at q = 0 the
  joint4 axis is on the joint1 axis.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="rokae_xmate_sr3">
  <link name="xMateSR3_base"/>
  <link name="xMateSR3_link1"/>
  <link name="xMateSR3_link2"/>
  <link name="xMateSR3_link3"/>
  <link name="xMateSR3_link4"/>
  <link name="xMateSR3_link5"/>
  <link name="xMateSR3_link6"/>
  <joint name="joint1" type="revolute">
    <origin xyz="0.0 0.0 0.334" rpy="0 0 0"/>
    <parent link="xMateSR3_base"/>
    <child link="xMateSR3_link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543" upper="3.0543" effort="66" velocity="3.141592653589793"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
    <parent link="xMateSR3_link1"/>
    <child link="xMateSR3_link2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3562" upper="2.2689" effort="66" velocity="3.141592653589793"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin xyz="0.05 0.0 0.29" rpy="0 0 0"/>
    <parent link="xMateSR3_link2"/>
    <child link="xMateSR3_link3"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.0543" upper="2.3562" effort="29" velocity="3.141592653589793"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin xyz="-0.05 0.0 0.29" rpy="0 0 0"/>
    <parent link="xMateSR3_link3"/>
    <child link="xMateSR3_link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543" upper="3.0543" effort="16" velocity="3.141592653589793"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin xyz="0.0 0.136 0.0" rpy="0 0 0"/>
    <parent link="xMateSR3_link4"/>
    <child link="xMateSR3_link5"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.0543" upper="3.0543" effort="16" velocity="3.141592653589793"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin xyz="0.0 0.0 0.1035" rpy="0.0 0.0 0"/>
    <parent link="xMateSR3_link5"/>
    <child link="xMateSR3_link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543" upper="3.0543" effort="16" velocity="3.141592653589793"/>
  </joint>
</robot>
