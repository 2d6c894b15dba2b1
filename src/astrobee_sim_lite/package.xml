<?xml version="1.0"?>
<package format="2">
  <name>astrobee_sim_lite</name>
  <version>0.1.0</version>
  <description>
    Lightweight 6-DOF Astrobee simulator: RK4 at 250 Hz of the true dynamics with CoM offset, FAM
    saturation, disturbance and drag, noisy gnc/ekf and hw/imu at 62.5 Hz, /clock at a configurable
    real-time factor, scripted scenario events, and a scripted-wrench nodelet.
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2_ros</depend>
  <depend>ff_msgs</depend>
  <depend>ff_hw_msgs</depend>
  <depend>std_srvs</depend>
  <depend>std_msgs</depend>
  <depend>rattle_msgs</depend>
  <depend>rattle_core</depend>
  <depend>rattle_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>rospy</exec_depend>  <!-- the sys_monitor stand-in -->
  <exec_depend>rviz</exec_depend>  <!-- only with rviz:=true (make setup-gui installs it) -->
  <test_depend>rostest</test_depend>
  <test_depend>rattle_fsw_bridge</test_depend>  <!-- its fault-table recipe, read by the sys_monitor stand-in's test -->
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
