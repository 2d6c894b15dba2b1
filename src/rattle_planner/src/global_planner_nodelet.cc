// Nodelet of the global planner: rattle_planner/GlobalPlanner.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_planner/global_planner_ros.h"
#include "rattle_ros/nodelet_host.h"

RATTLE_NODELET(rattle_planner, GlobalPlannerNodelet, GlobalPlannerRos, "rattle_planner/GlobalPlanner", false,
               kGlobalPlannerInitFailed)
