<?xml version="1.0"?>
<!--
  fanuc_r2000ic_210l: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub ros-industrial/fanuc_experimental
  File: fanuc_r2000ic_support/urdf/r2000ic210l_macro.xacro
        (expanded from fanuc_r2000ic_support/urdf/r2000ic210l.xacro)
  Commit read: 39929f69abd6b4a5bdca414d3d9bdb71919011e3
  Variant: R-2000iC/210L (r2000ic210l)
  License of the source: BSD (package.xml; repo LICENSE: BSD, TU Delft Robotics Institute)
  Chain: base_link -> tool0, in the source's own frames, link and joint names.
  base is the FANUC world frame, 0.670 m above base_link. joint_3..joint_6 turn about -y/-x.
  In the source tool0 hangs off link_6 directly (not off flange); both are at link_6.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: joint_1 limit lower/upper; joint_2 limit
  lower/upper; joint_3 limit lower/upper; joint_4 limit lower/upper; joint_5 limit lower/upper;
  joint_6 limit lower/upper; link_6-tool0 origin rpy.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="fanuc_r2000ic_210l">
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
    <origin xyz="0 0 0.670" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="base"/>
  </joint>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.67" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.2288591161895095" upper="3.2288591161895095" effort="0" velocity="1.8325957145940461"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0.312 0 0" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0471975511965976" upper="1.3264502315156905" effort="0" velocity="1.5707963267948966"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 1.075" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.1118483949131388" upper="3.1415926535897931" effort="0" velocity="1.4835298641951802"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 0 0.225" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="0" velocity="2.0943951023931953"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="1.730 0 0" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.1816615649929121" upper="2.1816615649929121" effort="0" velocity="2.0943951023931953"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.24 0 0" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="0" velocity="3.4906585039886591"/>
  </joint>
  <joint name="joint_6-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_6"/>
    <child link="flange"/>
  </joint>
  <joint name="link_6-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="3.1415926535897931 -1.5707963267948966 0"/>
    <parent link="link_6"/>
    <child link="tool0"/>
  </joint>
</robot>
