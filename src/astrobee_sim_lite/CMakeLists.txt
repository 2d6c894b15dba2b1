cmake_minimum_required(VERSION 3.10)
project(astrobee_sim_lite)

# rattle_core's CFG_EXTRAS set the build type, C++17 and warnings.
find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib tf2_ros ff_msgs ff_hw_msgs rattle_msgs rattle_core rattle_ros std_srvs std_msgs
  geometry_msgs sensor_msgs rosgraph_msgs diagnostic_msgs nav_msgs visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
catkin_python_setup()  # astrobee_sim_lite (Python): the sys_monitor stand-in's core

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES astrobee_sim_lite_core astrobee_sim_lite_ros
  CATKIN_DEPENDS roscpp nodelet tf2_ros ff_msgs ff_hw_msgs rattle_msgs rattle_core rattle_ros std_srvs std_msgs geometry_msgs sensor_msgs rosgraph_msgs
    diagnostic_msgs nav_msgs visualization_msgs
  DEPENDS EIGEN3 YAML_CPP
)

include_directories(include ${catkin_INCLUDE_DIRS})

# Core: no roscpp.
add_library(astrobee_sim_lite_core src/simulator.cc src/pmc_model.cc src/fsw_blower.cc src/fsw_blower_tables.cc
            src/hold_controller.cc src/wrench_profile.cc)
target_link_libraries(astrobee_sim_lite_core Eigen3::Eigen ${rattle_core_LIBRARIES} yaml-cpp)

# ROS layer and nodelets.
add_library(astrobee_sim_lite_ros src/conversions.cc src/sim_ros.cc src/scripted_wrench_ros.cc src/viz_ros.cc
  src/fam_ros.cc src/ctl_ros.cc src/choreographer_ros.cc src/standin_settings.cc)
target_link_libraries(astrobee_sim_lite_ros astrobee_sim_lite_core ${catkin_LIBRARIES})
add_dependencies(astrobee_sim_lite_ros ${catkin_EXPORTED_TARGETS})

add_library(astrobee_sim_lite_nodelets src/sim_nodelet.cc src/scripted_wrench_nodelet.cc src/viz_nodelet.cc
  src/fsw_nodelets.cc)
target_link_libraries(astrobee_sim_lite_nodelets astrobee_sim_lite_ros ${catkin_LIBRARIES})

add_executable(astrobee_sim_lite_bench bench/sim_bench.cc)
target_link_libraries(astrobee_sim_lite_bench astrobee_sim_lite_core)

install(TARGETS astrobee_sim_lite_core astrobee_sim_lite_ros astrobee_sim_lite_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS astrobee_sim_lite_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/sys_monitor_standin DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch config rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_nosetests(test/sys_monitor_test.py)
  catkin_add_gtest(astrobee_sim_lite_core_test test/simulator_test.cc test/fam_actuator_test.cc test/fsw_blower_test.cc
    test/main.cc)
  target_link_libraries(astrobee_sim_lite_core_test astrobee_sim_lite_core)

  # The Sim nodelet's scenario loading (rattle::LoadScenarioFile, then a Simulator and a short flight), the
  # simulator core compiled in under AddressSanitizer and UBSan, for the scenario fuzz test
  # (rattle_tools/test/scenario_fuzz_test.py).
  add_executable(sim_scenario_load_harness test/scenario_load_harness.cc src/simulator.cc src/pmc_model.cc
    src/fsw_blower.cc src/fsw_blower_tables.cc src/hold_controller.cc src/wrench_profile.cc)
  target_compile_options(sim_scenario_load_harness PRIVATE
    -O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_libraries(sim_scenario_load_harness -fsanitize=address,undefined Eigen3::Eigen ${rattle_core_LIBRARIES} yaml-cpp)
  install(TARGETS sim_scenario_load_harness RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})  # fuzzing from an install space too

  add_rostest_gtest(sim_rostest test/sim.test test/sim_rostest.cc)
  target_link_libraries(sim_rostest ${catkin_LIBRARIES} astrobee_sim_lite_ros)
  add_dependencies(sim_rostest astrobee_sim_lite_nodelets ${catkin_EXPORTED_TARGETS})
  add_rostest(test/sim_rtf.test DEPENDENCIES sim_rostest)
  add_rostest(test/sim_bad_scenario.test DEPENDENCIES sim_rostest)

  add_rostest_gtest(fsw_rostest test/fsw.test test/fsw_rostest.cc)
  target_link_libraries(fsw_rostest ${catkin_LIBRARIES})
  add_dependencies(fsw_rostest astrobee_sim_lite_nodelets ${catkin_EXPORTED_TARGETS})
  add_rostest(test/fsw_old_ctl.test DEPENDENCIES fsw_rostest)
endif()
