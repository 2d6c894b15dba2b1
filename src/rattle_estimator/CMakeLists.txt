cmake_minimum_required(VERSION 3.10)
project(rattle_estimator)

# rattle_core's CFG_EXTRAS set the build type, C++17 and warnings. astrobee_sim_lite is needed only
# by the tests and the benchmark (the simulator feeds the estimator core there), so with tests off
# the package configures in an FSW workspace without it.
find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib rosbag ff_msgs ff_hw_msgs rattle_msgs rattle_core rattle_ros rattle_fsw_bridge geometry_msgs diagnostic_msgs)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rattle_estimator_core rattle_estimator_ros
  CATKIN_DEPENDS roscpp nodelet rosbag ff_msgs ff_hw_msgs rattle_msgs rattle_core rattle_ros rattle_fsw_bridge geometry_msgs diagnostic_msgs
  DEPENDS EIGEN3
)

include_directories(include ${catkin_INCLUDE_DIRS})

# Core: no roscpp.
add_library(rattle_estimator_core src/settings.cc src/param_ekf.cc src/param_estimator.cc src/thrust_calibration.cc)
target_link_libraries(rattle_estimator_core Eigen3::Eigen ${rattle_core_LIBRARIES})

# ROS layer, nodelet, offline bag replay.
add_library(rattle_estimator_ros src/conversions.cc src/estimator_ros.cc src/bag_replay.cc)
target_link_libraries(rattle_estimator_ros rattle_estimator_core ${catkin_LIBRARIES})
add_dependencies(rattle_estimator_ros ${catkin_EXPORTED_TARGETS})

add_library(rattle_estimator_nodelet src/estimator_nodelet.cc)
target_link_libraries(rattle_estimator_nodelet rattle_estimator_ros ${catkin_LIBRARIES})

add_executable(rattle_estimator_replay src/replay_main.cc)
target_link_libraries(rattle_estimator_replay rattle_estimator_ros)

install(TARGETS rattle_estimator_core rattle_estimator_ros rattle_estimator_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS rattle_estimator_replay RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/replay_plotter.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(astrobee_sim_lite REQUIRED)
  include_directories(${astrobee_sim_lite_INCLUDE_DIRS})
  # Test and benchmark fixture (the simulator core feeding the estimator core): never installed.
  add_library(rattle_estimator_fixtures STATIC fixtures/sim_feed.cc)
  target_include_directories(rattle_estimator_fixtures PUBLIC fixtures)
  target_link_libraries(rattle_estimator_fixtures rattle_estimator_core ${astrobee_sim_lite_LIBRARIES})

  # The benchmark needs the simulator too: built with the tests (make bench configures them).
  add_executable(rattle_estimator_bench bench/estimator_bench.cc)
  target_link_libraries(rattle_estimator_bench rattle_estimator_fixtures rattle_estimator_ros)
  install(TARGETS rattle_estimator_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

  if(astrobee_sim_lite_SOURCE_PREFIX)
    set(sim_lite_share ${astrobee_sim_lite_SOURCE_PREFIX})
  else()
    set(sim_lite_share ${astrobee_sim_lite_PREFIX}/share/astrobee_sim_lite)
  endif()
  catkin_add_gtest(rattle_estimator_core_test test/param_ekf_test.cc test/param_estimator_test.cc test/thrust_calibration_test.cc
    test/settings_test.cc test/main.cc)
  target_link_libraries(rattle_estimator_core_test rattle_estimator_fixtures)
  target_compile_definitions(rattle_estimator_core_test PRIVATE
    RATTLE_EXCITATION_PROFILE="${sim_lite_share}/config/excitation_120s.yaml"
    RATTLE_ESTIMATOR_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  find_package(rostest REQUIRED)
  if(RATTLE_SLOW_TESTS)
    add_rostest_gtest(estimator_rostest test/estimator_live.test test/estimator_rostest.cc)
    target_link_libraries(estimator_rostest ${catkin_LIBRARIES})
    target_compile_definitions(estimator_rostest PRIVATE RATTLE_REPLAY_BIN="$<TARGET_FILE:rattle_estimator_replay>")
    add_dependencies(estimator_rostest rattle_estimator_nodelet rattle_estimator_replay ${catkin_EXPORTED_TARGETS})
  endif()

  add_rostest_gtest(estimator_bad_input_rostest test/estimator_bad_input.test test/estimator_bad_input_rostest.cc)
  target_link_libraries(estimator_bad_input_rostest rattle_estimator_fixtures ${catkin_LIBRARIES})
  add_dependencies(estimator_bad_input_rostest rattle_estimator_nodelet ${catkin_EXPORTED_TARGETS})
endif()
