cmake_minimum_required(VERSION 3.10)
project(ff_hw_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs)

add_message_files(FILES PmcGoal.msg PmcCommand.msg PmcState.msg PmcStatus.msg PmcTelemetry.msg)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(ff_hw_msgs_md5_test test/md5_test.cc)
  add_dependencies(ff_hw_msgs_md5_test ${PROJECT_NAME}_generate_messages_cpp)
  target_include_directories(ff_hw_msgs_md5_test PRIVATE ${catkin_INCLUDE_DIRS})
endif()
