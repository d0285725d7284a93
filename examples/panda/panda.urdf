<?xml version="1.0"?>
<!-- Written by scripts/make_example_urdfs.py: an example arm with the Franka Emika
     Panda's kinematics and limits; masses after Gaz et al. 2019, CoM and inertias ours (not a
     calibrated model). -->
<robot name="panda">
  <link name="panda_link0">
    <inertial>
      <origin xyz="-0.025 0 0.06" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.0100775" ixy="0" ixz="0" iyy="0.0100775" iyz="0" izz="0.00928"/>
    </inertial>
    <visual>
      <origin xyz="-0.025 0 0.06" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.08" length="0.15"/>
      </geometry>
    </visual>
  </link>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0 -0.04 -0.05" rpy="0 0 0"/>
      <mass value="4.97068"/>
      <inertia ixx="0.0369488" ixy="0" ixz="0" iyy="0.0369488" iyz="0" izz="0.00894723"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.04 -0.05" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.28"/>
      </geometry>
    </visual>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="0 -0.03 0" rpy="0 0 0"/>
      <mass value="0.646926"/>
      <inertia ixx="0.00135854" ixy="0" ixz="0" iyy="0.00116447" iyz="0" izz="0.00135854"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.03 0" rpy="-1.570796327 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.12"/>
      </geometry>
    </visual>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.03 0.04 -0.07" rpy="0 0 0"/>
      <mass value="3.2286"/>
      <inertia ixx="0.0197214" ixy="0" ixz="0" iyy="0.0197214" iyz="0" izz="0.00581149"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0.04 -0.07" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.25"/>
      </geometry>
    </visual>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.05 0.1 0.03" rpy="0 0 0"/>
      <mass value="3.5879"/>
      <inertia ixx="0.0219161" ixy="0" ixz="0" iyy="0.00645821" iyz="0" izz="0.0219161"/>
    </inertial>
    <visual>
      <origin xyz="-0.05 0.1 0.03" rpy="-1.570796327 0 0"/>
      <geometry>
        <cylinder radius="0.06" length="0.25"/>
      </geometry>
    </visual>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="0 0.04 -0.1" rpy="0 0 0"/>
      <mass value="1.22595"/>
      <inertia ixx="0.00715135" ixy="0" ixz="0" iyy="0.00715135" iyz="0" izz="0.00153243"/>
    </inertial>
    <visual>
      <origin xyz="0 0.04 -0.1" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.25"/>
      </geometry>
    </visual>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.05 -0.01 0" rpy="0 0 0"/>
      <mass value="1.66656"/>
      <inertia ixx="0.00208319" ixy="0" ixz="0" iyy="0.00243039" iyz="0" izz="0.00243039"/>
    </inertial>
    <visual>
      <origin xyz="0.05 -0.01 0" rpy="0 1.570796327 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.1"/>
      </geometry>
    </visual>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="0.735522"/>
      <inertia ixx="0.000907144" ixy="0" ixz="0" iyy="0.000907144" iyz="0" izz="0.000588418"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.04" length="0.1"/>
      </geometry>
    </visual>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
</robot>
