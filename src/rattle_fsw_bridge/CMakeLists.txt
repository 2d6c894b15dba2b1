cmake_minimum_required(VERSION 3.10)
project(rattle_fsw_bridge)

# rattle_core's CFG_EXTRAS set the build type, C++17 and warnings.
# Core (library rattle_fsw_bridge_core): the inverse FAM and the hand-over state machine, no roscpp.
# ROS layer (rattle_fsw_bridge_ros) and the nodelets (rattle_fsw_bridge_nodelets).
find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib std_srvs topic_tools ff_msgs ff_hw_msgs rattle_msgs rattle_core rattle_ros geometry_msgs diagnostic_msgs)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rattle_fsw_bridge_core rattle_fsw_bridge_ros
  CATKIN_DEPENDS roscpp nodelet std_srvs topic_tools ff_msgs ff_hw_msgs rattle_msgs rattle_core rattle_ros geometry_msgs diagnostic_msgs
  DEPENDS EIGEN3
)

include_directories(include ${catkin_INCLUDE_DIRS})

add_library(rattle_fsw_bridge_core src/inverse_fam.cc src/handover.cc src/pmc_telemetry.cc)
target_link_libraries(rattle_fsw_bridge_core Eigen3::Eigen ${rattle_core_LIBRARIES})

add_library(rattle_fsw_bridge_ros src/conversions.cc src/inverse_fam_ros.cc src/handover_ros.cc src/service_caller.cc src/inertia_relay_ros.cc)
target_link_libraries(rattle_fsw_bridge_ros rattle_fsw_bridge_core ${catkin_LIBRARIES})
add_dependencies(rattle_fsw_bridge_ros ${catkin_EXPORTED_TARGETS})

add_library(rattle_fsw_bridge_nodelets src/bridge_nodelets.cc)
target_link_libraries(rattle_fsw_bridge_nodelets rattle_fsw_bridge_ros ${catkin_LIBRARIES})

install(TARGETS rattle_fsw_bridge_core rattle_fsw_bridge_ros rattle_fsw_bridge_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(rattle_fsw_bridge_test test/inverse_fam_test.cc test/handover_test.cc test/conversions_test.cc
    test/pmc_telemetry_test.cc test/main.cc)
  target_link_libraries(rattle_fsw_bridge_test rattle_fsw_bridge_ros)
endif()
