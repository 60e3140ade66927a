<?xml version="1.0"?>
<!-- A wrist with a two-finger gripper whose right finger mimics the left one: the chain to
     finger_right has a mimic joint, the chain to finger_left does not. -->
<robot name="gripper">
  <link name="base"/>
  <link name="palm"/>
  <link name="finger_left"/>
  <link name="finger_right"/>
  <joint name="wrist" type="revolute">
    <parent link="base"/>
    <child link="palm"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="finger_joint" type="revolute">
    <parent link="palm"/>
    <child link="finger_left"/>
    <origin xyz="0 0.03 0.05"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" effort="1" velocity="1"/>
  </joint>
  <joint name="right_finger_joint" type="revolute">
    <parent link="palm"/>
    <child link="finger_right"/>
    <origin xyz="0 -0.03 0.05"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.8" effort="1" velocity="1"/>
    <mimic joint="finger_joint" multiplier="1" offset="0"/>
  </joint>
</robot>
