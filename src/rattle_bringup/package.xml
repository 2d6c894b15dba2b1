<?xml version="1.0"?>
<package format="2">
  <name>rattle_bringup</name>
  <version>0.1.0</version>
  <description>
    Runs the RATTLE stack: launch files (the ISS simulation, the robot under FSW, replay), the ISS
    scenarios and robot configs, the rviz view, and the rattle_record recorder (a process or a
    nodelet). The `rattle` command, analysis and whole-stack tests are in rattle_tools.
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <build_depend>rosbag</build_depend>
  <build_depend>topic_tools</build_depend>
  <depend>diagnostic_msgs</depend>
  <build_depend>rattle_core</build_depend>
  <depend>rattle_ros</depend>
  <build_depend>rattle_estimator</build_depend>
  <build_depend>rattle_control</build_depend>
  <build_depend>rattle_planner</build_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>topic_tools</exec_depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <!-- the recorder records the navigation update's messages by type (bag_recorder.cc) -->
  <depend>ff_msgs</depend>
  <depend>ff_hw_msgs</depend>
  <depend>rattle_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>rattle_core</exec_depend>
  <exec_depend>astrobee_sim_lite</exec_depend>
  <exec_depend>rattle_estimator</exec_depend>
  <exec_depend>rattle_fsw_bridge</exec_depend>
  <exec_depend>rattle_control</exec_depend>
  <exec_depend>rattle_planner</exec_depend>
  <exec_depend>rviz</exec_depend>  <!-- only with rviz:=true (make setup-gui installs it) -->
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
