cmake_minimum_required(VERSION 3.10)
project(rattle_control)

# Robust tube MPC (double integrator, LQR, eq. 8 disturbance bound, Rakovic mRPI, nominal MPC) and
# the attitude PD: ROS-free core, ROS layer, nodelet. rattle_core's CFG_EXTRAS set the build type,
# C++17 and warnings. astrobee_sim_lite is a test dependency only (the closed-loop tests fly it).
find_package(catkin REQUIRED COMPONENTS
  rattle_core rattle_ros roscpp nodelet pluginlib ff_msgs rattle_msgs geometry_msgs diagnostic_msgs)
find_package(Eigen3 REQUIRED)

catkin_package(INCLUDE_DIRS include LIBRARIES rattle_control_core rattle_control_ros
  CATKIN_DEPENDS rattle_core rattle_ros roscpp nodelet ff_msgs rattle_msgs geometry_msgs diagnostic_msgs
  DEPENDS EIGEN3)

include_directories(include ${catkin_INCLUDE_DIRS})

add_library(rattle_control_core src/tube_model.cc src/mrpi.cc src/tube.cc src/attitude_pd.cc src/nominal_mpc.cc
  src/controller.cc src/control_settings.cc)
target_link_libraries(rattle_control_core Eigen3::Eigen ${rattle_core_LIBRARIES})

# ROS layer and nodelet.
add_library(rattle_control_ros src/control_ros.cc)
target_link_libraries(rattle_control_ros rattle_control_core ${catkin_LIBRARIES})
add_dependencies(rattle_control_ros ${catkin_EXPORTED_TARGETS})
add_library(rattle_control_nodelet src/control_nodelet.cc)
target_link_libraries(rattle_control_nodelet rattle_control_ros ${catkin_LIBRARIES})

add_executable(rattle_control_bench bench/control_bench.cc)
target_link_libraries(rattle_control_bench rattle_control_core)

install(TARGETS rattle_control_core rattle_control_ros rattle_control_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS rattle_control_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(astrobee_sim_lite REQUIRED)
  catkin_add_gtest(rattle_control_core_test test/tube_test.cc test/attitude_pd_test.cc test/nominal_mpc_test.cc
    test/closed_loop_test.cc test/control_settings_test.cc test/starvation_test.cc test/main.cc)
  target_include_directories(rattle_control_core_test PRIVATE ${astrobee_sim_lite_INCLUDE_DIRS})
  target_link_libraries(rattle_control_core_test rattle_control_core ${astrobee_sim_lite_LIBRARIES})
  target_compile_definitions(rattle_control_core_test PRIVATE RATTLE_CONTROL_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  find_package(rostest REQUIRED)
  if(RATTLE_SLOW_TESTS)  # 5 minutes of closed-loop tracking
    add_rostest_gtest(control_rostest test/control.test test/control_rostest.cc)
    target_link_libraries(control_rostest ${catkin_LIBRARIES})
    add_dependencies(control_rostest rattle_control_nodelet ${catkin_EXPORTED_TARGETS})
  endif()
endif()
