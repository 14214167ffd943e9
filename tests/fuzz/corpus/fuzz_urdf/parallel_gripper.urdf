<?xml version="1.0"?>
<robot name="parallel_gripper">
  <material name="body"><color rgba="0.3 0.3 0.33 1"/></material>
  <material name="jaw"><color rgba="0.75 0.76 0.78 1"/></material>
  <link name="base">
    <inertial><origin xyz="0 0 0"/><mass value="0.6"/><inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0008"/></inertial>
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><box size="0.04 0.12 0.05"/></geometry><material name="body"/></visual>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><box size="0.04 0.12 0.05"/></geometry></collision>
  </link>
  <joint name="left_jaw_joint" type="prismatic">
    <parent link="base"/><child link="left_jaw"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="2"/>
  </joint>
  <link name="left_jaw">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="2e-05" ixy="0" ixz="0" iyy="2e-05" iyz="0" izz="2e-06"/></inertial>
    <visual><origin xyz="0 0.045 0.03" rpy="0 0 0"/><geometry><box size="0.02 0.01 0.06"/></geometry><material name="jaw"/></visual>
    <collision><origin xyz="0 0.045 0.03" rpy="0 0 0"/><geometry><box size="0.02 0.01 0.06"/></geometry></collision>
  </link>
  <joint name="left_tip_joint" type="fixed">
    <parent link="left_jaw"/><child link="left_tip"/>
    <origin xyz="0 0.04 0.055" rpy="0 0 0"/>
  </joint>
  <link name="left_tip"/>
  <joint name="right_jaw_joint" type="prismatic">
    <parent link="base"/><child link="right_jaw"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="2"/>
    <mimic joint="left_jaw_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="right_jaw">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="2e-05" ixy="0" ixz="0" iyy="2e-05" iyz="0" izz="2e-06"/></inertial>
    <visual><origin xyz="0 -0.045 0.03" rpy="0 0 0"/><geometry><box size="0.02 0.01 0.06"/></geometry><material name="jaw"/></visual>
    <collision><origin xyz="0 -0.045 0.03" rpy="0 0 0"/><geometry><box size="0.02 0.01 0.06"/></geometry></collision>
  </link>
  <joint name="right_tip_joint" type="fixed">
    <parent link="right_jaw"/><child link="right_tip"/>
    <origin xyz="0 -0.04 0.055" rpy="0 0 0"/>
  </joint>
  <link name="right_tip"/>
</robot>
