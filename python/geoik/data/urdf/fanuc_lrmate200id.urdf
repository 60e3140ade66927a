<?xml version="1.0"?>
<!--
  fanuc_lrmate200id: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub ros-industrial/fanuc
  File: fanuc_lrmate200id_support/urdf/lrmate200id_macro.xacro
        (expanded from fanuc_lrmate200id_support/urdf/lrmate200id.xacro)
  Commit read: 8fee5e30e535378758ace26dfdffb8ab0403e23c
  Variant: LR Mate 200iD (lrmate200id, the 7 kg base model); the package also has 4s, 4sc, 4sh, 7h, 7l, 7lc
  License of the source: BSD (package.xml; repo LICENSE: BSD, TU Delft Robotics Institute)
  Chain: base_link -> tool0, in the source's own frames, link and joint names.
  base is the FANUC world frame, 0.330 m above base_link (J2 height). joint_3..joint_6 turn about
  -y/-x (FANUC sign convention). joint_3 is the ROS-Industrial angle: the fanuc driver converts
  to and from the controller's coupled J2/J3.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: joint_1 limit lower/upper; joint_2 limit
  lower/upper; joint_3 limit lower/upper; joint_4 limit lower/upper; joint_5 limit lower/upper;
  joint_6 limit lower/upper; flange-tool0 origin rpy.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="fanuc_lrmate200id">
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
    <origin xyz="0 0 0.330" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="base"/>
  </joint>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.330" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="0" velocity="7.8539816339744828"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0.050 0 0" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7453292519943295" upper="2.530727415391778" effort="0" velocity="6.6322511575784526"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 0.330" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2217304763960306" upper="3.5779249665883754" effort="0" velocity="9.0757121103705138"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 0 0.035" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-3.3161255787892263" upper="3.3161255787892263" effort="0" velocity="9.5993108859688121"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0.335 0 0" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.1816615649929121" upper="2.1816615649929121" effort="0" velocity="9.5120444233690957"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.080 0 0" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="0" velocity="17.453292519943297"/>
  </joint>
  <joint name="link_6-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_6"/>
    <child link="flange"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="3.1415926535897931 -1.5707963267948966 0"/>
    <parent link="flange"/>
    <child link="tool0"/>
  </joint>
</robot>
