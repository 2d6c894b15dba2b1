cmake_minimum_required(VERSION 3.10)
project(rattle_ros)

# The ROS side every RATTLE node shares; the algorithms' library rattle_core stays ROS-free. rattle_core's
# CFG_EXTRAS set the build type, C++17 and warnings.
find_package(catkin REQUIRED COMPONENTS rattle_core roscpp xmlrpcpp nodelet diagnostic_msgs ff_msgs rattle_msgs)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rattle_ros
  CATKIN_DEPENDS rattle_core roscpp xmlrpcpp nodelet diagnostic_msgs ff_msgs rattle_msgs
  DEPENDS YAML_CPP
)

add_library(rattle_ros src/ros_params.cc src/heartbeat.cc src/deterministic_mode.cc)
target_include_directories(rattle_ros PUBLIC include)
target_include_directories(rattle_ros SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(rattle_ros PUBLIC ${catkin_LIBRARIES} yaml-cpp)
add_dependencies(rattle_ros ${catkin_EXPORTED_TARGETS})

install(TARGETS rattle_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # WorkerGate without a master.
  catkin_add_gtest(rattle_ros_test test/worker_gate_test.cc)
  target_include_directories(rattle_ros_test SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(rattle_ros_test rattle_ros ${catkin_LIBRARIES})
  add_dependencies(rattle_ros_test ${catkin_EXPORTED_TARGETS})
endif()
