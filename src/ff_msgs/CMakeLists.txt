cmake_minimum_required(VERSION 3.10)
project(ff_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)

add_message_files(FILES FamCommand.msg EkfState.msg ControlState.msg FlightMode.msg Fault.msg FaultData.msg Heartbeat.msg
                  MotionState.msg)
add_service_files(FILES SetInertia.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(ff_msgs_md5_test test/md5_test.cc)
  add_dependencies(ff_msgs_md5_test ${PROJECT_NAME}_generate_messages_cpp)
  target_include_directories(ff_msgs_md5_test PRIVATE ${catkin_INCLUDE_DIRS})
  add_rostest(test/rosmsg_md5.test)
endif()
