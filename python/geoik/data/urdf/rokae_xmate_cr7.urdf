<?xml version="1.0"?>
<!--
  rokae_xmate_cr7: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub RokaeRobot/rokae_ros2
  File: rokae_description/urdf/xMateCR7.urdf.xacro
  Commit read: d6a508c38513d4c39b2f10f14275d0e26df7fb43
  Variant: xMate CR7 (xMateCR7); the package also has xMateCR12/18/20/35, xMateSR4/5, AR5 and xMatePro7
  License of the source: Apache-2.0 (repo LICENSE; package.xml: Apache License 2.0)
  Chain: xMateCR7_base -> xMateCR7_link6, in the source's own frames, link and joint names.
  No flange or tool0 link: the chain ends at xMateCR7_link6. The world link and its fixed joint are
  left out.
  Joint origins are written as in the source (joint1 at the base origin, joint6 0.1265 m
  past joint5).
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="rokae_xmate_cr7">
  <link name="xMateCR7_base"/>
  <link name="xMateCR7_link1"/>
  <link name="xMateCR7_link2"/>
  <link name="xMateCR7_link3"/>
  <link name="xMateCR7_link4"/>
  <link name="xMateCR7_link5"/>
  <link name="xMateCR7_link6"/>
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="xMateCR7_base"/>
    <child link="xMateCR7_link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543" upper="3.0543" effort="194" velocity="3.141592653589793"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="0 0 0.296" rpy="0 0 0"/>
    <parent link="xMateCR7_link1"/>
    <child link="xMateCR7_link2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0543" upper="3.0543" effort="194" velocity="3.141592653589793"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin xyz="0 0 0.49" rpy="0 0 0"/>
    <parent link="xMateCR7_link2"/>
    <child link="xMateCR7_link3"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.0543" upper="3.0543" effort="102" velocity="4.084070449666731"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin xyz="0 0 0.36" rpy="0 0 0"/>
    <parent link="xMateCR7_link3"/>
    <child link="xMateCR7_link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543" upper="3.0543" effort="66" velocity="4.1887902047863905"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin xyz="0 -0.151 0" rpy="0 0 0"/>
    <parent link="xMateCR7_link4"/>
    <child link="xMateCR7_link5"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.0543" upper="3.0543" effort="66" velocity="4.1887902047863905"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin xyz="0 0 0.1265" rpy="0.0 0.0 0"/>
    <parent link="xMateCR7_link5"/>
    <child link="xMateCR7_link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543" upper="3.0543" effort="29" velocity="5.235987755982989"/>
  </joint>
</robot>
