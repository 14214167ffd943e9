<?xml version="1.0"?>
<robot name="sevenarm">
  <material name="base"><color rgba="0.9 0.6 0.15 1"/></material>
  <material name="link"><color rgba="0.92 0.92 0.9 1"/></material>
  <link name="base">
    <inertial><origin xyz="0 0 0"/><mass value="5"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.08" length="0.1"/></geometry><material name="base"/></visual>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></collision>
  </link>
  <joint name="shoulder_yaw" type="revolute">
    <parent link="base"/><child link="shoulder_yaw_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/>
  </joint>
  <link name="shoulder_yaw_link">
    <inertial><origin xyz="0 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.004"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <visual><origin xyz="0 0 0.1085" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.217"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.1085" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.217"/></geometry></collision>
  </link>
  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder_yaw_link"/><child link="shoulder_pitch_link"/>
    <origin xyz="0 0 0.217" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="1.7" effort="10" velocity="2"/>
  </joint>
  <link name="shoulder_pitch_link">
    <inertial><origin xyz="0 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.004"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="upper_arm_roll" type="revolute">
    <parent link="shoulder_pitch_link"/><child link="upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/>
  </joint>
  <link name="upper_arm_roll_link">
    <inertial><origin xyz="0 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.004"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <visual><origin xyz="0 0 0.225" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.45"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.225" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.45"/></geometry></collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm_roll_link"/><child link="elbow_link"/>
    <origin xyz="0 0 0.45" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="2"/>
  </joint>
  <link name="elbow_link">
    <inertial><origin xyz="0 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.004"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="forearm_roll" type="revolute">
    <parent link="elbow_link"/><child link="forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/>
  </joint>
  <link name="forearm_roll_link">
    <inertial><origin xyz="0 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.004"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <visual><origin xyz="0 0 0.24" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.48"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.24" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.48"/></geometry></collision>
  </link>
  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm_roll_link"/><child link="wrist_pitch_link"/>
    <origin xyz="0 0 0.48" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="2"/>
  </joint>
  <link name="wrist_pitch_link">
    <inertial><origin xyz="0 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.004"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="flange_roll" type="revolute">
    <parent link="wrist_pitch_link"/><child link="flange_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/>
  </joint>
  <link name="flange_roll_link">
    <inertial><origin xyz="0 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.004"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
    <visual><origin xyz="0 0 0.035" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.07"/></geometry><material name="link"/></visual>
    <collision><origin xyz="0 0 0.035" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.07"/></geometry></collision>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="flange_roll_link"/><child link="flange"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
  </joint>
  <link name="flange"/>
</robot>
