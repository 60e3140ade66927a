<?xml version="1.0"?>
<!--
  techman_tm5_900: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub TechmanRobotInc/tmr_ros1
  File: tm_description/xacro/macro.tm5-900-nominal.urdf.xacro
        (expanded from tm_description/xacro/tm5-900.urdf.xacro)
  Commit read: 3075175aff9e70f0a4fd24ee0ec1a6be883568b1
  Variant: TM5-900, nominal kinematics (macro.tm5-900-nominal)
  License of the source: BSD-3-Clause (repo LICENSE; package.xml: BSD)
  Chain: base -> tool0, in the source's own frames, link and joint names.
  The chain starts at base (the source has no base_link): base -> link_0 is identity.
  The source writes pi/2 as 1.570796 (3.3e-7 rad off) and xyz with six decimals.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: shoulder_1_joint limit lower/upper;
  shoulder_2_joint limit lower/upper; elbow_joint limit lower/upper; wrist_1_joint limit
  lower/upper; wrist_2_joint limit lower/upper; wrist_3_joint limit lower/upper.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="techman_tm5_900">
  <link name="base"/>
  <link name="link_0"/>
  <link name="link_1"/>
  <link name="link_2"/>
  <link name="link_3"/>
  <link name="link_4"/>
  <link name="link_5"/>
  <link name="link_6"/>
  <link name="flange_link"/>
  <link name="tool0"/>
  <joint name="base_fixed_joint" type="fixed">
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <parent link="base"/>
    <child link="link_0"/>
  </joint>
  <joint name="shoulder_1_joint" type="revolute">
    <origin xyz="0.000000 0.000000 0.145200" rpy="0.000000 -0.000000 0.000000"/>
    <parent link="link_0"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.7123889803846897" upper="4.7123889803846897" effort="157" velocity="3.1415926535897931"/>
  </joint>
  <joint name="shoulder_2_joint" type="revolute">
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.570796 -1.570796 0.000000"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="157" velocity="3.1415926535897931"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <origin xyz="0.429000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7052603405912108" upper="2.7052603405912108" effort="157" velocity="3.1415926535897931"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <origin xyz="0.411500 0.000000 -0.122300" rpy="0.000000 -0.000000 1.570796"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="43" velocity="3.9269908169872414"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <origin xyz="0.000000 -0.106000 0.000000" rpy="1.570796 -0.000000 0.000000"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="43" velocity="3.9269908169872414"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <origin xyz="0.000000 -0.113150 0.000000" rpy="1.570796 -0.000000 0.000000"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.7123889803846897" upper="4.7123889803846897" effort="43" velocity="3.9269908169872414"/>
  </joint>
  <joint name="flange_fixed_joint" type="fixed">
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <parent link="link_6"/>
    <child link="flange_link"/>
  </joint>
  <joint name="flange_link-tool0" type="fixed">
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <parent link="flange_link"/>
    <child link="tool0"/>
  </joint>
</robot>
