<?xml version="1.0"?>
<!-- A robot with a floating joint: the base's pose is the agent's, not a joint. -->
<robot name="floating_robot">
  <link name="world"/>
  <joint name="world_joint" type="floating">
    <parent link="world"/>
    <child link="base_link"/>
  </joint>
  <link name="base_link">
    <collision><geometry><box size="0.5 0.5 0.2"/></geometry></collision>
  </link>
</robot>
