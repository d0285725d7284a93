<?xml version="1.0"?>
<!-- Planar 3R arm of Hermus et al. 2021, Appendix B: three equal thin rods of length 1/3 m and
     mass 1/3 kg (inertia m l^2/12 about the centre), joints about z, moving in the x-y plane.
     The model is loaded with gravity switched off (the plane is horizontal). -->
<robot name="planar3r">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.16666666666666666 0 0" rpy="0 0 0"/>
      <mass value="0.33333333333333331"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.0030864197530864196" iyz="0" izz="0.0030864197530864196"/>
    </inertial>
  </link>
  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.16666666666666666 0 0" rpy="0 0 0"/>
      <mass value="0.33333333333333331"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.0030864197530864196" iyz="0" izz="0.0030864197530864196"/>
    </inertial>
  </link>
  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.33333333333333331 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.16666666666666666 0 0" rpy="0 0 0"/>
      <mass value="0.33333333333333331"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.0030864197530864196" iyz="0" izz="0.0030864197530864196"/>
    </inertial>
  </link>
  <joint name="joint3" type="continuous">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.33333333333333331 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="tip"/>
  <joint name="tip_joint" type="fixed">
    <parent link="link3"/>
    <child link="tip"/>
    <origin xyz="0.33333333333333331 0 0" rpy="0 0 0"/>
  </joint>
</robot>
