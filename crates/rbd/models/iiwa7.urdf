<?xml version="1.0"?>
<!-- KUKA LBR iiwa 7 R800, written from shared/data/iiwa7-r800.md (geometry and inertias: lbr-stack
     lbr_description, Apache-2.0; torque limits: RobotLocomotion/models, BSD-3-Clause).
     Every link frame is parallel to the base at q = 0. The tool frame sits tool_length = 0.06 m
     beyond the flange along its z axis: the centre of the U-joint of the crank experiment. -->
<robot name="iiwa7">
  <link name="link_0">
    <inertial>
      <origin xyz="-0.012857 0 0.069964" rpy="0 0 0"/>
      <mass value="4.855658"/>
      <inertia ixx="0.017839" ixy="0" ixz="0.000781" iyy="0.022294" iyz="0" izz="0.021334"/>
    </inertial>
  </link>
  <link name="link_1">
    <inertial>
      <origin xyz="0 -0.034819 0.123299" rpy="0 0 0"/>
      <mass value="3.394011"/>
      <inertia ixx="0.021383" ixy="0" ixz="0" iyy="0.020403" iyz="0.003797" izz="0.007563"/>
    </inertial>
  </link>
  <joint name="A1" type="revolute">
    <parent link="link_0"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.1475" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597284" upper="2.9670597284" effort="176" velocity="1.7104226670"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0 0.039793 0.086944" rpy="0 0 0"/>
      <mass value="4.031991"/>
      <inertia ixx="0.031697" ixy="0" ixz="0" iyy="0.030080" iyz="0.005889" izz="0.009666"/>
    </inertial>
  </link>
  <joint name="A2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 -0.0105 0.1925" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951024" upper="2.0943951024" effort="176" velocity="1.7104226670"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0 0.034819 0.123299" rpy="0 0 0"/>
      <mass value="3.394011"/>
      <inertia ixx="0.021383" ixy="0" ixz="0" iyy="0.020403" iyz="-0.003797" izz="0.007563"/>
    </inertial>
  </link>
  <joint name="A3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0.0105 0.2075" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597284" upper="2.9670597284" effort="110" velocity="1.7453292520"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0 -0.039793 0.086944" rpy="0 0 0"/>
      <mass value="4.031989"/>
      <inertia ixx="0.031695" ixy="0" ixz="0" iyy="0.030079" iyz="-0.005889" izz="0.009665"/>
    </inertial>
  </link>
  <joint name="A4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0.0105 0.1925" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951024" upper="2.0943951024" effort="110" velocity="2.2689280276"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0 -0.029824 0.076267" rpy="0 0 0"/>
      <mass value="1.529239"/>
      <inertia ixx="0.008485" ixy="0" ixz="0" iyy="0.007136" iyz="0.002806" izz="0.003848"/>
    </inertial>
  </link>
  <joint name="A5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 -0.0105 0.2075" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597284" upper="2.9670597284" effort="110" velocity="2.4434609528"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0.07102 0.00495" rpy="0 0 0"/>
      <mass value="2.403626"/>
      <inertia ixx="0.007067" ixy="0" ixz="0" iyy="0.006804" iyz="0.000311" izz="0.004629"/>
    </inertial>
  </link>
  <joint name="A6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 -0.0707 0.1925" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951024" upper="2.0943951024" effort="40" velocity="3.1415926536"/>
  </joint>
  <link name="link_7">
    <inertial>
      <origin xyz="0.000003 -0.000002 0.013782" rpy="0 0 0"/>
      <mass value="0.259474"/>
      <inertia ixx="0.000171" ixy="0" ixz="0" iyy="0.000171" iyz="0" izz="0.000299"/>
    </inertial>
  </link>
  <joint name="A7" type="revolute">
    <parent link="link_6"/>
    <child link="link_7"/>
    <origin xyz="0 0.0707 0.091" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261910" upper="3.0543261910" effort="40" velocity="3.1415926536"/>
  </joint>
  <link name="flange"/>
  <joint name="flange_joint" type="fixed">
    <parent link="link_7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.035" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="flange"/>
    <child link="tool"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>
</robot>
