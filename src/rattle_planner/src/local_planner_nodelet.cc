// Nodelet of the information-aware local planner: rattle_planner/LocalPlanner.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_core/nodelet_host.h"
#include "rattle_planner/local_planner_ros.h"

RATTLE_NODELET(rattle_planner, LocalPlannerNodelet, LocalPlannerRos, "rattle_planner/LocalPlanner", false,
               kLocalPlannerInitFailed)
