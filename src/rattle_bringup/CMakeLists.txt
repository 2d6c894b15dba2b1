cmake_minimum_required(VERSION 3.10)
project(rattle_bringup)

# The whole stack: launch files, scenarios, rviz view, the recorder, the `rattle` command and its
# Python package, and the whole-stack tests. rattle_core's CFG_EXTRAS set the build type and flags.
find_package(catkin REQUIRED COMPONENTS roscpp rosbag topic_tools diagnostic_msgs nodelet pluginlib rattle_core
  rattle_estimator rattle_control rattle_planner ff_msgs ff_hw_msgs rattle_msgs geometry_msgs sensor_msgs rosgraph_msgs visualization_msgs)

catkin_python_setup()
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
catkin_install_python(PROGRAMS scripts/rattle DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/rattle scripts/rattle_viz scripts/rattle_fault_agent DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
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

  catkin_add_nosetests(test/tools_test.py TIMEOUT 300)
  catkin_add_nosetests(test/fault_agent_test.py)
  catkin_add_nosetests(test/two_processors_test.py)
  catkin_add_nosetests(test/launch_machines_test.py)
  # 2000 mutated scenarios through the sanitized loaders and `rattle validate` (~2-4 min on 2 cores).
  catkin_add_nosetests(test/scenario_fuzz_test.py TIMEOUT 900)

  find_package(rostest REQUIRED)
  add_rostest(test/rattle_command.test)
  add_rostest(test/rattle_sim.test)
  add_rostest(test/misspelt_params.test)
  add_rostest(test/handover.test)
  add_rostest(test/handover_kill.test)
  add_rostest(test/fsw_standalone.test)
  # A passage narrower than the tube allows: refused, naming it, within 30 s of the hand-over (~1 min).
  catkin_add_nosetests(test/narrow_passage_test.py TIMEOUT 900)
  if(RATTLE_SLOW_TESTS)
    # Two faults of the matrix through `rattle faults` (~2 min, the whole stack twice).
    catkin_add_nosetests(test/rattle_faults_test.py TIMEOUT 900)
    # FSW as its current code behaves: a robot hovering at speed, Gazebo's PMC telemetry, a STOP from FSW.
    catkin_add_nosetests(test/fsw_as_it_is_test.py TIMEOUT 1500)
    add_rostest(test/replay_launch.test)
    add_rostest(test/rattle_campaign.test)
    add_rostest(test/campaign_dask.test)
    add_rostest(test/determinism.test)
  endif()
endif()
