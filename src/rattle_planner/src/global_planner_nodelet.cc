// Nodelet of the global planner: rattle_planner/GlobalPlanner.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_core/nodelet_host.h"
#include "rattle_planner/global_planner_ros.h"

RATTLE_NODELET(rattle_planner, GlobalPlannerNodelet, GlobalPlannerRos, "rattle_planner/GlobalPlanner", false,
               kGlobalPlannerInitFailed)
