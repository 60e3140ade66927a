<?xml version="1.0"?>
<!--
  hyundai_hh020: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub hyundai-robotics/hdr_description
  File: urdf/robots/hh020/hh020.urdf.xacro
  Commit read: b58ba6bd02f18af861d57ddde1f6491d1a49841d
  Variant: HH020 (hh020)
  License of the source: BSD-3-Clause (package.xml and repo LICENSE)
  Chain: base_link -> tool0, in the source's own frames, link and joint names.
  The source writes pi/2 as 1.5708 (j2 and flange-tool0 rpy): 3.7e-6 rad off.
  At q = 0 the upper arm points along +x and the forearm points down (-z), below the shoulder.
  The source's world -> base_link joint and the fixed motor links are left out.
  HD Hyundai's older hyundai-robotics/hr_simulation_gz (hr_description/config/hh020) gives
  different wrist numbers; this file follows hdr_description only.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="hyundai_hh020">
  <link name="base_link"/>
  <link name="base"/>
  <link name="lower_frame_link"/>
  <link name="upper_frame_link"/>
  <link name="arm_link"/>
  <link name="wrist_body_link"/>
  <link name="wrist_holder_link"/>
  <link name="flange_link"/>
  <link name="flange"/>
  <link name="tool0"/>
  <joint name="base_link-base" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="base"/>
  </joint>
  <joint name="j1" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="lower_frame_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.229" upper="3.229" effort="962.91" velocity="3.316"/>
  </joint>
  <joint name="j2" type="revolute">
    <origin xyz="0.160 0 0.4466" rpy="0 1.5708 0"/>
    <parent link="lower_frame_link"/>
    <child link="upper_frame_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.222" upper="3.403" effort="1043.28" velocity="3.142"/>
  </joint>
  <joint name="j3" type="revolute">
    <origin xyz="0 0 0.770" rpy="0 0 0"/>
    <parent link="upper_frame_link"/>
    <child link="arm_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.396" upper="3.141" effort="538.056" velocity="3.316"/>
  </joint>
  <joint name="j4" type="revolute">
    <origin xyz="0 0 0.140" rpy="0 0 0"/>
    <parent link="arm_link"/>
    <child link="wrist_body_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.403" upper="3.403" effort="44.91" velocity="6.632"/>
  </joint>
  <joint name="j5" type="revolute">
    <origin xyz="0.8 0 0" rpy="0 0 0"/>
    <parent link="wrist_body_link"/>
    <child link="wrist_holder_link"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.356" upper="2.356" effort="43.52" velocity="6.632"/>
  </joint>
  <joint name="j6" type="revolute">
    <origin xyz="0.112 0 0" rpy="0 0 0"/>
    <parent link="wrist_holder_link"/>
    <child link="flange_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.283" upper="6.283" effort="25.6" velocity="10.472"/>
  </joint>
  <joint name="flange_link-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="flange_link"/>
    <child link="flange"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="0 1.5708 0"/>
    <parent link="flange"/>
    <child link="tool0"/>
  </joint>
</robot>
