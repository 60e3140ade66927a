<?xml version="1.0"?>
<!--
  dobot_nova5: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub Dobot-Arm/TCP-IP-ROS-6AXis
  File: dobot_description/urdf/nova5_robot.urdf
  Commit read: 8f2ef927a517e295cfb45d6fb66ca1e035e734e7
  Variant: Nova 5 (nova5_robot)
  License of the source: MIT (package.xml and repo LICENSE)
  Chain: base_link -> Link6, in the source's own frames, link and joint names.
  CAD-exported numbers: joint1 axis "0 0 0.999999999999855" is not of unit length (URDF readers
  normalise it). joint2 pitch and joint4 yaw are 1.5358662... rad (88.0 deg) where pi/2 would be, and
  joint3/joint4 xyz carry matching y parts (lengths 0.4 and 0.33 m at 2.0 deg): link2 and link3 are
  turned 2 deg about their own z, and joints 2, 3, 4 stay parallel (to 1e-9).
  1.5708 in joint5/joint6 is pi/2 rounded (3.7e-6 rad off).
  No tool0: the chain ends at Link6. The source's dummy_link -> base_link joint is left out.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="dobot_nova5">
  <link name="base_link"/>
  <link name="Link1"/>
  <link name="Link2"/>
  <link name="Link3"/>
  <link name="Link4"/>
  <link name="Link5"/>
  <link name="Link6"/>
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0.240000000000178" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="Link1"/>
    <axis xyz="0 0 0.999999999999855"/>
    <limit lower="-6.28" upper="6.28" effort="0" velocity="0"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="0 0 0" rpy="-1.57080287682252 1.53586622836832 3.14159265358979"/>
    <parent link="Link1"/>
    <child link="Link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="0" velocity="0"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin xyz="-0.399756009268664 -0.0139690033141953 0" rpy="0 0 0"/>
    <parent link="Link2"/>
    <child link="Link3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.79" upper="2.79" effort="0" velocity="0"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin xyz="-0.329798707647103 -0.0115244277211674 0.134999532858734" rpy="0 0 -1.53586622840712"/>
    <parent link="Link3"/>
    <child link="Link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="0" velocity="0"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin xyz="0 -0.12 0" rpy="1.5708 0 0"/>
    <parent link="Link4"/>
    <child link="Link5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="0" velocity="0"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin xyz="0 0.088328 0" rpy="-1.5708 0 0"/>
    <parent link="Link5"/>
    <child link="Link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="0" velocity="0"/>
  </joint>
</robot>
