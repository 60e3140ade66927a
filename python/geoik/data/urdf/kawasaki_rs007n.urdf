<?xml version="1.0"?>
<!--
  kawasaki_rs007n: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub Kawasaki-Robotics/khi_robot
  File: khi_rs_description/urdf/rs007n_macro.xacro
        (expanded from khi_rs_description/urdf/rs007n.urdf.xacro)
  Commit read: 57200db576c6feb7cea442ff06f27334a520eb7a
  Variant: RS007N (rs007n); the package also has rs007l
  License of the source: BSD-3-Clause (repo LICENSE; package.xml: BSD, meshes under a separate KHI CAD license)
  Chain: base_link -> link6, in the source's own frames, link and joint names.
  The source has no tool0 or flange: the chain ends at link6. Its world -> base_link joint
  (identity) is left out. joint1, joint3, joint5 turn about -z; the joint frames are turned
  by +-pi/2 about y so that every joint axis is a local z.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: joint1 limit lower/upper; joint2 origin rpy;
  joint2 limit lower/upper; joint3 limit lower/upper; joint4 origin rpy; joint4 limit lower/upper;
  joint5 origin rpy; joint5 limit lower/upper; joint6 origin rpy; joint6 limit lower/upper.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="kawasaki_rs007n">
  <link name="base_link"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <link name="link5"/>
  <link name="link6"/>
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0.36" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="1000.0" velocity="8.2030474843733483"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="0 0 0.0" rpy="0 -1.5707963267948966 0"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.3561944901923448" upper="2.3561944901923448" effort="1000.0" velocity="6.6322511575784526"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin xyz="0.355 0 0" rpy="0 0 0"/>
    <parent link="link2"/>
    <child link="link3"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.7052603405912108" upper="2.7052603405912108" effort="1000.0" velocity="9.0757121103705138"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin xyz="0.0925 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="link3"/>
    <child link="link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.4906585039886591" upper="3.4906585039886591" effort="1000.0" velocity="9.5993108859688121"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin xyz="0 0 0.2825" rpy="0 -1.5707963267948966 0"/>
    <parent link="link4"/>
    <child link="link5"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.1816615649929121" upper="2.1816615649929121" effort="1000.0" velocity="9.5993108859688121"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin xyz="0.078 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="link5"/>
    <child link="link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="1000.0" velocity="17.453292519943297"/>
  </joint>
</robot>
