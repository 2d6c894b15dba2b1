// Nodelet of the coordinator: rattle_planner/Coordinator.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_planner/coordinator_ros.h"
#include "rattle_core/nodelet_host.h"

namespace rattle_planner {

class CoordinatorNodelet final : public rattle::NodeletHost<CoordinatorRos> {
 public:
  CoordinatorNodelet() : NodeletHost("rattle_planner/Coordinator") {}
};

}  // namespace rattle_planner

PLUGINLIB_EXPORT_CLASS(rattle_planner::CoordinatorNodelet, nodelet::Nodelet)
