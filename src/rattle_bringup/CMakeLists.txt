cmake_minimum_required(VERSION 3.10)
project(rattle_bringup)

# iss_rattle.launch starts two rattle_tools nodes when asked (the fault agent with fault_config:=, the marker
# node with rviz:=true); rattle_tools is the ground side, which the robot (rattle_fsw.launch) does not install.
#catkin_lint: ignore launch_depend

# What runs the stack: launch files (the ISS simulation, the robot under FSW, replay), scenarios, the rviz
# view and the recorder. The `rattle` command and the whole-stack tests are rattle_tools'. rattle_core's
# CFG_EXTRAS set the build type and flags.
find_package(catkin REQUIRED COMPONENTS roscpp rosbag topic_tools diagnostic_msgs nodelet pluginlib rattle_core rattle_ros
  rattle_estimator rattle_control rattle_planner ff_msgs ff_hw_msgs rattle_msgs geometry_msgs sensor_msgs rosgraph_msgs visualization_msgs)

catkin_package(CATKIN_DEPENDS roscpp diagnostic_msgs nodelet ff_msgs ff_hw_msgs rattle_msgs geometry_msgs sensor_msgs
  rosgraph_msgs visualization_msgs)

# load_nodelet: `nodelet load` that exits once its nodelet is loaded (src/load_nodelet_main.cc).
# A recorder that does not drop messages under load (include/rattle_bringup/bag_recorder.h): a process of
# its own (rattle_record), or a nodelet in the manager whose topics it records (rattle_bringup/Recorder).
include_directories(include ${catkin_INCLUDE_DIRS})
add_library(rattle_bringup_recorder src/bag_recorder.cc src/bag_writer.cc)
target_link_libraries(rattle_bringup_recorder ${catkin_LIBRARIES})
add_executable(rattle_record src/record_main.cc)
target_link_libraries(rattle_record rattle_bringup_recorder ${catkin_LIBRARIES})
add_executable(load_nodelet src/load_nodelet_main.cc)
target_link_libraries(load_nodelet ${catkin_LIBRARIES})
add_library(rattle_bringup_nodelets src/record_nodelet.cc)
target_link_libraries(rattle_bringup_nodelets rattle_bringup_recorder ${catkin_LIBRARIES})

install(TARGETS rattle_record load_nodelet RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS rattle_bringup_recorder rattle_bringup_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch scenarios rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Every shipped config and scenario through the nodes' own loaders.
  catkin_add_gtest(rattle_bringup_settings_test test/settings_test.cc)
  target_include_directories(rattle_bringup_settings_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(rattle_bringup_settings_test ${catkin_LIBRARIES})
  target_compile_definitions(rattle_bringup_settings_test PRIVATE
    RATTLE_BRINGUP_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    RATTLE_PLANNER_CONFIG="${rattle_planner_SOURCE_PREFIX}/config"
    RATTLE_ESTIMATOR_CONFIG="${rattle_estimator_SOURCE_PREFIX}/config")

  # The recorder's bag writer against rosbag's reader.
  catkin_add_gtest(rattle_bringup_bag_writer_test test/bag_writer_test.cc)
  target_link_libraries(rattle_bringup_bag_writer_test rattle_bringup_recorder ${catkin_LIBRARIES})

endif()
