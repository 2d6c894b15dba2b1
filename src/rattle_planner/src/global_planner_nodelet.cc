// Nodelet of the global planner: rattle_planner/GlobalPlanner.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_planner/global_planner_ros.h"
#include "rattle_core/nodelet_host.h"

namespace rattle_planner {

class GlobalPlannerNodelet final : public rattle::NodeletHost<GlobalPlannerRos> {
 public:
  GlobalPlannerNodelet() : NodeletHost("rattle_planner/GlobalPlanner") {}
};

}  // namespace rattle_planner

PLUGINLIB_EXPORT_CLASS(rattle_planner::GlobalPlannerNodelet, nodelet::Nodelet)
