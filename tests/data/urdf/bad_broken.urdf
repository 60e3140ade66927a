<?xml version="1.0"?>
<!-- Cut off in the middle: not well-formed XML. -->
<robot name="broken">
  <link name="base"/>
  <link name="tip"/>
  <joint name="joint_1" type="revolute">
    <parent link="base"/>
    <child link="tip"
