<?xml version="1.0"?>
<robot name="pen">
  <material name="barrel"><color rgba="0.12 0.3 0.75 1"/></material>
  <material name="cap"><color rgba="0.9 0.9 0.92 1"/></material>
  <link name="pen">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2.459375e-05" ixy="0" ixz="0" iyy="2.459375e-05" iyz="0" izz="1.875e-07"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.005" length="0.14"/></geometry><material name="barrel"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.005" length="0.14"/></geometry></collision>
    <visual><origin xyz="0 0 0.055" rpy="0 0 0"/><geometry><cylinder radius="0.00525" length="0.03"/></geometry><material name="cap"/></visual>
    <collision><origin xyz="0 0 0.055" rpy="0 0 0"/><geometry><cylinder radius="0.00525" length="0.03"/></geometry></collision>
  </link>
</robot>
