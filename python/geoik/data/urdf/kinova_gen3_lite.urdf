<?xml version="1.0"?>
<!--
  kinova_gen3_lite: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub Kinovarobotics/ros_kortex
  File: kortex_description/arms/gen3_lite/6dof/urdf/gen3_lite_macro.xacro
        (its load_arm macro expanded with prefix '', as kortex_description/robots/kortex_robot.xacro
        calls it)
  Commit read: 6cd75d45f4d00413d73fe2af96f4d0c7d8f234be
  Variant: Gen3 lite 6-DOF arm (gen3_lite_macro, joint_1 ... joint_6), without the gripper
  License of the source: BSD-3-Clause (repo LICENSE: BSD, Kinova inc.; package.xml: BSD)
  Chain: base_link -> end_effector_link (joint_6's child), in the source's own frames, link and
  joint names. The fixed end_effector joint to dummy_link (the gripper mount, same frame) is left
  out. pi/2 is written 1.5708 and pi 3.1416, as in the source (3.7e-6 rad off). The same
  directory's GEN3-LITE.urdf has the same joint origins but other names (J0 ... J5), other
  limits (2.76, 2.67) and END_EFFECTOR 0.13 m past J5; this file follows the macro.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="kinova_gen3_lite">
  <link name="base_link"/>
  <link name="shoulder_link"/>
  <link name="arm_link"/>
  <link name="forearm_link"/>
  <link name="lower_wrist_link"/>
  <link name="upper_wrist_link"/>
  <link name="end_effector_link"/>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.12825" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.68" upper="2.68" effort="10" velocity="1.6"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0 -0.03 0.115" rpy="1.5708 0 0"/>
    <parent link="shoulder_link"/>
    <child link="arm_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.61" upper="2.61" effort="14" velocity="1.6"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0.28 0" rpy="-3.1416 0 0"/>
    <parent link="arm_link"/>
    <child link="forearm_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.61" upper="2.61" effort="10" velocity="1.6"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 -0.14 0.02" rpy="1.5708 0 0"/>
    <parent link="forearm_link"/>
    <child link="lower_wrist_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="7" velocity="1.6"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0.0285 0 0.105" rpy="0 1.5708 0"/>
    <parent link="lower_wrist_link"/>
    <child link="upper_wrist_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.53" upper="2.53" effort="7" velocity="1.6"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="-0.105 0 0.0285" rpy="0 -1.5708 0"/>
    <parent link="upper_wrist_link"/>
    <child link="end_effector_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="7" velocity="3.2"/>
  </joint>
</robot>
