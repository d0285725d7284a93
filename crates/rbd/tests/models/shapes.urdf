<?xml version="1.0"?>
<!-- Every way a link's shapes can be given: visual primitives, a mesh visual with a collision
     box (drawn: the box), collision only, several visuals, a fixed link's shapes
     (placed in the body it merges into), a material with a texture. -->
<robot name="shapes">
  <link name="base">
    <inertial><mass value="5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.3 0.2 0.1"/></geometry>
      <material name="steel"><color rgba="0.6 0.6 0.65 1"/><texture filename="steel.png"/></material>
    </visual>
  </link>
  <link name="upper">
    <inertial><origin xyz="0 0 0.2"/><mass value="2"/><inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.004"/></inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0.1 0.2 0.3"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </visual>
    <visual>
      <geometry><sphere radius="0.07"/></geometry>
    </visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="40" velocity="2"/>
  </joint>
  <link name="fore">
    <inertial><origin xyz="0.15 0 0"/><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.008"/></inertial>
    <visual>
      <geometry><mesh filename="package://shapes/fore.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 1.5707963 0"/>
      <geometry><box size="0.06 0.06 0.3"/></geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0 0 0.4" rpy="0 0 0.5"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="20" velocity="2"/>
  </joint>
  <link name="wrist">
    <inertial><mass value="0.5"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="wrist_joint" type="revolute">
    <parent link="fore"/><child link="wrist"/>
    <origin xyz="0.3 0 0" rpy="0 -1.5707963 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="3"/>
  </joint>
  <link name="flange">
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
    </visual>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="wrist"/><child link="flange"/>
    <origin xyz="0 0 0.08" rpy="3.14159265 0 0"/>
  </joint>
</robot>
