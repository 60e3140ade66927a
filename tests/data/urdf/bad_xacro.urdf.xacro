<?xml version="1.0"?>
<!-- Xacro, not URDF: the reader must say to run xacro first. -->
<robot name="needs_xacro" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="d1" value="0.1625"/>
  <link name="base_link"/>
  <link name="shoulder_link"/>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 ${d1}"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
