<?xml version="1.0"?>
<!-- A mobile manipulator about 1.5 m tall: a round base (its planar pose is the agent's base,
     not a joint), a torso 0.40 m wide and 0.25 m deep, a head on a pan/tilt neck with the eyes,
     and two 4-joint arms ending in hands. Collision geometry is boxes, cylinders and spheres. -->
<robot name="mobile_manipulator">
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.28" length="0.25"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.28" length="0.25"/></geometry>
    </collision>
    <inertial><origin xyz="0 0 0.125"/><mass value="30"/><inertia ixx="0.7" ixy="0" ixz="0" iyy="0.7" iyz="0" izz="1.2"/></inertial>
  </link>
  <joint name="torso_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_link"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
  </joint>
  <link name="torso_link">
    <visual>
      <origin xyz="0 0 0.475" rpy="0 0 0"/>
      <geometry><box size="0.25 0.40 0.95"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.475" rpy="0 0 0"/>
      <geometry><box size="0.25 0.40 0.95"/></geometry>
    </collision>
    <inertial><origin xyz="0 0 0.475"/><mass value="15"/><inertia ixx="1.3" ixy="0" ixz="0" iyy="1.2" iyz="0" izz="0.3"/></inertial>
  </link>
  <joint name="head_pan" type="revolute">
    <parent link="head_link"/>
    <child link="neck_link"/>
    <origin xyz="0 0 0.95" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="1.5"/>
  </joint>
  <link name="neck_link">
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.10"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.10"/></geometry>
    </collision>
    <inertial><origin xyz="0 0 0.05"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <!-- Positive tilt looks down. -->
  <joint name="head_tilt" type="revolute">
    <parent link="neck_link"/>
    <child link="head_link"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.9" effort="10" velocity="1.5"/>
  </joint>
  <link name="head_link">
    <visual>
      <origin xyz="0 0 0.10" rpy="0 0 0"/>
      <geometry><sphere radius="0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.10" rpy="0 0 0"/>
      <geometry><sphere radius="0.12"/></geometry>
    </collision>
    <inertial><origin xyz="0 0 0.10"/><mass value="2"/><inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/></inertial>
  </link>

  <!-- left arm: zero is hanging straight down; positive pitch and elbow raise it forward,
       positive roll lifts it outward, positive yaw turns the forearm outward. -->
  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="torso_link"/>
    <child link="left_shoulder_link"/>
    <origin xyz="0 0.26 0.85" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2" upper="2.6" effort="40" velocity="1.5"/>
  </joint>
  <link name="left_shoulder_link">
    <inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="left_shoulder_roll" type="revolute">
    <parent link="left_shoulder_link"/>
    <child link="left_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.05" upper="1.6" effort="40" velocity="1.5"/>
  </joint>
  <link name="left_shoulder_roll_link">
    <inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="left_shoulder_yaw" type="revolute">
    <parent link="left_shoulder_roll_link"/>
    <child link="left_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="1.6" effort="30" velocity="2.0"/>
  </joint>
  <link name="left_upper_arm_link">
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.30"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.30"/></geometry>
    </collision>
    <inertial><origin xyz="0 0 -0.15"/><mass value="1.5"/><inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="left_elbow" type="revolute">
    <parent link="left_upper_arm_link"/>
    <child link="left_forearm_link"/>
    <origin xyz="0 0 -0.30" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.4" effort="30" velocity="2.0"/>
  </joint>
  <link name="left_forearm_link">
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </collision>
    <inertial><origin xyz="0 0 -0.14"/><mass value="1.0"/><inertia ixx="0.007" ixy="0" ixz="0" iyy="0.007" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="left_wrist" type="fixed">
    <parent link="left_forearm_link"/>
    <child link="left_hand_link"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
  </joint>
  <link name="left_hand_link">
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.03 0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.03 0.08"/></geometry>
    </collision>
    <inertial><origin xyz="0 0 -0.04"/><mass value="0.4"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0003"/></inertial>
  </link>

  <!-- right arm: zero is hanging straight down; positive pitch and elbow raise it forward,
       positive roll lifts it outward, positive yaw turns the forearm outward. -->
  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="torso_link"/>
    <child link="right_shoulder_link"/>
    <origin xyz="0 -0.26 0.85" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2" upper="2.6" effort="40" velocity="1.5"/>
  </joint>
  <link name="right_shoulder_link">
    <inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="right_shoulder_roll" type="revolute">
    <parent link="right_shoulder_link"/>
    <child link="right_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.05" upper="1.6" effort="40" velocity="1.5"/>
  </joint>
  <link name="right_shoulder_roll_link">
    <inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="right_shoulder_yaw" type="revolute">
    <parent link="right_shoulder_roll_link"/>
    <child link="right_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.6" upper="1.6" effort="30" velocity="2.0"/>
  </joint>
  <link name="right_upper_arm_link">
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.30"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.30"/></geometry>
    </collision>
    <inertial><origin xyz="0 0 -0.15"/><mass value="1.5"/><inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="right_elbow" type="revolute">
    <parent link="right_upper_arm_link"/>
    <child link="right_forearm_link"/>
    <origin xyz="0 0 -0.30" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.4" effort="30" velocity="2.0"/>
  </joint>
  <link name="right_forearm_link">
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </collision>
    <inertial><origin xyz="0 0 -0.14"/><mass value="1.0"/><inertia ixx="0.007" ixy="0" ixz="0" iyy="0.007" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="right_wrist" type="fixed">
    <parent link="right_forearm_link"/>
    <child link="right_hand_link"/>
    <origin xyz="0 0 -0.28" rpy="0 0 0"/>
  </joint>
  <link name="right_hand_link">
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.03 0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.03 0.08"/></geometry>
    </collision>
    <inertial><origin xyz="0 0 -0.04"/><mass value="0.4"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0003"/></inertial>
  </link>
</robot>
