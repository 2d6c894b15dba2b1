// Nodelet of the information-aware local planner: rattle_planner/LocalPlanner.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_planner/local_planner_ros.h"
#include "rattle_core/nodelet_host.h"

namespace rattle_planner {

class LocalPlannerNodelet final : public rattle::NodeletHost<LocalPlannerRos> {
 public:
  LocalPlannerNodelet() : NodeletHost("rattle_planner/LocalPlanner") {}
};

}  // namespace rattle_planner

PLUGINLIB_EXPORT_CLASS(rattle_planner::LocalPlannerNodelet, nodelet::Nodelet)
