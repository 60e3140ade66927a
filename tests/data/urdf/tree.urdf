<?xml version="1.0"?>
<!-- A branching tree: two arms and a head on a torso, a prismatic finger on the left arm
     (off every path the tests load) and a transmission whose nested <joint> must not be
     read as a joint. Leaves: left_tip, left_finger, right_tip, camera. -->
<robot name="two_arms">
  <link name="torso"/>
  <link name="left_base"/>
  <link name="left_1"/>
  <link name="left_2"/>
  <link name="left_3"/>
  <link name="left_tip"/>
  <link name="left_finger"/>
  <link name="right_1"/>
  <link name="right_2"/>
  <link name="right_tip"/>
  <link name="head"/>
  <link name="camera"/>

  <joint name="torso-left_base" type="fixed">
    <parent link="torso"/>
    <child link="left_base"/>
    <origin xyz="0 0.2 0.4" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <joint name="left_j1" type="revolute">
    <parent link="left_base"/>
    <child link="left_1"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="left_j2" type="revolute">
    <parent link="left_1"/>
    <child link="left_2"/>
    <origin xyz="0 0 0.1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="left_j3" type="revolute">
    <parent link="left_2"/>
    <child link="left_3"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="1" velocity="1"/>
  </joint>
  <joint name="left_3-tip" type="fixed">
    <parent link="left_3"/>
    <child link="left_tip"/>
    <origin xyz="0.25 0 0"/>
  </joint>
  <joint name="left_finger_joint" type="prismatic">
    <parent link="left_3"/>
    <child link="left_finger"/>
    <origin xyz="0.2 0.02 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/>
  </joint>
  <joint name="right_j1" type="revolute">
    <parent link="torso"/>
    <child link="right_1"/>
    <origin xyz="0 -0.2 0.4" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="right_j2" type="continuous">
    <parent link="right_1"/>
    <child link="right_2"/>
    <origin xyz="0.3 0 0.02" rpy="0 0.3 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="right_2-tip" type="fixed">
    <parent link="right_2"/>
    <child link="right_tip"/>
    <origin xyz="0.2 0 0"/>
  </joint>
  <joint name="head_pan" type="continuous">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0 0 0.6"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="head-camera" type="fixed">
    <parent link="head"/>
    <child link="camera"/>
    <origin xyz="0.1 0 0.05"/>
  </joint>

  <transmission name="left_j1_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="left_j1">
      <hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface>
    </joint>
    <actuator name="left_j1_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
</robot>
