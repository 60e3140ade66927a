<?xml version="1.0"?>
<!--
  yaskawa_hc10: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub ros-industrial/motoman
  File: motoman_hc10_support/urdf/hc10_macro.xacro
        (expanded from motoman_hc10_support/urdf/hc10.xacro)
  Commit read: 433be15f6a27cb9a5715cc3887b1cd15ff33a8cb
  Variant: Motoman HC10 (hc10); the package also has hc10dt, hc10dt_b10, hc10dtp_b00
  License of the source: BSD (package.xml); the repo has no LICENSE file
  Chain: base_link -> tool0, in the source's own frames, link and joint names.
  base (Yaskawa world) is 0.275 m above base_link. At q = 0 the upper arm is vertical and the
  forearm hangs 0.5 m down from U (joint_4 origin z -0.500); U, B turn about -y. No flange link;
  tool0 is 0.130 m below link_6_t, turned pi about x.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: joint_1_s limit lower/upper; joint_2_l limit
  lower/upper; joint_3_u limit lower/upper; joint_4_r limit lower/upper; joint_5_b limit
  lower/upper; joint_6_t limit lower/upper; joint_6_t-tool0 origin rpy.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="yaskawa_hc10">
  <link name="base_link"/>
  <link name="base"/>
  <link name="link_1_s"/>
  <link name="link_2_l"/>
  <link name="link_3_u"/>
  <link name="link_4_r"/>
  <link name="link_5_b"/>
  <link name="link_6_t"/>
  <link name="tool0"/>
  <joint name="base_link-base" type="fixed">
    <origin xyz="0 0 0.275" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="base"/>
  </joint>
  <joint name="joint_1_s" type="revolute">
    <origin xyz="0 0 0.275" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1_s"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="368.48" velocity="2.2689280275926285"/>
  </joint>
  <joint name="joint_2_l" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_1_s"/>
    <child link="link_2_l"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="368.48" velocity="2.2689280275926285"/>
  </joint>
  <joint name="joint_3_u" type="revolute">
    <origin xyz="0 0 0.700" rpy="0 0 0"/>
    <parent link="link_2_l"/>
    <child link="link_3_u"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.087266462599716474" upper="6.1959188445798699" effort="141.12" velocity="3.1415926535897931"/>
  </joint>
  <joint name="joint_4_r" type="revolute">
    <origin xyz="0 0 -0.500" rpy="0 0 0"/>
    <parent link="link_3_u"/>
    <child link="link_4_r"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="39.20" velocity="3.1415926535897931"/>
  </joint>
  <joint name="joint_5_b" type="revolute">
    <origin xyz="0 0.162 0" rpy="0 0 0"/>
    <parent link="link_4_r"/>
    <child link="link_5_b"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="31.36" velocity="4.3633231299858242"/>
  </joint>
  <joint name="joint_6_t" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_5_b"/>
    <child link="link_6_t"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="31.36" velocity="4.3633231299858242"/>
  </joint>
  <joint name="joint_6_t-tool0" type="fixed">
    <origin xyz="0 0 -0.130" rpy="3.1415926535897931 0 0"/>
    <parent link="link_6_t"/>
    <child link="tool0"/>
  </joint>
</robot>
