<?xml version="1.0"?>
<!--
  kuka_kr210_r2700: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub kroshu/kuka_robot_descriptions
  File: kuka_quantec_support/urdf/kr210_r2700_2_macro.xacro
        (expanded from kuka_quantec_support/urdf/kr210_r2700_2.urdf.xacro)
  Commit read: 7766e92afcfd71c06d98cd5e54cbb857eabd015d
  Variant: KR 210 R2700-2 (kr210_r2700_2, KR QUANTEC); KUKA's own ROS 2 description repo (kroshu); ros-industrial/kuka_experimental has only kr210l150
  License of the source: Apache-2.0 (package.xml and repo LICENSE)
  Chain: base_link -> tool0, in the source's own frames, link and joint names.
  DH-style frames: every joint turns about its own z; joint_1 has rpy -pi about x, so link_1 is
  upside down relative to base_link and q1 > 0 turns about -z of the base. The source writes
  pi/2 as 1.5707963267948963, one ulp below the double nearest pi/2 (kept as written).
  flange and tool0 are both children of link_6, 0.215 m along -z of link_6.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: link6-flange origin rpy; link6-tool0 origin
  rpy.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="kuka_kr210_r2700">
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
    <origin xyz="0.0 0.0 0.0" rpy="-3.141592653589793 0.0 -0.0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-3.2288591161895095E0" upper="3.2288591161895095E0" effort="7290" velocity="2.0384"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0.33 0.0 -0.645" rpy="1.5707963267948963 0.0 -0.0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-2.443460952792061E0" upper="-8.726646259971647E-2" effort="8910" velocity="1.9451"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="1.15 0.0 0.0" rpy="0.0 0.0 -1.5707963267948963"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-2.0943951023931953E0" upper="2.9321531433504737E0" effort="6988.84717" velocity="1.9547687622336491"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0.115 0.0 0.0" rpy="1.5707963267948963 0.0 -0.0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-6.1086523819801535E0" upper="6.1086523819801535E0" effort="2274.29199" velocity="3.12413936106985"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0.0 0.0 -1.22" rpy="-1.5707963267948963 0.0 -0.0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-2.181661564992912E0" upper="2.181661564992912E0" effort="1398.30298" velocity="3.001966313430247"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948963 0.0 -0.0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-6.1086523819801535E0" upper="6.1086523819801535E0" effort="781.554626" velocity="3.839724354387525"/>
  </joint>
  <joint name="link6-flange" type="fixed">
    <origin xyz="0.0 0.0 -0.215" rpy="0 1.5707963267948966 -0.0"/>
    <parent link="link_6"/>
    <child link="flange"/>
  </joint>
  <joint name="link6-tool0" type="fixed">
    <origin xyz="0.0 0.0 -0.215" rpy="0 3.1415926535897931 -0.0"/>
    <parent link="link_6"/>
    <child link="tool0"/>
  </joint>
</robot>
