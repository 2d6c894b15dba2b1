cmake_minimum_required(VERSION 3.10)
project(rattle_control)

# Tube MPC core (work in progress): double integrator, LQR, disturbance bound, Rakovic mRPI.
find_package(catkin REQUIRED COMPONENTS
  rattle_core astrobee_sim_lite roscpp nodelet pluginlib ff_msgs rattle_msgs geometry_msgs diagnostic_msgs)
find_package(Eigen3 REQUIRED)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

catkin_package(INCLUDE_DIRS include LIBRARIES rattle_control_core rattle_control_ros
  CATKIN_DEPENDS rattle_core roscpp nodelet ff_msgs rattle_msgs geometry_msgs diagnostic_msgs)

add_library(rattle_control_core src/tube_model.cc src/mrpi.cc src/tube.cc src/attitude_pd.cc src/nominal_mpc.cc src/controller.cc)
target_include_directories(rattle_control_core PUBLIC include ${rattle_core_INCLUDE_DIRS})
target_link_libraries(rattle_control_core Eigen3::Eigen ${rattle_core_LIBRARIES})

# ROS layer and nodelet.
add_library(rattle_control_ros src/control_ros.cc)
target_include_directories(rattle_control_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(rattle_control_ros rattle_control_core ${catkin_LIBRARIES})
add_dependencies(rattle_control_ros ${catkin_EXPORTED_TARGETS})
add_library(rattle_control_nodelet src/control_nodelet.cc)
target_link_libraries(rattle_control_nodelet rattle_control_ros ${catkin_LIBRARIES})
install(TARGETS rattle_control_core rattle_control_ros rattle_control_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

add_executable(rattle_control_bench bench/control_bench.cc)
target_link_libraries(rattle_control_bench rattle_control_core)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(rattle_control_core_test test/tube_test.cc test/attitude_pd_test.cc test/nominal_mpc_test.cc
    test/closed_loop_test.cc test/main.cc)
  target_include_directories(rattle_control_core_test PRIVATE ${astrobee_sim_lite_INCLUDE_DIRS})
  target_link_libraries(rattle_control_core_test rattle_control_core astrobee_sim_lite_core)

  find_package(rostest REQUIRED)
  add_rostest_gtest(control_rostest test/control.test test/control_rostest.cc)
  target_include_directories(control_rostest PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(control_rostest ${catkin_LIBRARIES})
  add_dependencies(control_rostest rattle_control_nodelet astrobee_sim_lite_nodelets ${catkin_EXPORTED_TARGETS})
endif()
