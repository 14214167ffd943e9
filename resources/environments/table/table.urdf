<?xml version="1.0"?>
<robot name="table">
  <material name="wood"><color rgba="0.66 0.55 0.42 1"/></material>
  <link name="table">
    <visual><origin xyz="0 0 -0.015" rpy="0 0 0"/><geometry><box size="0.8 0.6 0.03"/></geometry><material name="wood"/></visual>
    <collision><origin xyz="0 0 -0.015" rpy="0 0 0"/><geometry><box size="0.8 0.6 0.03"/></geometry></collision>
    <visual><origin xyz="-0.36 -0.26 -0.38" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.7"/></geometry><material name="wood"/></visual>
    <collision><origin xyz="-0.36 -0.26 -0.38" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.7"/></geometry></collision>
    <visual><origin xyz="-0.36 0.26 -0.38" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.7"/></geometry><material name="wood"/></visual>
    <collision><origin xyz="-0.36 0.26 -0.38" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.7"/></geometry></collision>
    <visual><origin xyz="0.36 -0.26 -0.38" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.7"/></geometry><material name="wood"/></visual>
    <collision><origin xyz="0.36 -0.26 -0.38" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.7"/></geometry></collision>
    <visual><origin xyz="0.36 0.26 -0.38" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.7"/></geometry><material name="wood"/></visual>
    <collision><origin xyz="0.36 0.26 -0.38" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.7"/></geometry></collision>
  </link>
</robot>
