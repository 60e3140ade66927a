<?xml version="1.0"?>
<!--
  ufactory_xarm6: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub xArm-Developer/xarm_ros
  File: xarm_description/urdf/xarm6/xarm6.urdf.xacro
        xarm_description/config/kinematics/default/xarm6_default_kinematics.yaml
        (the macro's joint origins are the yaml's x y z and roll pitch yaw; expanded from
        xarm_description/urdf/xarm_device.urdf.xacro with dof:=6)
  Commit read: 0b5118eb6bf664fc3891c14b203e6ecbd5095dca
  Variant: xArm 6 with the default (nominal) kinematics and the macro's default limits (limited:=false)
  License of the source: BSD-3-Clause (repo LICENSE: BSD, UFACTORY Inc.; package.xml: BSD)
  Chain: link_base -> link6 (the flange; the source's link_eef is commented out), in the source's
  own frames, link and joint names (prefix ''). pi/2 is written 1.5708 in the yaml (3.7e-6 rad
  off), as in the source. The world link and its fixed joint are left out.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: joint1 limit lower/upper; joint4 limit
  lower/upper; joint5 limit upper; joint6 limit lower/upper.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="ufactory_xarm6">
  <link name="link_base"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <link name="link5"/>
  <link name="link6"/>
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0.267" rpy="0 0 0"/>
    <parent link="link_base"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="50.0" velocity="3.14"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="0 0 0" rpy="-1.5708 0 0"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.059" upper="2.0944" effort="50.0" velocity="3.14"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin xyz="0.0535 -0.2845 0" rpy="0 0 0"/>
    <parent link="link2"/>
    <child link="link3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.927" upper="0.19198" effort="32.0" velocity="3.14"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin xyz="0.0775 0.3425 0" rpy="-1.5708 0 0"/>
    <parent link="link3"/>
    <child link="link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="32.0" velocity="3.14"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin xyz="0 0 0" rpy="1.5708 0 0"/>
    <parent link="link4"/>
    <child link="link5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.69297" upper="3.1415926535897931" effort="32.0" velocity="3.14"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin xyz="0.076 0.097 0" rpy="-1.5708 0 0"/>
    <parent link="link5"/>
    <child link="link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="20.0" velocity="3.14"/>
  </joint>
</robot>
