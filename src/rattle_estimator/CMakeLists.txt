cmake_minimum_required(VERSION 3.10)
project(rattle_estimator)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib rosbag ff_msgs rattle_msgs rattle_core astrobee_sim_lite geometry_msgs diagnostic_msgs)
find_package(Eigen3 REQUIRED)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)

  add_rostest_gtest(estimator_bad_input_rostest test/estimator_bad_input.test test/estimator_bad_input_rostest.cc)
  target_link_libraries(estimator_bad_input_rostest rattle_estimator_simfeed ${catkin_LIBRARIES})
  add_dependencies(estimator_bad_input_rostest rattle_estimator_nodelet ${catkin_EXPORTED_TARGETS})
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rattle_estimator_core rattle_estimator_ros
  CATKIN_DEPENDS roscpp nodelet ff_msgs rattle_msgs rattle_core geometry_msgs diagnostic_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS})

# Core: no roscpp.
add_library(rattle_estimator_core src/settings.cc src/param_ekf.cc src/param_estimator.cc)
target_include_directories(rattle_estimator_core PUBLIC include ${rattle_core_INCLUDE_DIRS})
target_link_libraries(rattle_estimator_core Eigen3::Eigen ${rattle_core_LIBRARIES})

# Feeds the simulator core into the estimator core (tests, benchmark): no roscpp either.
add_library(rattle_estimator_simfeed src/sim_feed.cc)
target_include_directories(rattle_estimator_simfeed PUBLIC include ${astrobee_sim_lite_INCLUDE_DIRS})
target_link_libraries(rattle_estimator_simfeed rattle_estimator_core astrobee_sim_lite_core)

# ROS layer, nodelet, offline bag replay.
add_library(rattle_estimator_ros src/conversions.cc src/settings_loader.cc src/estimator_ros.cc src/bag_replay.cc)
target_link_libraries(rattle_estimator_ros rattle_estimator_core ${catkin_LIBRARIES})
add_dependencies(rattle_estimator_ros ${catkin_EXPORTED_TARGETS})

add_library(rattle_estimator_nodelet src/estimator_nodelet.cc)
target_link_libraries(rattle_estimator_nodelet rattle_estimator_ros ${catkin_LIBRARIES})

add_executable(rattle_estimator_replay src/replay_main.cc)
target_link_libraries(rattle_estimator_replay rattle_estimator_ros)

add_executable(rattle_estimator_bench bench/estimator_bench.cc)
target_link_libraries(rattle_estimator_bench rattle_estimator_simfeed rattle_estimator_ros)

install(TARGETS rattle_estimator_core rattle_estimator_ros rattle_estimator_nodelet rattle_estimator_replay
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(rattle_estimator_core_test test/param_ekf_test.cc test/param_estimator_test.cc test/main.cc)
  target_link_libraries(rattle_estimator_core_test rattle_estimator_simfeed)
  target_compile_definitions(rattle_estimator_core_test PRIVATE
    RATTLE_EXCITATION_PROFILE="${CMAKE_CURRENT_SOURCE_DIR}/../astrobee_sim_lite/config/excitation_120s.yaml"
    RATTLE_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../scenarios")

  find_package(rostest REQUIRED)
  add_rostest_gtest(estimator_rostest test/estimator_live.test test/estimator_rostest.cc)
  target_link_libraries(estimator_rostest ${catkin_LIBRARIES})
  target_compile_definitions(estimator_rostest PRIVATE RATTLE_REPLAY_BIN="$<TARGET_FILE:rattle_estimator_replay>")
  add_dependencies(estimator_rostest rattle_estimator_nodelet rattle_estimator_replay astrobee_sim_lite_nodelets
                   ${catkin_EXPORTED_TARGETS})

  add_rostest_gtest(estimator_bad_input_rostest test/estimator_bad_input.test test/estimator_bad_input_rostest.cc)
  target_link_libraries(estimator_bad_input_rostest rattle_estimator_simfeed ${catkin_LIBRARIES})
  add_dependencies(estimator_bad_input_rostest rattle_estimator_nodelet ${catkin_EXPORTED_TARGETS})
endif()
