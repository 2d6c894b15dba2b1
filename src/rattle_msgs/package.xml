<?xml version="1.0"?>
<package format="2">
  <name>rattle_msgs</name>
  <version>0.1.0</version>
  <description>RATTLE's own messages: parameter estimate, obstacles, plans, information weights, tube, status.</description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
