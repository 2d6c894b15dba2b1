cmake_minimum_required(VERSION 3.10)
project(rattle_planner)

# RATTLE's planners: the kinodynamic global planner (OMPL + Bullet, with its nodelet) and the
# information-aware local planner core (Ipopt). Core libraries are ROS-free; the ROS layer and
# nodelet sit on top.
find_package(catkin REQUIRED COMPONENTS
  rattle_core roscpp nodelet pluginlib ff_msgs rattle_msgs geometry_msgs diagnostic_msgs std_srvs
  visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(ompl REQUIRED)
# Debian ships Bullet in single and double precision; the double-precision libraries are used.
find_path(BULLET_DOUBLE_INCLUDE_DIR btBulletCollisionCommon.h PATH_SUFFIXES bullet REQUIRED)
find_library(BULLET_COLLISION_DOUBLE BulletCollision-float64 REQUIRED)
find_library(BULLET_LINEARMATH_DOUBLE LinearMath-float64 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED ipopt)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

catkin_package(INCLUDE_DIRS include LIBRARIES rattle_planner_global rattle_planner_local rattle_planner_coordinator rattle_planner_ros
  CATKIN_DEPENDS rattle_core roscpp nodelet ff_msgs rattle_msgs geometry_msgs diagnostic_msgs std_srvs
  visualization_msgs)

add_library(rattle_planner_global src/translational_model.cc src/ellipsoid_shape.cc src/collision_checker.cc
  src/global_planner_settings.cc src/global_plan.cc src/ompl_adapters.cc src/global_planner.cc
  src/plan_verification.cc src/replan_policy.cc)
target_include_directories(rattle_planner_global PUBLIC include ${rattle_core_INCLUDE_DIRS})
target_include_directories(rattle_planner_global SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS} ${BULLET_DOUBLE_INCLUDE_DIR})
target_compile_definitions(rattle_planner_global PUBLIC BT_USE_DOUBLE_PRECISION)
target_link_libraries(rattle_planner_global Eigen3::Eigen ${rattle_core_LIBRARIES} ${OMPL_LIBRARIES}
  ${BULLET_COLLISION_DOUBLE} ${BULLET_LINEARMATH_DOUBLE})

# ROS layer and nodelet.
add_library(rattle_planner_ros src/planner_conversions.cc src/global_planner_settings_loader.cc src/global_planner_ros.cc
  src/local_planner_settings_loader.cc src/local_planner_ros.cc src/coordinator_ros.cc)
target_include_directories(rattle_planner_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(rattle_planner_ros rattle_planner_global rattle_planner_local rattle_planner_coordinator
  ${catkin_LIBRARIES})
add_dependencies(rattle_planner_ros ${catkin_EXPORTED_TARGETS})
add_library(rattle_planner_nodelet src/global_planner_nodelet.cc src/local_planner_nodelet.cc
  src/coordinator_nodelet.cc)
target_link_libraries(rattle_planner_nodelet rattle_planner_ros ${catkin_LIBRARIES})

# Coordinator: the scenario state machine (ROS-free).
add_library(rattle_planner_coordinator src/coordinator.cc)
target_include_directories(rattle_planner_coordinator PUBLIC include ${rattle_core_INCLUDE_DIRS})
target_link_libraries(rattle_planner_coordinator rattle_planner_global Eigen3::Eigen ${rattle_core_LIBRARIES})

# Local planner core: Ipopt NLP (eq. 5) with the Fisher information of theta, COVARWEIGHT.
add_library(rattle_planner_local src/covar_weight.cc src/local_model.cc src/local_nlp.cc src/ipopt_adapter.cc
  src/local_planner.cc src/local_reference.cc)
target_include_directories(rattle_planner_local PUBLIC include ${rattle_core_INCLUDE_DIRS})
target_include_directories(rattle_planner_local SYSTEM PRIVATE ${IPOPT_INCLUDE_DIRS})
target_compile_options(rattle_planner_local PRIVATE ${IPOPT_CFLAGS_OTHER})
target_link_libraries(rattle_planner_local rattle_planner_global Eigen3::Eigen ${rattle_core_LIBRARIES}
  ${IPOPT_LDFLAGS})

install(TARGETS rattle_planner_global rattle_planner_local rattle_planner_coordinator rattle_planner_ros rattle_planner_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

add_executable(rattle_planner_bench bench/planner_bench.cc)
target_link_libraries(rattle_planner_bench rattle_planner_global rattle_planner_local)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(rattle_planner_core_test test/collision_checker_test.cc test/global_planner_test.cc
    test/replan_policy_test.cc test/covar_weight_test.cc test/local_model_test.cc test/local_planner_test.cc test/coordinator_test.cc test/main.cc)
  target_link_libraries(rattle_planner_core_test rattle_planner_global rattle_planner_local rattle_planner_coordinator)
  target_compile_definitions(rattle_planner_core_test PRIVATE
    RATTLE_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../scenarios")

  find_package(rostest REQUIRED)
  add_rostest_gtest(global_replan_rostest test/global_replan.test test/global_replan_rostest.cc)
  target_link_libraries(global_replan_rostest rattle_planner_ros ${catkin_LIBRARIES})
  add_dependencies(global_replan_rostest rattle_planner_nodelet ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(local_planner_rostest test/local_planner.test test/local_planner_rostest.cc)
  target_link_libraries(local_planner_rostest rattle_planner_ros ${catkin_LIBRARIES})
  add_dependencies(local_planner_rostest rattle_planner_nodelet ${catkin_EXPORTED_TARGETS})
  add_rostest(test/rattle_command.test)
  add_rostest(test/replay_launch.test)
  add_rostest(test/rattle_campaign.test)
  add_rostest_gtest(coordinator_rostest test/coordinator.test test/coordinator_rostest.cc)
  target_link_libraries(coordinator_rostest rattle_planner_ros ${catkin_LIBRARIES})
  add_dependencies(coordinator_rostest rattle_planner_nodelet ${catkin_EXPORTED_TARGETS})
endif()
