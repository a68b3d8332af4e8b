<?xml version="1.0"?>
<package format="3">
  <name>my_trees</name>
  <version>0.0.1</version>
  <description>Trees included through ros_pkg in selfsim's tests</description>
  <maintainer email="tests@example.com">tests</maintainer>
  <license>MIT</license>
</package>
