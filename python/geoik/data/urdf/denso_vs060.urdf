<?xml version="1.0"?>
<!--
  denso_vs060: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub DENSORobot/denso_robot_ros
  File: denso_robot_descriptions/vs060_description/vs060.urdf
  Commit read: 0bd656cde5ec2701872fb05d5870e682e27ff069
  Variant: VS-060 (vs060)
  License of the source: MIT (package.xml of denso_robot_descriptions; repo LICENSE: MIT and BSD)
  Chain: base_link -> J6, in the source's own frames, link and joint names.
  The source has no tool0 or flange: the chain ends at J6. Its world -> base_link joint (no origin)
  is left out. Numbers are written as the source does, with six decimals ("0.181500",
  axis "-0.000000 -0.000000 1.000000"). 0.01 m offset between joint_3 and joint_4.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="denso_vs060">
  <link name="base_link"/>
  <link name="J1"/>
  <link name="J2"/>
  <link name="J3"/>
  <link name="J4"/>
  <link name="J5"/>
  <link name="J6"/>
  <joint name="joint_1" type="revolute">
    <origin xyz="0.000000 0.000000 0.181500" rpy="0.000000 0.000000 0.000000"/>
    <parent link="base_link"/>
    <child link="J1"/>
    <axis xyz="-0.000000 -0.000000 1.000000"/>
    <limit lower="-2.96706" upper="2.96706" effort="1" velocity="3.92699081698724"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0.000000 0.000000 0.163500" rpy="0.000000 0.000000 0.000000"/>
    <parent link="J1"/>
    <child link="J2"/>
    <axis xyz="-0.000000 1.000000 -0.000000"/>
    <limit lower="-2.094395" upper="2.094395" effort="1" velocity="2.61799387799149"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0.000000 0.000000 0.305000" rpy="0.000000 0.000000 0.000000"/>
    <parent link="J2"/>
    <child link="J3"/>
    <axis xyz="-0.000000 1.000000 -0.000000"/>
    <limit lower="-2.181662" upper="2.70526" effort="1" velocity="2.85832571599111"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="-0.010000 0.000000 0.164500" rpy="0.000000 0.000000 0.000000"/>
    <parent link="J3"/>
    <child link="J4"/>
    <axis xyz="-0.000000 -0.000000 1.000000"/>
    <limit lower="-4.712389" upper="4.712389" effort="1" velocity="3.92699081698724"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0.000000 0.000000 0.135500" rpy="0.000000 0.000000 0.000000"/>
    <parent link="J4"/>
    <child link="J5"/>
    <axis xyz="-0.000000 1.000000 -0.000000"/>
    <limit lower="-2.094395" upper="2.094395" effort="1" velocity="3.02168853397778"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.000000 0.000000 0.070000" rpy="0.000000 0.000000 0.000000"/>
    <parent link="J5"/>
    <child link="J6"/>
    <axis xyz="-0.000000 -0.000000 1.000000"/>
    <limit lower="-6.283185" upper="6.283185" effort="1" velocity="6.28318530717959"/>
  </joint>
</robot>
