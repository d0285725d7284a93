<?xml version="1.0"?>
<!-- A test tree for the URDF loader: branches, names out of file order, elements that change nothing. -->
<robot name="branched">
  <material name="blue"><color rgba="0 0 1 1"/></material>
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0.1 -0.2 0.3"/>
      <mass value="5.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/><texture/></material>
    </visual>
    <collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision>
  </link>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0.1 -0.2 0.3"/>
      <mass value="3.0"/>
      <inertia ixx="0.04" ixy="0.001" ixz="0" iyy="0.05" iyz="0" izz="0.02"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/><texture/></material>
    </visual>
    <collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision>
  </link>
  <joint name="torso_lift" type="prismatic">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <link name="r_upper">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0.1 -0.2 0.3"/>
      <mass value="1.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/><texture/></material>
    </visual>
    <collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision>
  </link>
  <joint name="r_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="r_upper"/>
    <origin xyz="0 -0.2 0.4" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <link name="r_fore">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0.1 -0.2 0.3"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.008"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/><texture/></material>
    </visual>
    <collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision>
  </link>
  <joint name="r_elbow" type="continuous">
    <parent link="r_upper"/>
    <child link="r_fore"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    
  </joint>
  <link name="l_upper">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0.1 -0.2 0.3"/>
      <mass value="1.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/><texture/></material>
    </visual>
    <collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision>
  </link>
  <joint name="l_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="l_upper"/>
    <origin xyz="0 0.2 0.4" rpy="-0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <link name="l_fore">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0.1 -0.2 0.3"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.008"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/><texture/></material>
    </visual>
    <collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper"/>
    <child link="l_fore"/>
    <origin xyz="0.3 0 0" rpy="0 0 0.5"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <link name="l_hand">
    <inertial>
      <origin xyz="0.03 0 0" rpy="0.1 -0.2 0.3"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/><texture/></material>
    </visual>
    <collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision>
  </link>
  <joint name="l_wrist" type="revolute">
    <parent link="l_fore"/>
    <child link="l_hand"/>
    <origin xyz="0.25 0 0" rpy="0 0.3 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0.1 -0.2 0.3"/>
      <mass value="0.8"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/><texture/></material>
    </visual>
    <collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision>
  </link>
  <joint name="head_pan" type="revolute">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0 0 0.55" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <link name="antenna">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0.1 -0.2 0.3"/>
      <mass value="0.01"/>
      <inertia ixx="2e-07" ixy="2.000005e-07" ixz="0" iyy="2e-07" iyz="0" izz="1e-09"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/><texture/></material>
    </visual>
    <collision><geometry><box size="0.1 0.1 0.2"/></geometry></collision>
  </link>
  <joint name="antenna_joint" type="fixed">
    <parent link="head"/>
    <child link="antenna"/>
    <origin xyz="0.05 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    
  </joint>
  <gazebo reference="head"><sensor name="cam" type="camera"><camera><image><width>640</width></image></camera></sensor></gazebo>
  <transmission name="t1"><type>transmission_interface/SimpleTransmission</type><joint name="r_shoulder"><hardwareInterface>EffortJointInterface</hardwareInterface></joint></transmission>
</robot>
