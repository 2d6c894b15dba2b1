cmake_minimum_required(VERSION 3.10)
project(rattle_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)

add_message_files(FILES
  ParamEstimate.msg ComEstimate.msg ThrustCalibration.msg Ellipsoid.msg EllipsoidArray.msg Plan.msg InfoWeights.msg Tube.msg Status.msg Event.msg Handover.msg TubeState.msg
  SimAck.msg)
add_service_files(FILES SetFlightMode.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)
