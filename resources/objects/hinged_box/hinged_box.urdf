<?xml version="1.0"?>
<robot name="hinged_box">
  <material name="card"><color rgba="0.7 0.55 0.35 1"/></material>
  <link name="box">
    <inertial><origin xyz="0 0 0"/><mass value="0.2"/><inertia ixx="0.00016" ixy="0" ixz="0" iyy="0.00029" iyz="0" izz="0.00035"/></inertial>
    <visual><origin xyz="0 0 0.0275" rpy="0 0 0"/><geometry><box size="0.12 0.08 0.055"/></geometry><material name="card"/></visual>
    <collision><origin xyz="0 0 0.0275" rpy="0 0 0"/><geometry><box size="0.12 0.08 0.055"/></geometry></collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="box"/><child link="lid"/>
    <origin xyz="0 0.04 0.055" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2" effort="10" velocity="2"/>
  </joint>
  <link name="lid">
    <inertial><origin xyz="0 0 0"/><mass value="0.03"/><inertia ixx="1.6e-05" ixy="0" ixz="0" iyy="3.6e-05" iyz="0" izz="5.2e-05"/></inertial>
    <visual><origin xyz="0 -0.04 0.0025" rpy="0 0 0"/><geometry><box size="0.12 0.08 0.005"/></geometry><material name="card"/></visual>
    <collision><origin xyz="0 -0.04 0.0025" rpy="0 0 0"/><geometry><box size="0.12 0.08 0.005"/></geometry></collision>
  </link>
</robot>
