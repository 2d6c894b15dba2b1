// Nodelet of the coordinator: rattle_planner/Coordinator.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_planner/coordinator_ros.h"
#include "rattle_ros/nodelet_host.h"

RATTLE_NODELET(rattle_planner, CoordinatorNodelet, CoordinatorRos, "rattle_planner/Coordinator", false,
               kCoordinatorInitFailed)
