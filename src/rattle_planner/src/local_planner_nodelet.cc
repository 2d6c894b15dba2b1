// Nodelet of the information-aware local planner: rattle_planner/LocalPlanner.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_planner/local_planner_ros.h"
#include "rattle_ros/nodelet_host.h"

RATTLE_NODELET(rattle_planner, LocalPlannerNodelet, LocalPlannerRos, "rattle_planner/LocalPlanner", false,
               kLocalPlannerInitFailed)
