<?xml version="1.0"?>
<!--
  trossen_widowx250s: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub Interbotix/interbotix_ros_manipulators
  File: interbotix_ros_xsarms/interbotix_xsarm_descriptions/urdf/wx250s.urdf.xacro
  Commit read: 0bb2b0e6d0e619bff02cf74dbd5af5681dcf80c9
  Variant: WidowX 250 6DOF (wx250s), default robot_name wx250s
  License of the source: BSD-3-Clause (package.xml: BSD; repo LICENSE: BSD 3-Clause, Trossen Robotics)
  Chain: wx250s/base_link -> wx250s/ee_arm_link, in the source's own frames, link and joint names.
  Limits +-(pi - 1e-5) are written ${-pi + pi_offset} in the source. No tool0: the chain ends at
  wx250s/ee_arm_link, where the gripper attaches; the gripper links (ee_gripper_link is a
  further 0.050575 m along x) are left out.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: waist limit lower/upper; shoulder limit
  lower/upper; elbow limit lower/upper; forearm_roll limit lower/upper; wrist_angle limit
  lower/upper; wrist_rotate limit lower/upper.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="trossen_widowx250s">
  <link name="wx250s/base_link"/>
  <link name="wx250s/shoulder_link"/>
  <link name="wx250s/upper_arm_link"/>
  <link name="wx250s/upper_forearm_link"/>
  <link name="wx250s/lower_forearm_link"/>
  <link name="wx250s/wrist_link"/>
  <link name="wx250s/gripper_link"/>
  <link name="wx250s/ee_arm_link"/>
  <joint name="waist" type="revolute">
    <origin xyz="0 0 0.072" rpy="0 0 0"/>
    <parent link="wx250s/base_link"/>
    <child link="wx250s/shoulder_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415826535897931" upper="3.1415826535897931" effort="10" velocity="3.1415926535897931"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0.03865" rpy="0 0 0"/>
    <parent link="wx250s/shoulder_link"/>
    <child link="wx250s/upper_arm_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8849555921538759" upper="1.9896753472735358" effort="20" velocity="3.1415926535897931"/>
  </joint>
  <joint name="elbow" type="revolute">
    <origin xyz="0.04975 0 0.25" rpy="0 0 0"/>
    <parent link="wx250s/upper_arm_link"/>
    <child link="wx250s/upper_forearm_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.1467549799530254" upper="1.6057029118347832" effort="15" velocity="3.1415926535897931"/>
  </joint>
  <joint name="forearm_roll" type="revolute">
    <origin xyz="0.175 0 0" rpy="0 0 0"/>
    <parent link="wx250s/upper_forearm_link"/>
    <child link="wx250s/lower_forearm_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1415826535897931" upper="3.1415826535897931" effort="2" velocity="3.1415926535897931"/>
  </joint>
  <joint name="wrist_angle" type="revolute">
    <origin xyz="0.075 0 0" rpy="0 0 0"/>
    <parent link="wx250s/lower_forearm_link"/>
    <child link="wx250s/wrist_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7453292519943295" upper="2.1467549799530254" effort="5" velocity="3.1415926535897931"/>
  </joint>
  <joint name="wrist_rotate" type="revolute">
    <origin xyz="0.065 0 0" rpy="0 0 0"/>
    <parent link="wx250s/wrist_link"/>
    <child link="wx250s/gripper_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1415826535897931" upper="3.1415826535897931" effort="1" velocity="3.1415926535897931"/>
  </joint>
  <joint name="ee_arm" type="fixed">
    <origin xyz="0.043 0 0" rpy="0 0 0"/>
    <parent link="wx250s/gripper_link"/>
    <child link="wx250s/ee_arm_link"/>
  </joint>
</robot>
