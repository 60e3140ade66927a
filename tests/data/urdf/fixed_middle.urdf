<?xml version="1.0"?>
<!-- Four revolute joints with fixed joints before, between (three in a row) and after them,
     in general orientations; joint_c's axis is not a unit vector, joint_d's is the default
     x. -->
<robot name="fixed_middle">
  <link name="world"/>
  <link name="pedestal"/>
  <link name="link_a"/>
  <link name="mount_1"/>
  <link name="mount_2"/>
  <link name="mount_3"/>
  <link name="link_b"/>
  <link name="link_c"/>
  <link name="sensor"/>
  <link name="link_d"/>
  <link name="ee"/>

  <joint name="world-pedestal" type="fixed">
    <parent link="world"/>
    <child link="pedestal"/>
    <origin xyz="0.5 -0.2 0.1" rpy="0 0 0.7"/>
  </joint>
  <joint name="joint_a" type="revolute">
    <parent link="pedestal"/>
    <child link="link_a"/>
    <origin xyz="0 0 0.3" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="a-mount_1" type="fixed">
    <parent link="link_a"/>
    <child link="mount_1"/>
    <origin xyz="0.05 0 0.1" rpy="1.2 0 0"/>
  </joint>
  <joint name="mount_1-mount_2" type="fixed">
    <parent link="mount_1"/>
    <child link="mount_2"/>
    <origin xyz="0 0.07 0" rpy="0 -0.4 0.9"/>
  </joint>
  <joint name="mount_2-mount_3" type="fixed">
    <parent link="mount_2"/>
    <child link="mount_3"/>
    <origin rpy="-0.3 0.5 -1.1"/>
  </joint>
  <joint name="joint_b" type="revolute">
    <parent link="mount_3"/>
    <child link="link_b"/>
    <origin xyz="0.25 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2.5" effort="1" velocity="1"/>
  </joint>
  <joint name="joint_c" type="revolute">
    <parent link="link_b"/>
    <child link="link_c"/>
    <origin xyz="0.2 0.01 -0.02" rpy="0 0 0.25"/>
    <axis xyz="0.3 0.4 0.5"/>
    <limit lower="-2.8" upper="2.8" effort="1" velocity="1"/>
  </joint>
  <joint name="c-sensor" type="fixed">
    <parent link="link_c"/>
    <child link="sensor"/>
    <origin xyz="0.04 0 0" rpy="3.141592653589793 0 0"/>
  </joint>
  <joint name="joint_d" type="continuous">
    <parent link="sensor"/>
    <child link="link_d"/>
    <origin xyz="0.06 0.02 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <joint name="d-ee" type="fixed">
    <parent link="link_d"/>
    <child link="ee"/>
    <origin xyz="0.12 -0.03 0.05" rpy="0.6 -0.2 2.0"/>
  </joint>
</robot>
