<?xml version="1.0"?>
<robot name="golf_ball">
  <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
  <link name="golf_ball">
    <inertial><origin xyz="0 0 0"/><mass value="0.0459"/><inertia ixx="8.4e-06" ixy="0" ixz="0" iyy="8.4e-06" iyz="0" izz="8.4e-06"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="golf_ball.stl"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="golf_ball.stl"/></geometry></collision>
  </link>
</robot>
