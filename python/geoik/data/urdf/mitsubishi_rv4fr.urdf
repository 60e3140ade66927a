<?xml version="1.0"?>
<!--
  mitsubishi_rv4fr: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub Mitsubishi-Electric-Asia/melfa_ros2_driver
  File: melfa_description/urdf/rv4fr/rv4fr_macro.xacro
  Commit read: 8a52cd2c4fdfec8a3c8d7ce4bc5053ca891fcd05
  Variant: RV-4FR (rv4fr); the repo also has rv4frl
  License of the source: Apache-2.0 (package.xml: Apache License 2.0; repo LICENSE: Apache License 2.0)
  Chain: rv4fr_base -> rv4fr_default_tcp, in the source's own frames, link and joint names.
  Frames are prefixed rv4fr_. The source's world -> rv4fr_base joint (identity) is left out.
  No tool0: the chain ends at rv4fr_default_tcp, which coincides with rv4fr_hand_flange.
  rv4fr_joint_3 has lower limit 0.0 in the source.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="mitsubishi_rv4fr">
  <link name="rv4fr_base"/>
  <link name="rv4fr_shoulder"/>
  <link name="rv4fr_upper_arm"/>
  <link name="rv4fr_elbow"/>
  <link name="rv4fr_forearm"/>
  <link name="rv4fr_wrist"/>
  <link name="rv4fr_hand_flange"/>
  <link name="rv4fr_default_tcp"/>
  <joint name="rv4fr_joint_1" type="revolute">
    <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
    <parent link="rv4fr_base"/>
    <child link="rv4fr_shoulder"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.1887902047863905" upper="4.1887902047863905" effort="1" velocity="7.853981633974483"/>
  </joint>
  <joint name="rv4fr_joint_2" type="revolute">
    <origin xyz="0.0 0.0 0.35" rpy="0 0 0"/>
    <parent link="rv4fr_shoulder"/>
    <child link="rv4fr_upper_arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="1" velocity="7.853981633974483"/>
  </joint>
  <joint name="rv4fr_joint_3" type="revolute">
    <origin xyz="0.0 0.0 0.235" rpy="0 0 0"/>
    <parent link="rv4fr_upper_arm"/>
    <child link="rv4fr_elbow"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.8099800957108703" effort="1" velocity="5.235987755982989"/>
  </joint>
  <joint name="rv4fr_joint_4" type="revolute">
    <origin xyz="-0.05 0.0 0.0" rpy="0 0 0"/>
    <parent link="rv4fr_elbow"/>
    <child link="rv4fr_forearm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.490658503988659" upper="3.490658503988659" effort="1" velocity="9.42477796076938"/>
  </joint>
  <joint name="rv4fr_joint_5" type="revolute">
    <origin xyz="0.0 0.0 0.275" rpy="0 0 0"/>
    <parent link="rv4fr_forearm"/>
    <child link="rv4fr_wrist"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="1" velocity="10.873401239924673"/>
  </joint>
  <joint name="rv4fr_joint_6" type="revolute">
    <origin xyz="0.0 0.0 0.085" rpy="0 0 0"/>
    <parent link="rv4fr_wrist"/>
    <child link="rv4fr_hand_flange"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="1" velocity="12.566370614359172"/>
  </joint>
  <joint name="rv4fr_hand_tcp" type="fixed">
    <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
    <parent link="rv4fr_hand_flange"/>
    <child link="rv4fr_default_tcp"/>
  </joint>
</robot>
