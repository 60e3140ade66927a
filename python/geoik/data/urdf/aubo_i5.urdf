<?xml version="1.0"?>
<!--
  aubo_i5: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub AuboRobot/aubo_robot
  File: aubo_description/urdf/aubo_i5.urdf
  Commit read: 6709931195cab90d388b34f10c00611982db3dcf
  Variant: AUBO-i5 (aubo_i5); the package also has aubo_i5L
  License of the source: BSD (package.xml; repo LICENSE: BSD-style)
  Chain: base_link -> wrist3_Link, in the source's own frames, link and joint names.
  CAD-exported angles: pi/2 as 1.5708 and pi as 3.1416, with residues such as -5.1632E-18, kept as
  written. No tool0: the chain ends at wrist3_Link. The source's world -> base_link joint is left out.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="aubo_i5">
  <link name="base_link"/>
  <link name="shoulder_Link"/>
  <link name="upperArm_Link"/>
  <link name="foreArm_Link"/>
  <link name="wrist1_Link"/>
  <link name="wrist2_Link"/>
  <link name="wrist3_Link"/>
  <joint name="shoulder_joint" type="revolute">
    <origin xyz="0 0 0.122" rpy="0 0 3.1416"/>
    <parent link="base_link"/>
    <child link="shoulder_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.04" upper="3.04" effort="0" velocity="0"/>
  </joint>
  <joint name="upperArm_joint" type="revolute">
    <origin xyz="0 0.1215 0" rpy="-1.5708 -1.5708 0"/>
    <parent link="shoulder_Link"/>
    <child link="upperArm_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.04" upper="3.04" effort="0" velocity="0"/>
  </joint>
  <joint name="foreArm_joint" type="revolute">
    <origin xyz="0.408 0 0" rpy="-3.1416 -5.1632E-18 -5.459E-16"/>
    <parent link="upperArm_Link"/>
    <child link="foreArm_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.04" upper="3.04" effort="0" velocity="0"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <origin xyz="0.376 0 0" rpy="3.1416 -1.8323E-15 1.5708"/>
    <parent link="foreArm_Link"/>
    <child link="wrist1_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.04" upper="3.04" effort="0" velocity="0"/>
  </joint>
  <joint name="wrist2_joint" type="revolute">
    <origin xyz="0 0.1025 0" rpy="-1.5708 -1.8709E-15 -1.6653E-16"/>
    <parent link="wrist1_Link"/>
    <child link="wrist2_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.04" upper="3.04" effort="0" velocity="0"/>
  </joint>
  <joint name="wrist3_joint" type="revolute">
    <origin xyz="0 -0.094 0" rpy="1.5708 0 1.7907E-15"/>
    <parent link="wrist2_Link"/>
    <child link="wrist3_Link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.04" upper="3.04" effort="0" velocity="0"/>
  </joint>
</robot>
