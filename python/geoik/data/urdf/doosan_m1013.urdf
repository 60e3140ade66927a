<?xml version="1.0"?>
<!--
  doosan_m1013: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub doosan-robotics/doosan-robot
  File: dsr_description/xacro/macro.m1013.white.xacro
        (expanded from dsr_description/xacro/m1013.urdf.xacro)
  Commit read: ab24968ebbc9e5f813d673adcf232c1586720dcb
  Variant: M1013 (m1013, the xacro model the launch files load, colour white; blue has the same joints)
  License of the source: BSD-3-Clause (repo LICENSE; package.xml: BSD)
  Chain: base_0 -> link6, in the source's own frames, link and joint names.
  The source writes pi/2 as 1.571 (2.0e-4 rad off): the wrist axes miss a common point.
  No tool0: the chain ends at link6. The chain starts at base_0 (the source's world link is left
  out). The same repo's dsr_description/urdf/m1013.urdf has the same origins but limits +-2.617
  (all joints); this file follows the xacro.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="doosan_m1013">
  <link name="base_0"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <link name="link5"/>
  <link name="link6"/>
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0.1525" rpy="0 0 0"/>
    <parent link="base_0"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" effort="346" velocity="2.0944"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="0 0.0345 0" rpy="0 -1.571 -1.571"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" effort="346" velocity="2.0944"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin xyz="0.62 0 0" rpy="0 0 1.571"/>
    <parent link="link2"/>
    <child link="link3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7925" upper="2.7925" effort="163" velocity="3.1416"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin xyz="0 -0.559 0" rpy="1.571 0 0"/>
    <parent link="link3"/>
    <child link="link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" effort="50" velocity="3.927"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin xyz="0 0 0" rpy="-1.571 0 0"/>
    <parent link="link4"/>
    <child link="link5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" effort="50" velocity="3.927"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin xyz="0 -0.121 0" rpy="1.571 0 0"/>
    <parent link="link5"/>
    <child link="link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" effort="50" velocity="3.927"/>
  </joint>
</robot>
