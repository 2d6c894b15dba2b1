<?xml version="1.0"?>
<package format="2">
  <name>rattle_control</name>
  <version>0.1.0</version>
  <description>
    RATTLE's robust tube MPC (work in progress): translational double integrator with the current mass
    estimate, ancillary LQR gain, disturbance bound (paper eq. 8) and Rakovic's mRPI approximation.
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rattle_core</depend>
  <depend>rattle_ros</depend>
  <depend>eigen</depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>ff_msgs</depend>
  <depend>rattle_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <test_depend>astrobee_sim_lite</test_depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
