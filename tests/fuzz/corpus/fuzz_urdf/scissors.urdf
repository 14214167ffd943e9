<?xml version="1.0"?>
<robot name="scissors">
  <material name="blade"><color rgba="0.75 0.77 0.8 1"/></material>
  <material name="grip"><color rgba="0.8 0.15 0.15 1"/></material>
  <link name="blade_a">
    <inertial><origin xyz="0 0 0"/><mass value="0.03"/><inertia ixx="1e-06" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/></inertial>
    <visual><origin xyz="0.03 0 0" rpy="0 0 0"/><geometry><box size="0.11 0.012 0.003"/></geometry><material name="blade"/></visual>
    <collision><origin xyz="0.03 0 0" rpy="0 0 0"/><geometry><box size="0.11 0.012 0.003"/></geometry></collision>
    <visual><origin xyz="-0.045 0.008 0" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.004"/></geometry><material name="grip"/></visual>
    <collision><origin xyz="-0.045 0.008 0" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.004"/></geometry></collision>
  </link>
  <joint name="pivot" type="revolute">
    <parent link="blade_a"/><child link="blade_b"/>
    <origin xyz="0 0 0.0035" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6" upper="0" effort="10" velocity="2"/>
  </joint>
  <link name="blade_b">
    <inertial><origin xyz="0 0 0"/><mass value="0.03"/><inertia ixx="1e-06" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="3e-05"/></inertial>
    <visual><origin xyz="0.03 0 0" rpy="0 0 0"/><geometry><box size="0.11 0.012 0.003"/></geometry><material name="blade"/></visual>
    <collision><origin xyz="0.03 0 0" rpy="0 0 0"/><geometry><box size="0.11 0.012 0.003"/></geometry></collision>
    <visual><origin xyz="-0.045 -0.008 0" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.004"/></geometry><material name="grip"/></visual>
    <collision><origin xyz="-0.045 -0.008 0" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.004"/></geometry></collision>
  </link>
</robot>
