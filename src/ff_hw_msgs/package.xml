<?xml version="1.0"?>
<package format="2">
  <name>ff_hw_msgs</name>
  <version>0.1.0</version>
  <description>
    Wire-compatible subset of NASA Astrobee's ff_hw_msgs: the propulsion (PMC) messages on
    hw/pmc/command, hw/pmc/state and hw/pmc/telemetry, with FSW's fields and ROS 1 MD5 sums.
    Inside a real FSW workspace, drop this package and use Astrobee's own.
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
