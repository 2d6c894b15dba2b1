<?xml version="1.0"?>
<package format="2">
  <name>rattle_estimator</name>
  <version>0.1.0</version>
  <description>
    Online parameter estimator of RATTLE: an augmented-state EKF for theta = [m, Ixx, Iyy, Izz] on the
    applied wrench and gnc/ekf, with time ordering, sample guards, infeasibility reset and model-change
    detection; a nodelet publishing rattle/param_est and mob/inertia_est; and an offline bag replay (robot bags through the
    FSW bridge's inverse FAM).
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>rosbag</depend>
  <depend>ff_msgs</depend>
  <depend>rattle_msgs</depend>
  <depend>rattle_core</depend>
  <depend>rattle_ros</depend>
  <depend>rattle_fsw_bridge</depend>
  <depend>ff_hw_msgs</depend>
  <test_depend>astrobee_sim_lite</test_depend>
  <depend>geometry_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
