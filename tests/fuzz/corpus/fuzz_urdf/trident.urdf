<?xml version="1.0"?>
<robot name="trident">
  <material name="palm"><color rgba="0.25 0.27 0.3 1"/></material>
  <material name="link"><color rgba="0.78 0.79 0.8 1"/></material>
  <material name="pad"><color rgba="0.2 0.2 0.22 1"/></material>
  <link name="palm">
    <inertial><origin xyz="0 0 0"/><mass value="0.9"/><inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 0.035" rpy="0 0 0"/><geometry><cylinder radius="0.048" length="0.07"/></geometry><material name="palm"/></visual>
    <collision><origin xyz="0 0 0.035" rpy="0 0 0"/><geometry><cylinder radius="0.048" length="0.07"/></geometry></collision>
    <visual><origin xyz="0 0 0.074" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.008"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.074" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.008"/></geometry></collision>
  </link>
  <joint name="knuckle" type="revolute">
    <parent link="palm"/><child link="finger_1_base"/>
    <origin xyz="0.01905 0.033 0.0745" rpy="0 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.0471975511965976" effort="10" velocity="2"/>
  </joint>
  <link name="finger_1_base">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="5e-06" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="5e-06"/></inertial>
    <visual><origin xyz="0 0 0.00825" rpy="0 0 0"/><geometry><cylinder radius="0.014" length="0.0165"/></geometry><material name="palm"/></visual>
    <collision><origin xyz="0 0 0.00825" rpy="0 0 0"/><geometry><cylinder radius="0.014" length="0.0165"/></geometry></collision>
  </link>
  <joint name="finger_1_proximal_joint" type="revolute">
    <parent link="finger_1_base"/><child link="finger_1_proximal"/>
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="finger_1_proximal">
    <inertial><origin xyz="0 0 0"/><mass value="0.12"/><inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="1e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.011" length="0.022"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.011" length="0.022"/></geometry></collision>
    <visual><origin xyz="0 0 0.04325" rpy="0 0 0"/><geometry><box size="0.022 0.02 0.0865"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.04325" rpy="0 0 0"/><geometry><box size="0.022 0.02 0.0865"/></geometry></collision>
  </link>
  <joint name="finger_1_distal_joint" type="revolute">
    <parent link="finger_1_proximal"/><child link="finger_1_distal"/>
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="finger_1_distal">
    <inertial><origin xyz="0 0 0"/><mass value="0.08"/><inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="5e-06"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.0105" length="0.02"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.0105" length="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.02 0.018 0.06"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.02 0.018 0.06"/></geometry></collision>
    <visual><origin xyz="0.011 0 0.033" rpy="0 0 0"/><geometry><box size="0.004 0.016 0.042"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0.011 0 0.033" rpy="0 0 0"/><geometry><box size="0.004 0.016 0.042"/></geometry></collision>
    <visual><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><sphere radius="0.0115"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><sphere radius="0.0115"/></geometry></collision>
  </link>
  <joint name="finger_1_tip_joint" type="fixed">
    <parent link="finger_1_distal"/><child link="finger_1_tip"/>
    <origin xyz="0 0 0.0715" rpy="0 0 0"/>
  </joint>
  <link name="finger_1_tip"/>
  <joint name="knuckle_mimic" type="revolute">
    <parent link="palm"/><child link="finger_2_base"/>
    <origin xyz="0.01905 -0.033 0.0745" rpy="0 0 3.141592653589793"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="1.0471975511965976" effort="10" velocity="2"/>
    <mimic joint="knuckle" multiplier="1" offset="0"/>
  </joint>
  <link name="finger_2_base">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="5e-06" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="5e-06"/></inertial>
    <visual><origin xyz="0 0 0.00825" rpy="0 0 0"/><geometry><cylinder radius="0.014" length="0.0165"/></geometry><material name="palm"/></visual>
    <collision><origin xyz="0 0 0.00825" rpy="0 0 0"/><geometry><cylinder radius="0.014" length="0.0165"/></geometry></collision>
  </link>
  <joint name="finger_2_proximal_joint" type="revolute">
    <parent link="finger_2_base"/><child link="finger_2_proximal"/>
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="finger_2_proximal">
    <inertial><origin xyz="0 0 0"/><mass value="0.12"/><inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="1e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.011" length="0.022"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.011" length="0.022"/></geometry></collision>
    <visual><origin xyz="0 0 0.04325" rpy="0 0 0"/><geometry><box size="0.022 0.02 0.0865"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.04325" rpy="0 0 0"/><geometry><box size="0.022 0.02 0.0865"/></geometry></collision>
  </link>
  <joint name="finger_2_distal_joint" type="revolute">
    <parent link="finger_2_proximal"/><child link="finger_2_distal"/>
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="finger_2_distal">
    <inertial><origin xyz="0 0 0"/><mass value="0.08"/><inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="5e-06"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.0105" length="0.02"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.0105" length="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.02 0.018 0.06"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.02 0.018 0.06"/></geometry></collision>
    <visual><origin xyz="0.011 0 0.033" rpy="0 0 0"/><geometry><box size="0.004 0.016 0.042"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0.011 0 0.033" rpy="0 0 0"/><geometry><box size="0.004 0.016 0.042"/></geometry></collision>
    <visual><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><sphere radius="0.0115"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><sphere radius="0.0115"/></geometry></collision>
  </link>
  <joint name="finger_2_tip_joint" type="fixed">
    <parent link="finger_2_distal"/><child link="finger_2_tip"/>
    <origin xyz="0 0 0.0715" rpy="0 0 0"/>
  </joint>
  <link name="finger_2_tip"/>
  <joint name="thumb_base_joint" type="fixed">
    <parent link="palm"/><child link="thumb_base"/>
    <origin xyz="-0.03811 0 0.0745" rpy="0 0 0"/>
  </joint>
  <link name="thumb_base">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="5e-06" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="5e-06"/></inertial>
    <visual><origin xyz="0 0 0.00825" rpy="0 0 0"/><geometry><cylinder radius="0.014" length="0.0165"/></geometry><material name="palm"/></visual>
    <collision><origin xyz="0 0 0.00825" rpy="0 0 0"/><geometry><cylinder radius="0.014" length="0.0165"/></geometry></collision>
  </link>
  <joint name="thumb_proximal_joint" type="revolute">
    <parent link="thumb_base"/><child link="thumb_proximal"/>
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="thumb_proximal">
    <inertial><origin xyz="0 0 0"/><mass value="0.12"/><inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="1e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.011" length="0.022"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.011" length="0.022"/></geometry></collision>
    <visual><origin xyz="0 0 0.04325" rpy="0 0 0"/><geometry><box size="0.022 0.02 0.0865"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.04325" rpy="0 0 0"/><geometry><box size="0.022 0.02 0.0865"/></geometry></collision>
  </link>
  <joint name="thumb_distal_joint" type="revolute">
    <parent link="thumb_proximal"/><child link="thumb_distal"/>
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="thumb_distal">
    <inertial><origin xyz="0 0 0"/><mass value="0.08"/><inertia ixx="3e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="5e-06"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.0105" length="0.02"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.0105" length="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.02 0.018 0.06"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.02 0.018 0.06"/></geometry></collision>
    <visual><origin xyz="0.011 0 0.033" rpy="0 0 0"/><geometry><box size="0.004 0.016 0.042"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0.011 0 0.033" rpy="0 0 0"/><geometry><box size="0.004 0.016 0.042"/></geometry></collision>
    <visual><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><sphere radius="0.0115"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><sphere radius="0.0115"/></geometry></collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_distal"/><child link="thumb_tip"/>
    <origin xyz="0 0 0.0715" rpy="0 0 0"/>
  </joint>
  <link name="thumb_tip"/>
</robot>
