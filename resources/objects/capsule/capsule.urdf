<?xml version="1.0"?>
<robot name="capsule">
  <material name="shell"><color rgba="0.85 0.35 0.2 1"/></material>
  <link name="capsule">
    <inertial><origin xyz="0 0 0"/><mass value="0.12"/><inertia ixx="0.00012" ixy="0" ixz="0" iyy="0.00012" iyz="0" izz="2.4e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.02" length="0.1"/></geometry><material name="shell"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.02" length="0.1"/></geometry></collision>
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><sphere radius="0.02"/></geometry><material name="shell"/></visual>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><sphere radius="0.02"/></geometry><material name="shell"/></visual>
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
</robot>
