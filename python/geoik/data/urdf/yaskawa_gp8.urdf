<?xml version="1.0"?>
<!--
  yaskawa_gp8: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub ros-industrial/motoman
  File: motoman_gp8_support/urdf/gp8_macro.xacro
        (expanded from motoman_gp8_support/urdf/gp8.xacro)
  Commit read: 433be15f6a27cb9a5715cc3887b1cd15ff33a8cb
  Variant: Motoman GP8 (gp8)
  License of the source: BSD (package.xml); the repo has no LICENSE file
  Chain: base_link -> tool0, in the source's own frames, link and joint names.
  base is 0.330 m above base_link (J2 height). joint_3_u..joint_6_t turn about -y/-x. No flange link:
  tool0 is 0.080 m beyond joint_6_t with rpy "3.1415926 -1.570796 0" as the source writes it
  (pi and pi/2 rounded: 5.4e-8 and 3.3e-7 rad off). joint_4_r..joint_6_t share one origin.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="yaskawa_gp8">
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
    <origin xyz="0 0 0.330" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="base"/>
  </joint>
  <joint name="joint_1_s" type="revolute">
    <origin xyz="0 0 0.330" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1_s"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670" upper="2.9670" effort="150.92" velocity="7.9412"/>
  </joint>
  <joint name="joint_2_l" type="revolute">
    <origin xyz="0.040 0 0" rpy="0 0 0"/>
    <parent link="link_1_s"/>
    <child link="link_2_l"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.1344" upper="2.5307" effort="176.4" velocity="6.7495"/>
  </joint>
  <joint name="joint_3_u" type="revolute">
    <origin xyz="0 0 0.345" rpy="0 0 0"/>
    <parent link="link_2_l"/>
    <child link="link_3_u"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2217" upper="3.3161" effort="107.56" velocity="9.0757"/>
  </joint>
  <joint name="joint_4_r" type="revolute">
    <origin xyz="0.340 0 0.040" rpy="0 0 0"/>
    <parent link="link_3_u"/>
    <child link="link_4_r"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-3.3161" upper="3.3161" effort="55.86" velocity="9.5993"/>
  </joint>
  <joint name="joint_5_b" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_4_r"/>
    <child link="link_5_b"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.3561" upper="2.3561" effort="32.68" velocity="9.5993"/>
  </joint>
  <joint name="joint_6_t" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_5_b"/>
    <child link="link_6_t"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.2944" upper="6.2944" effort="22.54" velocity="17.4845"/>
  </joint>
  <joint name="joint_6_t-tool0" type="fixed">
    <origin xyz="0.080 0 0" rpy="3.1415926 -1.570796 0"/>
    <parent link="link_6_t"/>
    <child link="tool0"/>
  </joint>
</robot>
