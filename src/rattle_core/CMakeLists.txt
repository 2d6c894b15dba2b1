cmake_minimum_required(VERSION 3.10)
project(rattle_core)

# Core (library rattle_core): dynamics (paper eq. 4), quaternions, ellipsoids, scenarios, the
# settings tables, timing statistics. No roscpp: the ROS side of the settings pipeline, of diagnostics
# and of the nodelets is package rattle_ros.
find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
include(cmake/rattle_core-extras.cmake)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rattle_core
  DEPENDS EIGEN3 YAML_CPP
  CFG_EXTRAS rattle_core-extras.cmake
)

set(RATTLE_CORE_SOURCES
  src/quaternion.cc
  src/rigid_body_model.cc
  src/integrator.cc
  src/ellipsoid.cc
  src/yaml_read.cc
  src/settings_table.cc
  src/info_weight_settings.cc
  src/fam_model.cc
  src/nozzle_trims.cc
  src/flight_modes.cc
  src/fault_table.cc
  src/scenario_parser.cc
  src/scenario_validator.cc
  src/scenario_json.cc
  src/utf8.cc
)
add_library(rattle_core ${RATTLE_CORE_SOURCES})
target_include_directories(rattle_core PUBLIC include)
target_link_libraries(rattle_core PUBLIC Eigen3::Eigen yaml-cpp)

add_executable(rattle_validate_scenario src/validate_scenario_main.cc)
target_link_libraries(rattle_validate_scenario rattle_core)

add_executable(rattle_core_bench bench/core_bench.cc)
target_link_libraries(rattle_core_bench rattle_core)

install(TARGETS rattle_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS rattle_validate_scenario rattle_core_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
# The topic names' one source, read by the Python tools (rattle_tools/topics.py) from the share folder too.
install(FILES include/${PROJECT_NAME}/topics.h DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(rattle_core_test
    test/nozzle_trims_test.cc
    test/quaternion_test.cc
    test/rigid_body_model_test.cc
    test/ellipsoid_test.cc
    test/scenario_test.cc
    test/settings_table_test.cc
    test/timing_test.cc
    test/utf8_test.cc
    test/fam_model_test.cc
    test/lagged_input_test.cc
    test/component_inputs_test.cc
    test/main.cc)
  target_link_libraries(rattle_core_test rattle_core)
  target_compile_definitions(rattle_core_test PRIVATE
    RATTLE_CORE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    RATTLE_VALIDATE_BIN="$<TARGET_FILE:rattle_validate_scenario>")
  add_dependencies(rattle_core_test rattle_validate_scenario)

  # The scenario loader under AddressSanitizer and UBSan (every rattle_core source instrumented), for the
  # scenario fuzz test (rattle_tools/test/scenario_fuzz_test.py).
  add_executable(rattle_validate_scenario_asan src/validate_scenario_main.cc ${RATTLE_CORE_SOURCES})
  target_include_directories(rattle_validate_scenario_asan PRIVATE include)
  target_compile_options(rattle_validate_scenario_asan PRIVATE
    -O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_libraries(rattle_validate_scenario_asan -fsanitize=address,undefined Eigen3::Eigen yaml-cpp)
  install(TARGETS rattle_validate_scenario_asan RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})  # fuzzing from an install space too
endif()
