cmake_minimum_required(VERSION 3.10)
project(rattle_planner)

# RATTLE's planners: the kinodynamic global planner (OMPL + Bullet), the information-aware local
# planner (Ipopt), the coordinator and the nodes' settings, all ROS-free; the ROS layer and the
# nodelets on top. rattle_core's CFG_EXTRAS set the build type, C++17 and warnings.
find_package(catkin REQUIRED COMPONENTS
  rattle_core rattle_ros roscpp nodelet pluginlib ff_msgs rattle_msgs geometry_msgs diagnostic_msgs std_srvs
  visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(ompl REQUIRED)
# Debian ships Bullet in single and double precision; the double-precision libraries are used.
find_path(BULLET_DOUBLE_INCLUDE_DIR btBulletCollisionCommon.h PATH_SUFFIXES bullet REQUIRED)
find_library(BULLET_COLLISION_DOUBLE BulletCollision-float64 REQUIRED)
find_library(BULLET_LINEARMATH_DOUBLE LinearMath-float64 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED ipopt)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rattle_planner_global rattle_planner_local rattle_planner_coordinator rattle_planner_settings
    rattle_planner_ros
  CATKIN_DEPENDS rattle_core rattle_ros roscpp nodelet ff_msgs rattle_msgs geometry_msgs diagnostic_msgs std_srvs
    visualization_msgs
  DEPENDS EIGEN3 OMPL)

include_directories(include ${catkin_INCLUDE_DIRS})
include_directories(SYSTEM ${OMPL_INCLUDE_DIRS} ${BULLET_DOUBLE_INCLUDE_DIR})

add_library(rattle_planner_global src/translational_model.cc src/ellipsoid_shape.cc src/collision_checker.cc
  src/global_planner_settings.cc src/global_plan.cc src/plan_shortcut.cc src/ompl_adapters.cc src/global_planner.cc
  src/plan_verification.cc src/replan_policy.cc src/global_outcome.cc src/clearance_model.cc)
target_compile_definitions(rattle_planner_global PUBLIC BT_USE_DOUBLE_PRECISION)
target_link_libraries(rattle_planner_global Eigen3::Eigen ${rattle_core_LIBRARIES} ${OMPL_LIBRARIES}
  ${BULLET_COLLISION_DOUBLE} ${BULLET_LINEARMATH_DOUBLE})

# Coordinator: the scenario state machine (ROS-free).
add_library(rattle_planner_coordinator src/coordinator.cc)
target_link_libraries(rattle_planner_coordinator rattle_planner_global Eigen3::Eigen ${rattle_core_LIBRARIES})

# Local planner core: Ipopt NLP (eq. 5) with the Fisher information of theta, COVARWEIGHT.
add_library(rattle_planner_local src/local_planner_settings.cc src/covar_weight.cc src/local_model.cc
  src/local_nlp.cc src/local_nlp_part.cc src/dense_ip.cc src/ipopt_adapter.cc src/local_planner.cc src/local_reference.cc)
target_include_directories(rattle_planner_local SYSTEM PRIVATE ${IPOPT_INCLUDE_DIRS})
target_compile_options(rattle_planner_local PRIVATE ${IPOPT_CFLAGS_OTHER})
target_link_libraries(rattle_planner_local rattle_planner_global Eigen3::Eigen ${rattle_core_LIBRARIES}
  ${IPOPT_LDFLAGS})

# The nodes' settings (ROS-free: YAML in, so tests and benchmarks load the shipped configs the same way) and
# their policies around the solves (local_policy.h).
add_library(rattle_planner_settings src/node_settings.cc src/local_policy.cc)
target_link_libraries(rattle_planner_settings rattle_planner_global rattle_planner_local rattle_planner_coordinator)

# ROS layer and nodelets.
add_library(rattle_planner_ros src/planner_conversions.cc src/global_planner_ros.cc src/local_planner_ros.cc
  src/coordinator_ros.cc)
target_link_libraries(rattle_planner_ros rattle_planner_settings ${catkin_LIBRARIES})
add_dependencies(rattle_planner_ros ${catkin_EXPORTED_TARGETS})
add_library(rattle_planner_nodelet src/global_planner_nodelet.cc src/local_planner_nodelet.cc
  src/coordinator_nodelet.cc)
target_link_libraries(rattle_planner_nodelet rattle_planner_ros ${catkin_LIBRARIES})

# Test and benchmark fixtures: never installed, never linked into the nodes.
add_library(rattle_planner_fixtures STATIC fixtures/start_problem.cc)
target_include_directories(rattle_planner_fixtures PUBLIC fixtures)
target_link_libraries(rattle_planner_fixtures rattle_planner_local)

add_executable(rattle_planner_bench bench/planner_bench.cc)
target_link_libraries(rattle_planner_bench rattle_planner_fixtures rattle_planner_settings)

install(TARGETS rattle_planner_global rattle_planner_local rattle_planner_coordinator rattle_planner_settings
    rattle_planner_ros rattle_planner_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS rattle_planner_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES bench/local_reference_077f240.json DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/bench)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(rattle_planner_core_test test/collision_checker_test.cc test/global_planner_test.cc
    test/replan_policy_test.cc test/clearance_model_test.cc test/covar_weight_test.cc test/local_model_test.cc test/dense_ip_test.cc
    test/local_planner_test.cc test/plan_shortcut_test.cc
    test/coordinator_test.cc test/node_settings_test.cc test/local_policy_test.cc test/global_outcome_test.cc test/main.cc)
  target_link_libraries(rattle_planner_core_test rattle_planner_fixtures rattle_planner_settings)
  target_compile_definitions(rattle_planner_core_test PRIVATE
    RATTLE_PLANNER_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  find_package(rostest REQUIRED)
  set(rostests global_replan)
  if(RATTLE_SLOW_TESTS)
    list(APPEND rostests local_planner coordinator)  # the whole chain, flown for minutes
  endif()
  foreach(t ${rostests})
    add_rostest_gtest(${t}_rostest test/${t}.test test/${t}_rostest.cc)
    target_link_libraries(${t}_rostest rattle_planner_ros ${catkin_LIBRARIES})
    add_dependencies(${t}_rostest rattle_planner_nodelet ${catkin_EXPORTED_TARGETS})
  endforeach()
endif()
