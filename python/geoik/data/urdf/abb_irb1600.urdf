<?xml version="1.0"?>
<!--
  abb_irb1600: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub ros-industrial/abb_experimental
  File: abb_irb1600_support/urdf/irb1600_6_12_macro.xacro
        (expanded from abb_irb1600_support/urdf/irb1600_6_12.xacro)
  Commit read: 20b9cf86ad274e4f98540b9c9efe59f94245d2d1
  Variant: IRB 1600-6/1.2 (irb1600_6_12); the repo also has irb1600_8_145
  License of the source: Apache-2.0 (package.xml: Apache2; repo LICENSE: Apache License 2.0)
  Chain: base_link -> tool0, in the source's own frames, link and joint names.
  tool0 is the flange turned +90 deg about y (z out of the flange).
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: joint_1 limit lower/upper; link_6-tool0 origin
  rpy.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="abb_irb1600">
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
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="2.618"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0.15 0 0.4865" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0995" upper="1.9198" effort="0" velocity="2.7925"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 0.475" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-4.1015" upper="0.9599" effort="0" velocity="2.9670"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0.300 0 0" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.4906" upper="3.4906" effort="0" velocity="5.5850"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0.300 0 0" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0071" upper="2.0071" effort="0" velocity="6.9813"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.065 0 0" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.9813" upper="6.9813" effort="0" velocity="7.854"/>
  </joint>
  <joint name="joint_6-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_6"/>
    <child link="flange"/>
  </joint>
  <joint name="link_6-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="flange"/>
    <child link="tool0"/>
  </joint>
</robot>
