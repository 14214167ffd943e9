<?xml version="1.0"?>
<robot name="tennis_ball">
  <material name="felt"><color rgba="0.8 0.9 0.2 1"/></material>
  <link name="tennis_ball">
    <inertial><origin xyz="0 0 0"/><mass value="0.058"/><inertia ixx="4.3e-05" ixy="0" ixz="0" iyy="4.3e-05" iyz="0" izz="4.3e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0335"/></geometry><material name="felt"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0335"/></geometry></collision>
  </link>
</robot>
