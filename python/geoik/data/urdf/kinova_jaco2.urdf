<?xml version="1.0"?>
<!--
  kinova_jaco2: kinematic chain transcribed for geoik (links and joints only; no meshes, inertia or visuals).
  Source repository: GitHub Kinovarobotics/kinova-ros
  File: kinova_description/urdf/j2n6s300.xacro
        kinova_description/urdf/kinova_common.xacro
        (expanded from kinova_description/urdf/j2n6s300_standalone.xacro)
  Commit read: 924781d3dfe241b2b94b3c72a804b80d3658cf02
  Variant: JACO2 6-DOF non-spherical (60-degree) wrist, 3 fingers (j2n6s300)
  License of the source: BSD-3-Clause (package.xml: BSD; repo LICENSE: BSD, Kinova Robotics)
  Chain: j2n6s300_link_base -> j2n6s300_end_effector, in the source's own frames, link and joint names.
  J_PI is the literal 3.1415926535897931 in kinova_common.xacro. joint_1, joint_4, joint_5, joint_6
  are continuous (no position limits). The wrist joints 4-5 and 5-6 meet at 60 degrees (origin
  rpy J_PI/3). No tool0: the chain ends at j2n6s300_end_effector, 0.16 m from link_6. The
  root/world links and the finger joints are left out. q = 0 lies outside joint_2's range
  (0.82 to 5.46 rad) and folds the arm through the base.
  Written in the source as expressions (pi, radians(), degree arithmetic) and given here
  as the evaluated double to 17 significant digits: j2n6s300_joint_2 origin rpy; j2n6s300_joint_2
  limit lower/upper; j2n6s300_joint_3 limit lower/upper; j2n6s300_joint_4 origin rpy;
  j2n6s300_joint_5 origin rpy; j2n6s300_joint_6 origin rpy; j2n6s300_joint_end_effector origin
  rpy.
  All other numbers are written with the source's digits. effort/velocity are the source's
  values, kept only so that the file is valid URDF; geoik does not use them.
-->
<robot name="kinova_jaco2">
  <link name="j2n6s300_link_base"/>
  <link name="j2n6s300_link_1"/>
  <link name="j2n6s300_link_2"/>
  <link name="j2n6s300_link_3"/>
  <link name="j2n6s300_link_4"/>
  <link name="j2n6s300_link_5"/>
  <link name="j2n6s300_link_6"/>
  <link name="j2n6s300_end_effector"/>
  <joint name="j2n6s300_joint_1" type="continuous">
    <origin xyz="0 0 0.15675" rpy="0 3.1415926535897931 0"/>
    <parent link="j2n6s300_link_base"/>
    <child link="j2n6s300_link_1"/>
    <axis xyz="0 0 1"/>
    <limit effort="40" velocity="0.62831853071795862"/>
  </joint>
  <joint name="j2n6s300_joint_2" type="revolute">
    <origin xyz="0 0.0016 -0.11875" rpy="-1.5707963267948966 0 3.1415926535897931"/>
    <parent link="j2n6s300_link_1"/>
    <child link="j2n6s300_link_2"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.82030474843733492" upper="5.4628805587422518" effort="80" velocity="0.62831853071795862"/>
  </joint>
  <joint name="j2n6s300_joint_3" type="revolute">
    <origin xyz="0 -0.410 0" rpy="0 3.1415926535897931 0"/>
    <parent link="j2n6s300_link_2"/>
    <child link="j2n6s300_link_3"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.33161255787892263" upper="5.9515727493006638" effort="40" velocity="0.62831853071795862"/>
  </joint>
  <joint name="j2n6s300_joint_4" type="continuous">
    <origin xyz="0 0.2073 -0.0114" rpy="-1.5707963267948966 0 3.1415926535897931"/>
    <parent link="j2n6s300_link_3"/>
    <child link="j2n6s300_link_4"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="0.83775804095727813"/>
  </joint>
  <joint name="j2n6s300_joint_5" type="continuous">
    <origin xyz="0 -0.03703 -0.06414" rpy="1.0471975511965976 0 3.1415926535897931"/>
    <parent link="j2n6s300_link_4"/>
    <child link="j2n6s300_link_5"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="0.83775804095727813"/>
  </joint>
  <joint name="j2n6s300_joint_6" type="continuous">
    <origin xyz="0 -0.03703 -0.06414" rpy="1.0471975511965976 0 3.1415926535897931"/>
    <parent link="j2n6s300_link_5"/>
    <child link="j2n6s300_link_6"/>
    <axis xyz="0 0 1"/>
    <limit effort="20" velocity="0.83775804095727813"/>
  </joint>
  <joint name="j2n6s300_joint_end_effector" type="fixed">
    <origin xyz="0 0 -0.1600" rpy="3.1415926535897931 0 1.5707963267948966"/>
    <parent link="j2n6s300_link_6"/>
    <child link="j2n6s300_end_effector"/>
  </joint>
</robot>
