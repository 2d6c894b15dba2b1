<?xml version="1.0"?>
<package format="2">
  <name>rattle_planner</name>
  <version>0.1.0</version>
  <description>
    RATTLE's planners: the kinodynamic global planner (OMPL control-layer RRT with motion primitives,
    or SST; Bullet ellipsoid collision checks along whole segments; online replanning) and the core of
    the information-aware local planner (Ipopt NLP with the Fisher information of the parameters).
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rattle_core</depend>
  <depend>rattle_ros</depend>
  <depend>eigen</depend>
  <depend>ompl</depend>
  <depend>bullet</depend>
  <depend>coinor-libipopt-dev</depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>ff_msgs</depend>
  <depend>rattle_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <test_depend>astrobee_sim_lite</test_depend>
  <test_depend>rattle_estimator</test_depend>
  <test_depend>rattle_control</test_depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
