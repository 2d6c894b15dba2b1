# The CMake preamble every RATTLE package shares, exported by rattle_core (catkin CFG_EXTRAS): it is
# read by find_package(catkin COMPONENTS rattle_core ...) in the packages that build on rattle_core.
# A configure without a build type (catkin build's default) builds optimised code with asserts
# off, as the demos and benchmarks need.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)
# The slow rostests (whole stack, long closed loops) are registered unless this is OFF
# (`make test-fast`).
option(RATTLE_SLOW_TESTS "register the slow rostests too" ON)
