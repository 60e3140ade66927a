<?xml version="1.0"?>
<!--
  fanuc_m710ic: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub ros-industrial/fanuc
  File: fanuc_m710ic_support/urdf/m710ic50_macro.xacro
        (expanded from fanuc_m710ic_support/urdf/m710ic50.xacro)
  Commit read: 8fee5e30e535378758ace26dfdffb8ab0403e23c
  Variant: M-710iC/50 (m710ic50); the package also has m710ic45m
  License of the source: BSD (package.xml; repo LICENSE: BSD, TU Delft Robotics Institute)
  Chain: base_link -> tool0, in the source's own frames, link and joint names.
  base is the FANUC world frame, 0.565 m above base_link. joint_3..joint_6 turn about -y/-x.
  Limits are written rounded in the source (3.1415, 6.2830, 6.2831, ...).
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: link_6-tool0 origin rpy.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="fanuc_m710ic">
  <link name="base_link"/>
  <link name="base"/>
  <link name="link_1"/>
  <link name="link_2"/>
  <link name="link_3"/>
  <link name="link_4"/>
  <link name="link_5"/>
  <link name="link_6"/>
  <link name="flange"/>
  <link name="tool0"/>
  <joint name="base_link-base" type="fixed">
    <origin xyz="0 0 0.565" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="base"/>
  </joint>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.565" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415" upper="3.1415" effort="0" velocity="3.0543"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0.150 0 0" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707" upper="2.3561" effort="0" velocity="3.0543"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 0.870" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.7925" upper="4.8869" effort="0" velocity="3.0543"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 0 0.170" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.2830" upper="6.2830" effort="0" velocity="4.3633"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="1.016 0 0" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.1816" upper="2.1816" effort="0" velocity="4.3633"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.175 0 0" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.2831" upper="6.2831" effort="0" velocity="6.1959"/>
  </joint>
  <joint name="joint_6-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_6"/>
    <child link="flange"/>
  </joint>
  <joint name="link_6-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="3.1415926535897931 -1.5707963267948966 0"/>
    <parent link="flange"/>
    <child link="tool0"/>
  </joint>
</robot>
