<?xml version="1.0"?>
<!--
  fanuc_crx30ia: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub FANUC-CORPORATION/fanuc_description
  File: fanuc_crx_description/urdf/crx30ia_urdf_macro.xacro
        (expanded from fanuc_crx_description/robot/crx30ia.urdf.xacro)
  Commit read: 250d3fa4713bf680d57e887330cf498ca06696f7
  Variant: CRX-30iA (crx30ia); the package also has crx3ia, crx5ia, crx10ia, crx10ia_l, crx10ia_lp, crx20ia_l
  License of the source: Apache-2.0 (SPDX header of the macro; package.xml: Apache-2.0)
  Chain: base_link -> fanuc_flange, in the source's own frames, link and joint names.
  fanuc_flange is FANUC's flange frame (z out of the flange), flange turned by rpy (pi, -pi/2, 0);
  the source has no tool0. Left out: world (the source places base_link 0.75 m above it), the
  wbase link (FANUC world frame, l_base above base_link, off the chain) and ee_link (= flange).
  J3, J4, J5, J6 turn about -y/-x (FANUC signs); joint origins are the source's l_* properties.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: J1 limit lower/upper; J2 limit lower/upper;
  J3 limit lower/upper; J4 limit lower/upper; J5 limit lower/upper; J6 limit lower/upper;
  flange-fanuc_flange origin rpy.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="fanuc_crx30ia">
  <link name="base_link"/>
  <link name="J1_link"/>
  <link name="J2_link"/>
  <link name="J3_link"/>
  <link name="J4_link"/>
  <link name="J5_link"/>
  <link name="J6_link"/>
  <link name="flange"/>
  <link name="fanuc_flange"/>
  <joint name="J1" type="revolute">
    <origin xyz="0 0 0.370" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="J1_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1398473243377989" upper="3.1398473243377989" effort="1500" velocity="1.3962634015954636"/>
  </joint>
  <joint name="J2" type="revolute">
    <origin xyz="0.0 0 0" rpy="0 0 0"/>
    <parent link="J1_link"/>
    <child link="J2_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1398473243377989" upper="3.1398473243377989" effort="1500" velocity="1.3962634015954636"/>
  </joint>
  <joint name="J3" type="revolute">
    <origin xyz="0 0 0.950" rpy="0 0 0"/>
    <parent link="J2_link"/>
    <child link="J3_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-4.7123889803846897" upper="4.7123889803846897" effort="700" velocity="2.0943951023931953"/>
  </joint>
  <joint name="J4" type="revolute">
    <origin xyz="0 0 0.0" rpy="0 0 0"/>
    <parent link="J3_link"/>
    <child link="J4_link"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-3.3161255787892263" upper="3.3161255787892263" effort="150" velocity="3.1415926535897931"/>
  </joint>
  <joint name="J5" type="revolute">
    <origin xyz="0.750 0 0" rpy="0 0 0"/>
    <parent link="J4_link"/>
    <child link="J5_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.1398473243377989" upper="3.1398473243377989" effort="150" velocity="3.1415926535897931"/>
  </joint>
  <joint name="J6" type="revolute">
    <origin xyz="0 -0.185 0" rpy="0 0 0"/>
    <parent link="J5_link"/>
    <child link="J6_link"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-3.9269908169872414" upper="3.9269908169872414" effort="120" velocity="3.1415926535897931"/>
  </joint>
  <joint name="J6-flange" type="fixed">
    <origin xyz="0.180 0 0" rpy="0 0 0"/>
    <parent link="J6_link"/>
    <child link="flange"/>
  </joint>
  <joint name="flange-fanuc_flange" type="fixed">
    <origin xyz="0 0 0" rpy="3.1415926535897931 -1.5707963267948966 0"/>
    <parent link="flange"/>
    <child link="fanuc_flange"/>
  </joint>
</robot>
