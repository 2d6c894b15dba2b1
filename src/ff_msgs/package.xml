<?xml version="1.0"?>
<package format="2">
  <name>ff_msgs</name>
  <version>0.1.0</version>
  <description>
    Wire-compatible subset of NASA Astrobee's ff_msgs (FamCommand, EkfState, ControlState, FlightMode,
    Fault, FaultData, Heartbeat, SetInertia): same
    fields and ROS 1 MD5 sums, so bags and nodes interoperate with the Astrobee flight software.
    Inside a real FSW workspace, drop this package and use Astrobee's own.
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosmsg</test_depend>
  <test_depend>ff_hw_msgs</test_depend>
</package>
