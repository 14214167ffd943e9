<?xml version="1.0"?>
<robot name="barbell">
  <material name="steel"><color rgba="0.55 0.57 0.6 1"/></material>
  <material name="weight"><color rgba="0.15 0.15 0.17 1"/></material>
  <link name="barbell">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.0022" ixy="0" ixz="0" iyy="0.0022" iyz="0" izz="0.0001"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.008" length="0.2"/></geometry><material name="steel"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.008" length="0.2"/></geometry></collision>
    <visual><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry><material name="weight"/></visual>
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
    <visual><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry><material name="weight"/></visual>
    <collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
</robot>
