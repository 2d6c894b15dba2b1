cmake_minimum_required(VERSION 3.10)
project(rattle_core)

# ROS-free core: dynamics (paper eq. 4), quaternions, ellipsoids, scenarios. No roscpp here.
find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rattle_core
)

add_library(rattle_core
  src/quaternion.cc
  src/rigid_body_model.cc
  src/integrator.cc
  src/ellipsoid.cc
  src/scenario_parser.cc
  src/scenario_validator.cc
  src/scenario_json.cc
)
target_include_directories(rattle_core PUBLIC include)
target_link_libraries(rattle_core PUBLIC Eigen3::Eigen yaml-cpp)

add_executable(rattle_validate_scenario src/validate_scenario_main.cc)
target_link_libraries(rattle_validate_scenario rattle_core)

install(TARGETS rattle_core rattle_validate_scenario
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(rattle_core_test
    test/quaternion_test.cc
    test/rigid_body_model_test.cc
    test/ellipsoid_test.cc
    test/scenario_test.cc
    test/main.cc)
  target_link_libraries(rattle_core_test rattle_core)
  target_compile_definitions(rattle_core_test PRIVATE
    RATTLE_CORE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    RATTLE_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../scenarios"
    RATTLE_VALIDATE_BIN="$<TARGET_FILE:rattle_validate_scenario>")
  add_dependencies(rattle_core_test rattle_validate_scenario)
endif()

add_executable(rattle_core_bench bench/core_bench.cc)
target_link_libraries(rattle_core_bench rattle_core)
