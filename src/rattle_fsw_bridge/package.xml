<?xml version="1.0"?>
<package format="2">
  <name>rattle_fsw_bridge</name>
  <version>0.1.0</version>
  <description>
    The port kit between RATTLE and Astrobee's flight software: the inverse FAM (the wrench the nozzles
    applied, from hw/pmc/command, the flight mode and mob/inertia), the hand-over between FSW's own
    controller and RATTLE's (flight mode, PMC spin-up, gnc/ctl/enable, a command watchdog), and the
    inertia relay (RATTLE's estimate to mob/set_inertia on request).
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_srvs</depend>
  <depend>topic_tools</depend>
  <depend>ff_msgs</depend>
  <depend>ff_hw_msgs</depend>
  <depend>rattle_msgs</depend>
  <depend>rattle_core</depend>
  <depend>rattle_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>eigen</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
