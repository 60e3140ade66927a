<?xml version="1.0"?>
<!--
  abb_irb6700: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub ros-industrial/abb_experimental
  File: abb_irb6700_support/urdf/irb6700_200_260_macro.xacro
        (expanded from abb_irb6700_support/urdf/irb6700_200_260.xacro)
  Commit read: 20b9cf86ad274e4f98540b9c9efe59f94245d2d1
  Variant: IRB 6700-200/2.60 (irb6700_200_260); the repo also has irb6700_235_265
  License of the source: Apache-2.0 (package.xml: Apache 2.0; repo LICENSE: Apache License 2.0)
  Chain: base_link -> tool0, in the source's own frames, link and joint names.
  The source also has two mimic joints (cylinder_joint, piston_joint: the balancing cylinder on link_1);
  they are off the chain and left out. tool0 is the flange turned +90 deg about y.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: joint_1 limit lower/upper; joint_2 limit
  lower/upper; joint_3 limit lower/upper; joint_4 limit lower/upper; joint_5 limit lower/upper;
  joint_6 limit lower/upper; link_6-tool0 origin rpy.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="abb_irb6700">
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
    <origin xyz="0 0 0.78" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="0" velocity="1.9198621771937625"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0.32 0 0" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.1344640137963142" upper="1.4835298641951802" effort="0" velocity="1.9198621771937625"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 1.125" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1415926535897931" upper="1.2217304763960306" effort="0" velocity="1.9198621771937625"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="1 0 0"/>
    <limit lower="-5.2359877559829888" upper="5.2359877559829888" effort="0" velocity="3.3161255787892263"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="1.1425 0 0" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2689280275926285" upper="2.2689280275926285" effort="0" velocity="2.6179938779914944"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.2831853071795862" upper="6.2831853071795862" effort="0" velocity="3.6651914291880923"/>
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
