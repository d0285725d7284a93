<?xml version="1.0"?>
<!-- KUKA LBR iiwa 7 R800 with the parameters of the authors' own toolbox Exp[licit]
     (explicit-robotics/Explicit-MATLAB, robots/iiwa7.m), as transcribed in shared/data/iiwa7-explicit.md:
     product-of-exponentials form, every frame parallel to the base at q = 0, COMs relative to each
     joint's axis origin, diagonal inertias about the COM, flange 0.0314 m beyond joint 7.
     Position and velocity limits from the same file; torque limits (not in it) from the lbr-stack
     model (shared/data/iiwa7-r800.md). The base link carries no inertia (it never moves). -->
<robot name="iiwa7-explicit">
  <link name="link_0"/>
  <link name="link_1">
    <inertial>
      <origin xyz="0 -0.0187 0.1016" rpy="0 0 0"/>
      <mass value="2.7426"/>
      <inertia ixx="0.24" ixy="0" ixz="0" iyy="0.024" iyz="0" izz="0.0128"/>
    </inertial>
  </link>
  <joint name="A1" type="revolute">
    <parent link="link_0"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.1525" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597284" upper="2.9670597284" effort="176" velocity="1.7453292520"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="-0.00021 0.025 0.0825" rpy="0 0 0"/>
      <mass value="4.9464"/>
      <inertia ixx="0.0468" ixy="0" ixz="0" iyy="0.0282" iyz="0" izz="0.0101"/>
    </inertial>
  </link>
  <joint name="A2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 -0.011 0.1875" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951024" upper="2.0943951024" effort="176" velocity="1.9198621772"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="-0.0002 0.0195 0.0984" rpy="0 0 0"/>
      <mass value="2.5451"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.06"/>
    </inertial>
  </link>
  <joint name="A3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0.011 0.2125" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597284" upper="2.9670597284" effort="110" velocity="1.7453292520"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="-0.00021 -0.0201 0.086" rpy="0 0 0"/>
      <mass value="4.6376"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.027" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="A4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0.011 0.1875" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951024" upper="2.0943951024" effort="110" velocity="2.2689280276"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="-4e-05 -0.0135 0.066" rpy="0 0 0"/>
      <mass value="1.714"/>
      <inertia ixx="0.019" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.012"/>
    </inertial>
  </link>
  <joint name="A5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 -0.011 0.2125" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597284" upper="2.9670597284" effort="110" velocity="2.2689280276"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="-0.00035 0.0514 0.0171" rpy="0 0 0"/>
      <mass value="2.4272"/>
      <inertia ixx="0.007" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <joint name="A6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 -0.062 0.1875" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951024" upper="2.0943951024" effort="40" velocity="3.1415926536"/>
  </joint>
  <link name="link_7">
    <inertial>
      <origin xyz="-1e-05 0.0001 0.011" rpy="0 0 0"/>
      <mass value="0.4219"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="A7" type="revolute">
    <parent link="link_6"/>
    <child link="link_7"/>
    <origin xyz="0 0.062 0.0796" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261910" upper="3.0543261910" effort="40" velocity="3.1415926536"/>
  </joint>
  <link name="flange"/>
  <joint name="flange_joint" type="fixed">
    <parent link="link_7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.0314" rpy="0 0 0"/>
  </joint>
</robot>
