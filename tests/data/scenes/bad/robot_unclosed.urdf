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
    <parent link="torso_link"/>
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
    <inertial><origin xyz="0 0 0.05"/><mass value="0.5"/><inertia