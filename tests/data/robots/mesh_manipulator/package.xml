<?xml version="1.0"?>
<package format="3">
  <name>mesh_manipulator</name>
  <version>0.1.0</version>
  <description>selfsim's test robot with collision meshes and an SRDF</description>
  <maintainer email="selfsim@example.com">selfsim</maintainer>
  <license>MIT</license>
</package>
