<?xml version="1.0"?>
<package format="2">
  <name>rattle_core</name>
  <version>0.1.0</version>
  <description>
    C++ core of RATTLE: 6-DOF rigid-body model with CoM offset (paper eq. 4) and its analytic
    Jacobians, RK4, quaternion utilities, ellipsoid distances, the scenario loader/validator, the
    settings tables every component loads through, Astrobee's FAM model, fault table and flight modes,
    topic names, and timing statistics (library rattle_core: Eigen and yaml-cpp, no ROS). The ROS side
    the nodes share is package rattle_ros.
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rosunit</test_depend>
</package>
