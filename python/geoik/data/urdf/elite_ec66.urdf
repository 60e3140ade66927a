<?xml version="1.0"?>
<!--
  elite_ec66: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub Elite-Robots/ROS
  File: src/elite_description/urdf/ec66_description.urdf
  Commit read: 8387ad5269152b749d18005136576141aa96dfb9
  Variant: EC66 (ec66_description)
  License of the source: none stated (package.xml license: TODO; no LICENSE file in the repo)
  Chain: base_link -> flan, in the source's own frames, link and joint names.
  The source writes pi/2 as 1.5708 and pi as 3.1416. No tool0: the chain ends at the source's flange
  link "flan", whose origin is 0.48 mm off joint6's axis (xyz "0 -0.089 -0.00047661").
  The source's world -> base_link joint is left out. joint6 turns about -y.
  All numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="elite_ec66">
  <link name="base_link"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <link name="link5"/>
  <link name="link6"/>
  <link name="flan"/>
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0.096" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" effort="150" velocity="2.6199"/>
  </joint>
  <joint name="joint2" type="revolute">
    <origin xyz="0 0.122 0" rpy="0 1.5708 0"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="150" velocity="2.6199"/>
  </joint>
  <joint name="joint3" type="revolute">
    <origin xyz="0 -0.122 0.418" rpy="0 0 0"/>
    <parent link="link2"/>
    <child link="link3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7925" upper="2.7925" effort="150" velocity="3.3161"/>
  </joint>
  <joint name="joint4" type="revolute">
    <origin xyz="0 0 0.398" rpy="0 1.5708 0"/>
    <parent link="link3"/>
    <child link="link4"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="28" velocity="4.5379"/>
  </joint>
  <joint name="joint5" type="revolute">
    <origin xyz="0 0.122 0" rpy="0 0 0"/>
    <parent link="link4"/>
    <child link="link5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" effort="28" velocity="4.5379"/>
  </joint>
  <joint name="joint6" type="revolute">
    <origin xyz="0 0 0.098" rpy="0 0 0"/>
    <parent link="link5"/>
    <child link="link6"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="28" velocity="4.5379"/>
  </joint>
  <joint name="flan_joint" type="fixed">
    <origin xyz="0 -0.089 -0.00047661" rpy="-1.5708 0 3.1416"/>
    <parent link="link6"/>
    <child link="flan"/>
  </joint>
</robot>
