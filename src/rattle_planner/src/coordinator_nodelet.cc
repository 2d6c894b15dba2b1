// Nodelet of the coordinator: rattle_planner/Coordinator.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_core/nodelet_host.h"
#include "rattle_planner/coordinator_ros.h"

RATTLE_NODELET(rattle_planner, CoordinatorNodelet, CoordinatorRos, "rattle_planner/Coordinator", false,
               kCoordinatorInitFailed)
