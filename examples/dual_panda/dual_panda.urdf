<?xml version="1.0"?>
<!-- Written by scripts/make_example_urdfs.py: a two-armed tree (15 joints), a torso
     joint shared by two example Panda arms (see panda.urdf); not a real robot. -->
<robot name="dual_panda">
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.7125" ixy="0" ixz="0" iyy="0.7125" iyz="0" izz="0.225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.15" length="0.6"/>
      </geometry>
    </visual>
  </link>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.0888" ixy="0" ixz="0" iyy="0.0888" iyz="0" izz="0.0576"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.12" length="0.3"/>
      </geometry>
    </visual>
  </link>
  <joint name="torso_joint" type="revolute">
    <parent link="pedestal"/>
    <child link="torso"/>
    <origin xyz="0 0 0.6" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="1.5"/>
  </joint>
  <link name="left_link0">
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
  <joint name="left_mount" type="fixed">
    <parent link="torso"/>
    <child link="left_link0"/>
    <origin xyz="0 0.25 0.3" rpy="-0.7853981634 0 0"/>
  </joint>
  <link name="left_link1">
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
  <joint name="left_joint1" type="revolute">
    <parent link="left_link0"/>
    <child link="left_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="left_link2">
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
  <joint name="left_joint2" type="revolute">
    <parent link="left_link1"/>
    <child link="left_link2"/>
    <origin xyz="0 0 0" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="left_link3">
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
  <joint name="left_joint3" type="revolute">
    <parent link="left_link2"/>
    <child link="left_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="left_link4">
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
  <joint name="left_joint4" type="revolute">
    <parent link="left_link3"/>
    <child link="left_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="left_link5">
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
  <joint name="left_joint5" type="revolute">
    <parent link="left_link4"/>
    <child link="left_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="left_link6">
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
  <joint name="left_joint6" type="revolute">
    <parent link="left_link5"/>
    <child link="left_link6"/>
    <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="left_link7">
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
  <joint name="left_joint7" type="revolute">
    <parent link="left_link6"/>
    <child link="left_link7"/>
    <origin xyz="0.088 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="left_hand"/>
  <joint name="left_hand_joint" type="fixed">
    <parent link="left_link7"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="right_link0">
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
  <joint name="right_mount" type="fixed">
    <parent link="torso"/>
    <child link="right_link0"/>
    <origin xyz="0 -0.25 0.3" rpy="0.7853981634 0 0"/>
  </joint>
  <link name="right_link1">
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
  <joint name="right_joint1" type="revolute">
    <parent link="right_link0"/>
    <child link="right_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="right_link2">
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
  <joint name="right_joint2" type="revolute">
    <parent link="right_link1"/>
    <child link="right_link2"/>
    <origin xyz="0 0 0" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="right_link3">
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
  <joint name="right_joint3" type="revolute">
    <parent link="right_link2"/>
    <child link="right_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="right_link4">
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
  <joint name="right_joint4" type="revolute">
    <parent link="right_link3"/>
    <child link="right_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="right_link5">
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
  <joint name="right_joint5" type="revolute">
    <parent link="right_link4"/>
    <child link="right_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="right_link6">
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
  <joint name="right_joint6" type="revolute">
    <parent link="right_link5"/>
    <child link="right_link6"/>
    <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="right_link7">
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
  <joint name="right_joint7" type="revolute">
    <parent link="right_link6"/>
    <child link="right_link7"/>
    <origin xyz="0.088 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="right_hand"/>
  <joint name="right_hand_joint" type="fixed">
    <parent link="right_link7"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
</robot>
