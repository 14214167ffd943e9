<?xml version="1.0"?>
<robot name="box">
  <material name="carton"><color rgba="0.3 0.55 0.75 1"/></material>
  <link name="box">
    <inertial><origin xyz="0 0 0"/><mass value="0.15"/><inertia ixx="0.00021" ixy="0" ixz="0" iyy="0.00018" iyz="0" izz="8.6e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.045 0.07 0.11"/></geometry><material name="carton"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.045 0.07 0.11"/></geometry></collision>
  </link>
</robot>
