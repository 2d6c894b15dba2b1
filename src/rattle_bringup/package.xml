<?xml version="1.0"?>
<package format="2">
  <name>rattle_bringup</name>
  <version>0.1.0</version>
  <description>
    Runs the whole RATTLE stack: launch files (ISS scenarios, replay), the ISS scenarios, the rviz
    view, the rattle_record recorder, the `rattle` command and its Python package rattle_tools (run,
    campaign, plot, replay, sim, bench), and the whole-stack and command tests.
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <build_depend>rosbag</build_depend>
  <build_depend>topic_tools</build_depend>
  <depend>diagnostic_msgs</depend>
  <build_depend>rattle_core</build_depend>
  <build_depend>rattle_estimator</build_depend>
  <build_depend>rattle_control</build_depend>
  <build_depend>rattle_planner</build_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>topic_tools</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rospkg</exec_depend>
  <exec_depend>rosgraph</exec_depend>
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
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-dask</exec_depend>         <!-- rattle campaign runs its runs on dask.distributed -->
  <exec_depend>python3-distributed</exec_depend>
  <test_depend>python3-psutil</test_depend>
  <exec_depend>rviz</exec_depend>  <!-- only with rviz:=true (make setup-gui installs it) -->
  <test_depend>rostest</test_depend>
  <test_depend>std_srvs</test_depend>
  <test_depend>rosunit</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
