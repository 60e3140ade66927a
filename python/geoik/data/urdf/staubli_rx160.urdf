<?xml version="1.0"?>
<!--
  staubli_rx160: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub ros-industrial/staubli
  File: staubli_rx160_support/urdf/rx160_macro.xacro
        (expanded from staubli_rx160_support/urdf/rx160.xacro)
  Commit read: 367d92ec7432867d9ba87c3399d49a940c4afc67
  Variant: RX160 (rx160); the package also has rx160l
  License of the source: Apache-2.0 (package.xml: Apache2.0; repo LICENSE: Apache License 2.0)
  Chain: base_link -> tool0, in the source's own frames, link and joint names.
  base is 0.550 m above base_link (J2 height). flange is link_6 turned -90 deg about y and tool0 is
  flange turned +90 deg about y, so tool0 has link_6's orientation.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: joint_1 limit lower/upper; joint_2 limit
  lower/upper; joint_3 limit lower/upper; joint_4 limit lower/upper; joint_5 limit lower/upper;
  joint_6 limit lower/upper; joint_6-flange origin rpy; flange-tool0 origin rpy.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="staubli_rx160">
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
    <origin xyz="0 0 0.550" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="base"/>
  </joint>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.55" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7925268031909272" upper="2.7925268031909272" effort="692.0" velocity="3.4906585039886591"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.399827721492203" upper="2.399827721492203" effort="574.0" velocity="3.4906585039886591"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 0.825" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="242.0" velocity="4.4505895925855405"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.7123889803846897" upper="4.7123889803846897" effort="58.0" velocity="5.497787143782138"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0 0 0.625" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8325957145940461" upper="2.0943951023931953" effort="29.0" velocity="6.2831853071795862"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.7123889803846897" upper="4.7123889803846897" effort="29.0" velocity="15.184364492350667"/>
  </joint>
  <joint name="joint_6-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/>
    <parent link="link_6"/>
    <child link="flange"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="flange"/>
    <child link="tool0"/>
  </joint>
</robot>
