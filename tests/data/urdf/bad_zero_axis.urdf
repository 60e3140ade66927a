<?xml version="1.0"?>
<!-- A revolute joint with axis 0 0 0. -->
<robot name="zero_axis">
  <link name="base"/>
  <link name="link_1"/>
  <link name="tip"/>
  <joint name="joint_1" type="revolute">
    <parent link="base"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="bad_axis" type="revolute">
    <parent link="link_1"/>
    <child link="tip"/>
    <origin xyz="0.2 0 0"/>
    <axis xyz="0 0 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>
