cmake_minimum_required(VERSION 3.10)
project(rattle_tools)

# The ground side: the `rattle` command and its Python package (src/rattle_tools), the fault agent, the rviz
# marker node, and the whole-stack tests (they drive the stack through `rattle` and roslaunch).
find_package(catkin REQUIRED)

catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/rattle DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/rattle scripts/rattle_viz scripts/rattle_fault_agent
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_nosetests(test/tools_test.py TIMEOUT 300)
  catkin_add_nosetests(test/fault_agent_test.py)
  catkin_add_nosetests(test/two_processors_test.py)
  catkin_add_nosetests(test/launch_machines_test.py)
  # 2000 mutated scenarios through the sanitized loaders and `rattle validate` (~2-4 min on 2 cores).
  catkin_add_nosetests(test/scenario_fuzz_test.py TIMEOUT 900)

  find_package(rostest REQUIRED)
  add_rostest(test/rattle_command.test)
  add_rostest(test/rattle_sim.test)
  add_rostest(test/misspelt_params.test)
  add_rostest(test/handover.test)
  add_rostest(test/handover_kill.test)
  add_rostest(test/fsw_standalone.test)
  # A passage narrower than the tube allows: refused, naming it, within 30 s of the hand-over (~1 min).
  catkin_add_nosetests(test/narrow_passage_test.py TIMEOUT 900)
  if(RATTLE_SLOW_TESTS)
    # Two faults of the matrix through `rattle faults` (~2 min, the whole stack twice).
    catkin_add_nosetests(test/rattle_faults_test.py TIMEOUT 900)
    # FSW as its current code behaves: a robot hovering at speed, Gazebo's PMC telemetry, a STOP from FSW.
    catkin_add_nosetests(test/fsw_as_it_is_test.py TIMEOUT 1500)
    add_rostest(test/replay_launch.test)
    add_rostest(test/rattle_campaign.test)
    add_rostest(test/campaign_dask.test)
    add_rostest(test/determinism.test)
  endif()
endif()
