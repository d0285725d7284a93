<?xml version="1.0"?>
<!-- A deliberately awkward arm for the reference tests: non-axis-aligned joint axes, rpy origins,
     off-diagonal inertias with rotated inertial frames, a fixed link in the middle of the chain,
     a prismatic joint and a continuous joint. -->
<robot name="awkward">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <link name="l1">
    <inertial>
      <origin xyz="0.02 -0.03 0.12" rpy="0.1 -0.2 0.3"/>
      <mass value="2.2"/>
      <inertia ixx="0.031" ixy="0.002" ixz="-0.003" iyy="0.027" iyz="0.004" izz="0.012"/>
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0.01 0.02 0.15" rpy="0.05 -0.1 0.2"/>
    <axis xyz="0.36 0.48 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="150" velocity="2.0"/>
  </joint>
  <link name="l2">
    <inertial>
      <origin xyz="0.15 0.01 -0.02" rpy="-0.3 0.2 0.1"/>
      <mass value="1.7"/>
      <inertia ixx="0.008" ixy="-0.001" ixz="0.0015" iyy="0.021" iyz="0.0007" izz="0.019"/>
    </inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0.03 -0.01 0.25" rpy="1.2 0.3 -0.4"/>
    <axis xyz="0 0.6 -0.8"/>
    <limit lower="-2" upper="2" effort="120" velocity="2.0"/>
  </joint>
  <link name="bracket">
    <inertial>
      <origin xyz="0.04 0.02 0.01" rpy="0.4 0.5 0.6"/>
      <mass value="0.6"/>
      <inertia ixx="0.0021" ixy="0.0003" ixz="-0.0002" iyy="0.0017" iyz="0.0001" izz="0.0025"/>
    </inertial>
  </link>
  <joint name="bracket_joint" type="fixed">
    <parent link="l2"/>
    <child link="bracket"/>
    <origin xyz="0.3 0.02 0.01" rpy="0.2 -0.6 0.9"/>
  </joint>
  <link name="slider">
    <inertial>
      <origin xyz="0.0 0.05 0.1" rpy="0 0 0.7"/>
      <mass value="1.1"/>
      <inertia ixx="0.006" ixy="0.0005" ixz="0.0004" iyy="0.005" iyz="-0.0006" izz="0.003"/>
    </inertial>
  </link>
  <joint name="j3" type="prismatic">
    <parent link="bracket"/>
    <child link="slider"/>
    <origin xyz="0.05 0.0 0.04" rpy="-0.5 0.25 0.1"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="-0.2" upper="0.3" effort="300" velocity="0.5"/>
  </joint>
  <link name="l4">
    <inertial>
      <origin xyz="0.01 0.1 0.02" rpy="0.3 0.3 0.3"/>
      <mass value="0.9"/>
      <inertia ixx="0.004" ixy="0.0002" ixz="0.0001" iyy="0.0025" iyz="-0.0003" izz="0.0041"/>
    </inertial>
  </link>
  <joint name="j4" type="revolute">
    <parent link="slider"/>
    <child link="l4"/>
    <origin xyz="0.0 0.1 0.2" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="3.0"/>
  </joint>
  <link name="l5">
    <inertial>
      <origin xyz="0.03 0.0 0.06" rpy="0 0.4 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0012" ixy="0.0001" ixz="-0.0002" iyy="0.0011" iyz="0.00015" izz="0.0007"/>
    </inertial>
  </link>
  <joint name="j5" type="continuous">
    <parent link="l4"/>
    <child link="l5"/>
    <origin xyz="0.02 0.2 -0.03" rpy="0.7 0 -0.2"/>
    <axis xyz="0.48 0.6 0.64"/>
  </joint>
  <link name="l6">
    <inertial>
      <origin xyz="0.0 0.0 0.03" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="j6" type="revolute">
    <parent link="l5"/>
    <child link="l6"/>
    <origin xyz="0.0 0.01 0.12" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="20" velocity="4.0"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="l6"/>
    <child link="tool"/>
    <origin xyz="0.01 -0.02 0.08" rpy="0.3 -0.2 0.1"/>
  </joint>
</robot>
