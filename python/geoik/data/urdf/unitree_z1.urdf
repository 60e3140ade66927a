<?xml version="1.0"?>
<!--
  unitree_z1: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub unitreerobotics/z1_ros
  File: z1_controller/config/z1.urdf
  Commit read: 40ee65e9648c950a49b87a0b08da50ba6992f17d
  Variant: Z1 arm without gripper (the controller's z1.urdf)
  License of the source: BSD-3-Clause (repo LICENSE; package.xml: BSD)
  Chain: link00 -> link06, in the source's own frames, link and joint names.
  No tool0 and no gripper: the chain ends at link06. The source's world -> link00 joint is left out.
  At q = 0 the upper arm points backwards (joint3 at x = -0.35).
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="unitree_z1">
  <link name="link00"/>
  <link name="link01"/>
  <link name="link02"/>
  <link name="link03"/>
  <link name="link04"/>
  <link name="link05"/>
  <link name="link06"/>
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0.0585" rpy="0 0 0"/>
    <parent link="link00"/>
    <child link="link01"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="30.0" velocity="3.1415"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <parent link="link01"/>
    <child link="link02"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.9670597283903604" effort="60.0" velocity="3.1415"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin xyz="-0.35 0 0" rpy="0 0 0"/>
    <parent link="link02"/>
    <child link="link03"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8797932657906435" upper="0.0" effort="30.0" velocity="3.1415"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin xyz="0.218 0 0.057" rpy="0 0 0"/>
    <parent link="link03"/>
    <child link="link04"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5184364492350666" upper="1.5184364492350666" effort="30.0" velocity="3.1415"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin xyz="0.07 0.0 0.0" rpy="0 0 0"/>
    <parent link="link04"/>
    <child link="link05"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3439035240356338" upper="1.3439035240356338" effort="30.0" velocity="3.1415"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin xyz="0.0492 0.0 0.0" rpy="0 0 0"/>
    <parent link="link05"/>
    <child link="link06"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="30.0" velocity="3.1415"/>
  </joint>
</robot>
