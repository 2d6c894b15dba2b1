<?xml version="1.0"?>
<package format="2">
  <name>rattle_ros</name>
  <version>0.1.0</version>
  <description>
    The ROS side every RATTLE node shares (library rattle_ros): the nodelet host (configuration errors,
    FSW heartbeat and faults), private parameters as YAML for rattle_core's settings tables, diagnostics
    helpers, the pooled shared-pointer publisher, and the simulator's deterministic-mode client.
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rattle_core</depend>
  <depend>roscpp</depend>
  <depend>xmlrpcpp</depend>
  <depend>nodelet</depend>
  <depend>diagnostic_msgs</depend>
  <depend>ff_msgs</depend>
  <depend>rattle_msgs</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rosunit</test_depend>
</package>
