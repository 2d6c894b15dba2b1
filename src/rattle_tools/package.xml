<?xml version="1.0"?>
<package format="2">
  <name>rattle_tools</name>
  <version>0.1.0</version>
  <description>
    The ground side of RATTLE, not needed on the robot: the `rattle` command and its Python package
    rattle_tools (run, replay, plot, campaign on Dask, faults, missions, bench, validate), the figures,
    the fault agent and the rviz marker node, and the whole-stack tests that drive them.
  </description>
  <maintainer email="rattle@example.org">RATTLE developers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>python3-setuptools</build_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>roslib</exec_depend>
  <exec_depend>genpy</exec_depend>
  <exec_depend>catkin</exec_depend>  <!-- catkin.find_in_workspaces (workspace.py) -->
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rospkg</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>ff_msgs</exec_depend>
  <exec_depend>ff_hw_msgs</exec_depend>
  <exec_depend>rattle_msgs</exec_depend>
  <!-- the stack it runs: launch files and scenarios (rattle_bringup), topics.h and the scenario validator
       (rattle_core), the estimator's replay, the simulator -->
  <exec_depend>rattle_bringup</exec_depend>
  <exec_depend>rattle_core</exec_depend>
  <exec_depend>rattle_estimator</exec_depend>
  <exec_depend>rattle_planner</exec_depend>
  <exec_depend>rattle_control</exec_depend>
  <exec_depend>rattle_fsw_bridge</exec_depend>
  <exec_depend>astrobee_sim_lite</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-dask</exec_depend>         <!-- rattle campaign runs its runs on dask.distributed -->
  <exec_depend>python3-distributed</exec_depend>
  <test_depend>python3-psutil</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosnode</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>std_srvs</test_depend>
</package>
