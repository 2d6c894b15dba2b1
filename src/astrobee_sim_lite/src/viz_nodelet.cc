// rviz markers and truth path for the simulator.
#include <pluginlib/class_list_macros.hpp>

#include "astrobee_sim_lite/viz_ros.h"
#include "rattle_ros/nodelet_host.h"

RATTLE_NODELET(astrobee_sim_lite, VizNodelet, VizRos, "viz", false, kVizInitFailed)
