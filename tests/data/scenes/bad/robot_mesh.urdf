<?xml version="1.0"?>
<!-- A robot whose hand collides by a mesh file that is not there. -->
<robot name="mesh_robot">
  <link name="base_link">
    <collision><geometry><box size="0.5 0.5 0.2"/></geometry></collision>
  </link>
  <joint name="hand_joint" type="fixed">
    <parent link="base_link"/>
    <child link="hand_link"/>
  </joint>
  <link name="hand_link">
    <collision><geometry><mesh filename="hand.stl"/></geometry></collision>
  </link>
</robot>
