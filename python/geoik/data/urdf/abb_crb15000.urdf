<?xml version="1.0"?>
<!--
  abb_crb15000: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub ros-industrial/abb_experimental
  File: abb_crb15000_support/urdf/crb15000_5_95_macro.xacro
        (expanded from abb_crb15000_support/urdf/crb15000_5_95.xacro)
  Commit read: 20b9cf86ad274e4f98540b9c9efe59f94245d2d1
  Variant: GoFa CRB 15000-5/0.95 (crb15000_5_95); ros-industrial/abb has the same macro (commit
  ed89b9620a57) and a CRB 15000-12/1.27 (crb15000_12_127)
  License of the source: Apache-2.0 (package.xml: Apache-2.0; repo LICENSE: Apache License 2.0)
  Chain: base_link -> tool0, in the source's own frames, link and joint names.
  The package says this model is an early conversion from CAD data, kinematics partly from the
  GoFa datasheet. Wrist: joint_6 is 0.080 m off joint_4's axis (4 and 6 parallel at q5 = 0);
  joint_4 is 0.110 m above joint_3. tool0 is the flange turned +90 deg about y.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: joint_1 limit lower/upper; joint_2 limit
  lower/upper; joint_3 limit lower/upper; joint_4 limit lower/upper; joint_5 limit lower/upper;
  joint_6 limit lower/upper; flange-tool0 origin rpy.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="abb_crb15000">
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
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="base"/>
  </joint>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.265" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="2.1816615649929121"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="2.1816615649929121"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 0.444" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.9269908169872414" upper="1.4835298641951802" effort="0" velocity="2.4434609527920612"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 0 0.110" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="3.4906585039886591"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0.470 0 0" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="3.4906585039886591"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.101 0 0.080" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="3.4906585039886591"/>
  </joint>
  <joint name="joint_6-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_6"/>
    <child link="flange"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="flange"/>
    <child link="tool0"/>
  </joint>
</robot>
