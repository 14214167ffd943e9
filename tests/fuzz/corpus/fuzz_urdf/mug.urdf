<?xml version="1.0"?>
<robot name="mug">
  <material name="glaze"><color rgba="0.85 0.82 0.74 1"/></material>
  <link name="mug">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="mug.stl"/></geometry><material name="glaze"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="mug.stl"/></geometry></collision>
  </link>
</robot>
