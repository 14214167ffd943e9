<?xml version="1.0"?>
<robot name="dexter">
  <material name="palm"><color rgba="0.32 0.34 0.38 1"/></material>
  <material name="link"><color rgba="0.82 0.8 0.76 1"/></material>
  <material name="pad"><color rgba="0.25 0.25 0.27 1"/></material>
  <link name="palm">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0003"/></inertial>
    <visual><origin xyz="0 0 0.0475" rpy="0 0 0"/><geometry><box size="0.085 0.03 0.095"/></geometry><material name="palm"/></visual>
    <collision><origin xyz="0 0 0.0475" rpy="0 0 0"/><geometry><box size="0.085 0.03 0.095"/></geometry></collision>
  </link>
  <joint name="index_abduction" type="revolute">
    <parent link="palm"/><child link="index_base"/>
    <origin xyz="0.03 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="0.3" effort="10" velocity="2"/>
  </joint>
  <link name="index_base">
    <inertial><origin xyz="0 0 0"/><mass value="0.01"/><inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.009"/></geometry><material name="palm"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.009"/></geometry></collision>
  </link>
  <joint name="index_proximal_joint" type="revolute">
    <parent link="index_base"/><child link="index_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="index_proximal">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.045"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.0225" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.045"/></geometry></collision>
  </link>
  <joint name="index_middle_joint" type="revolute">
    <parent link="index_proximal"/><child link="index_middle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="index_middle">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.0125" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.025"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.0125" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.025"/></geometry></collision>
  </link>
  <joint name="index_distal_joint" type="revolute">
    <parent link="index_middle"/><child link="index_distal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
    <mimic joint="index_middle_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="index_distal">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.02"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><sphere radius="0.0085"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><sphere radius="0.0085"/></geometry></collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_distal"/><child link="index_tip"/>
    <origin xyz="0 0 0.0285" rpy="0 0 0"/>
  </joint>
  <link name="index_tip"/>
  <joint name="middle_abduction" type="revolute">
    <parent link="palm"/><child link="middle_base"/>
    <origin xyz="0.01 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="0.3" effort="10" velocity="2"/>
  </joint>
  <link name="middle_base">
    <inertial><origin xyz="0 0 0"/><mass value="0.01"/><inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.009"/></geometry><material name="palm"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.009"/></geometry></collision>
  </link>
  <joint name="middle_proximal_joint" type="revolute">
    <parent link="middle_base"/><child link="middle_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="middle_proximal">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.05"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.05"/></geometry></collision>
  </link>
  <joint name="middle_middle_joint" type="revolute">
    <parent link="middle_proximal"/><child link="middle_middle"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="middle_middle">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.014" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.028"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.014" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.028"/></geometry></collision>
  </link>
  <joint name="middle_distal_joint" type="revolute">
    <parent link="middle_middle"/><child link="middle_distal"/>
    <origin xyz="0 0 0.028" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
    <mimic joint="middle_middle_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="middle_distal">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.0105" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.021"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.0105" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.021"/></geometry></collision>
    <visual><origin xyz="0 0 0.021" rpy="0 0 0"/><geometry><sphere radius="0.0085"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0 0 0.021" rpy="0 0 0"/><geometry><sphere radius="0.0085"/></geometry></collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_distal"/><child link="middle_tip"/>
    <origin xyz="0 0 0.0295" rpy="0 0 0"/>
  </joint>
  <link name="middle_tip"/>
  <joint name="ring_base_joint" type="fixed">
    <parent link="palm"/><child link="ring_base"/>
    <origin xyz="-0.01 0 0.095" rpy="0 0 0"/>
  </joint>
  <link name="ring_base">
    <inertial><origin xyz="0 0 0"/><mass value="0.01"/><inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.009"/></geometry><material name="palm"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.009"/></geometry></collision>
  </link>
  <joint name="ring_proximal_joint" type="revolute">
    <parent link="ring_base"/><child link="ring_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="ring_proximal">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.023" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.046"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.023" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.046"/></geometry></collision>
  </link>
  <joint name="ring_middle_joint" type="revolute">
    <parent link="ring_proximal"/><child link="ring_middle"/>
    <origin xyz="0 0 0.046" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
    <mimic joint="ring_proximal_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="ring_middle">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.013" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.026"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.013" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.026"/></geometry></collision>
  </link>
  <joint name="ring_distal_joint" type="revolute">
    <parent link="ring_middle"/><child link="ring_distal"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
    <mimic joint="ring_proximal_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="ring_distal">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.02"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.02"/></geometry></collision>
    <visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><sphere radius="0.0085"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><sphere radius="0.0085"/></geometry></collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_distal"/><child link="ring_tip"/>
    <origin xyz="0 0 0.0285" rpy="0 0 0"/>
  </joint>
  <link name="ring_tip"/>
  <joint name="little_base_joint" type="fixed">
    <parent link="palm"/><child link="little_base"/>
    <origin xyz="-0.03 0 0.095" rpy="0 0 0"/>
  </joint>
  <link name="little_base">
    <inertial><origin xyz="0 0 0"/><mass value="0.01"/><inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.009"/></geometry><material name="palm"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.009"/></geometry></collision>
  </link>
  <joint name="little_proximal_joint" type="revolute">
    <parent link="little_base"/><child link="little_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="little_proximal">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.019" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.038"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.019" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.038"/></geometry></collision>
  </link>
  <joint name="little_middle_joint" type="revolute">
    <parent link="little_proximal"/><child link="little_middle"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
    <mimic joint="little_proximal_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="little_middle">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.0105" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.021"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.0105" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.021"/></geometry></collision>
  </link>
  <joint name="little_distal_joint" type="revolute">
    <parent link="little_middle"/><child link="little_distal"/>
    <origin xyz="0 0 0.021" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="10" velocity="2"/>
    <mimic joint="little_proximal_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="little_distal">
    <inertial><origin xyz="0 0 0"/><mass value="0.015"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="5e-07"/></inertial>
    <visual><origin xyz="0 0 0.009" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.018"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.009" rpy="0 0 0"/><geometry><cylinder radius="0.0085" length="0.018"/></geometry></collision>
    <visual><origin xyz="0 0 0.018" rpy="0 0 0"/><geometry><sphere radius="0.0085"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0 0 0.018" rpy="0 0 0"/><geometry><sphere radius="0.0085"/></geometry></collision>
  </link>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_distal"/><child link="little_tip"/>
    <origin xyz="0 0 0.0265" rpy="0 0 0"/>
  </joint>
  <link name="little_tip"/>
  <joint name="thumb_rotation" type="revolute">
    <parent link="palm"/><child link="thumb_base"/>
    <origin xyz="0.04 -0.02 0.03" rpy="0 0.7 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.6" effort="10" velocity="2"/>
  </joint>
  <link name="thumb_base">
    <inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.011"/></geometry><material name="palm"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.011"/></geometry></collision>
  </link>
  <joint name="thumb_proximal_joint" type="revolute">
    <parent link="thumb_base"/><child link="thumb_proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.2" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="thumb_proximal">
    <inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="8e-07"/></inertial>
    <visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.04"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.04"/></geometry></collision>
  </link>
  <joint name="thumb_middle_joint" type="revolute">
    <parent link="thumb_proximal"/><child link="thumb_middle"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.2" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="thumb_middle">
    <inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="8e-07"/></inertial>
    <visual><origin xyz="0 0 0.016" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.032"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.016" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.032"/></geometry></collision>
  </link>
  <joint name="thumb_distal_joint" type="revolute">
    <parent link="thumb_middle"/><child link="thumb_distal"/>
    <origin xyz="0 0 0.032" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.2" upper="1.5707963267948966" effort="10" velocity="2"/>
  </joint>
  <link name="thumb_distal">
    <inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="3e-06" ixy="0" ixz="0" iyy="3e-06" iyz="0" izz="8e-07"/></inertial>
    <visual><origin xyz="0 0 0.0125" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.025"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.0125" rpy="0 0 0"/><geometry><cylinder radius="0.0095" length="0.025"/></geometry></collision>
    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><sphere radius="0.0095"/></geometry><material name="pad"/></visual>
    <collision><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><sphere radius="0.0095"/></geometry></collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_distal"/><child link="thumb_tip"/>
    <origin xyz="0 0 0.0345" rpy="0 0 0"/>
  </joint>
  <link name="thumb_tip"/>
</robot>
