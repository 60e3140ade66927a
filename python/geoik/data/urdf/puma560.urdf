<?xml version="1.0"?>
<!--
  puma560: kinematic chain written for geoik (links and joints only; no meshes, inertia or visuals).
  There is no maker URDF of the Unimation PUMA 560. This file is built from a published
  standard Denavit-Hartenberg parameter set:
  Source repository: GitHub petercorke/robotics-toolbox-python
  File: roboticstoolbox/models/DH/Puma560.py (class Puma560, standard DH)
  Commit read: 078064ded7a20389f87f0b903bd6cddc3d53d8ea
  Variant: Corke and Armstrong-Helouvry, "A search for consensus among model parameters
           reported for the PUMA 560 robot", ICRA 1994, with d3 = 0.15005 m (the toolbox's
           1995 revision) and the base height d1 = 0.672 m; joint ranges from Wang and Chen,
           IEEE Trans. Robotics and Automation 7(4), 1991, as the toolbox gives them.
  License of the source: MIT (repo LICENSE)
  DH (d, a, alpha) per joint, as in the toolbox: 1: 0.672, 0, pi/2; 2: 0, 0.4318, 0;
  3: 0.15005, 0.0203, -pi/2; 4: 0.4318, 0, pi/2; 5: 0, 0, -pi/2; 6: 0, 0, 0.
  Frames: base_link is DH frame 0; tool0 is DH frame 6 (flange, no tool). Each standard DH
  link transform Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i) is split at the joint: joint i+1 has
  origin xyz="a_i 0 d_i" rpy="alpha_i 0 0", and the fixed joint6-tool0 carries link 6 (identity).
  Link and joint names are ours. pi/2 and the limits (qlim in degrees times pi/180) are written
  as the evaluated doubles to 17 significant digits. The toolbox gives no effort or velocity
  limits: effort="0" velocity="0" are placeholders, only so that the file is valid URDF.
-->
<robot name="puma560">
  <link name="base_link"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <link name="link5"/>
  <link name="link6"/>
  <link name="tool0"/>
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7925268031909272" upper="2.7925268031909272" effort="0" velocity="0"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="0 0 0.672" rpy="1.5707963267948966 0 0"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.78539816339744828" upper="3.9269908169872414" effort="0" velocity="0"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin xyz="0.4318 0 0" rpy="0 0 0"/>
    <parent link="link2"/>
    <child link="link3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9269908169872414" upper="0.78539816339744828" effort="0" velocity="0"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin xyz="0.0203 0 0.15005" rpy="-1.5707963267948966 0 0"/>
    <parent link="link3"/>
    <child link="link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="2.9670597283903604" effort="0" velocity="0"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin xyz="0 0 0.4318" rpy="1.5707963267948966 0 0"/>
    <parent link="link4"/>
    <child link="link5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="0" velocity="0"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <parent link="link5"/>
    <child link="link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.6425758103049164" upper="4.6425758103049164" effort="0" velocity="0"/>
  </joint>
  <joint name="joint6-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link6"/>
    <child link="tool0"/>
  </joint>
</robot>
