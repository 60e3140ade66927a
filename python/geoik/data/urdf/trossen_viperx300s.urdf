<?xml version="1.0"?>
<!--
  trossen_viperx300s: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub Interbotix/interbotix_ros_manipulators
  File: interbotix_ros_xsarms/interbotix_xsarm_descriptions/urdf/vx300s.urdf.xacro
  Commit read: 0bb2b0e6d0e619bff02cf74dbd5af5681dcf80c9
  Variant: ViperX 300 6DOF (vx300s), default robot_name vx300s
  License of the source: BSD-3-Clause (package.xml: BSD; repo LICENSE: BSD 3-Clause, Trossen Robotics)
  Chain: vx300s/base_link -> vx300s/ee_arm_link, in the source's own frames, link and joint names.
  Limits +-(pi - 1e-5) are written ${-pi + pi_offset} in the source. No tool0: the chain ends at
  vx300s/ee_arm_link, where the gripper attaches; the gripper links (ee_gripper_link is a
  further 0.064375 m along x) are left out.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: waist limit lower/upper; shoulder limit
  lower/upper; elbow limit lower/upper; forearm_roll limit lower/upper; wrist_angle limit
  lower/upper; wrist_rotate limit lower/upper.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="trossen_viperx300s">
  <link name="vx300s/base_link"/>
  <link name="vx300s/shoulder_link"/>
  <link name="vx300s/upper_arm_link"/>
  <link name="vx300s/upper_forearm_link"/>
  <link name="vx300s/lower_forearm_link"/>
  <link name="vx300s/wrist_link"/>
  <link name="vx300s/gripper_link"/>
  <link name="vx300s/ee_arm_link"/>
  <joint name="waist" type="revolute">
    <origin xyz="0 0 0.079" rpy="0 0 0"/>
    <parent link="vx300s/base_link"/>
    <child link="vx300s/shoulder_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415826535897931" upper="3.1415826535897931" effort="10" velocity="3.1415926535897931"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0.04805" rpy="0 0 0"/>
    <parent link="vx300s/shoulder_link"/>
    <child link="vx300s/upper_arm_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8500490071139892" upper="1.2566370614359172" effort="20" velocity="3.1415926535897931"/>
  </joint>
  <joint name="elbow" type="revolute">
    <origin xyz="0.05955 0 0.3" rpy="0 0 0"/>
    <parent link="vx300s/upper_arm_link"/>
    <child link="vx300s/upper_forearm_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7627825445142729" upper="1.6057029118347832" effort="15" velocity="3.1415926535897931"/>
  </joint>
  <joint name="forearm_roll" type="revolute">
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <parent link="vx300s/upper_forearm_link"/>
    <child link="vx300s/lower_forearm_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1415826535897931" upper="3.1415826535897931" effort="2" velocity="3.1415926535897931"/>
  </joint>
  <joint name="wrist_angle" type="revolute">
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <parent link="vx300s/lower_forearm_link"/>
    <child link="vx300s/wrist_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8675022996339325" upper="2.2340214425527418" effort="5" velocity="3.1415926535897931"/>
  </joint>
  <joint name="wrist_rotate" type="revolute">
    <origin xyz="0.069744 0 0" rpy="0 0 0"/>
    <parent link="vx300s/wrist_link"/>
    <child link="vx300s/gripper_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1415826535897931" upper="3.1415826535897931" effort="1" velocity="3.1415926535897931"/>
  </joint>
  <joint name="ee_arm" type="fixed">
    <origin xyz="0.042825 0 0" rpy="0 0 0"/>
    <parent link="vx300s/gripper_link"/>
    <child link="vx300s/ee_arm_link"/>
  </joint>
</robot>
