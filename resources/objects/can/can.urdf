<?xml version="1.0"?>
<robot name="can">
  <material name="tin"><color rgba="0.75 0.2 0.15 1"/></material>
  <link name="can">
    <inertial><origin xyz="0 0 0"/><mass value="0.35"/><inertia ixx="0.00039" ixy="0" ixz="0" iyy="0.00039" iyz="0" izz="0.00019"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.033" length="0.101"/></geometry><material name="tin"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.033" length="0.101"/></geometry></collision>
  </link>
</robot>
