// Nodelet wrapper of the global planner: rattle_planner/GlobalPlanner.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>
#include <string>

#include "rattle_planner/global_planner_ros.h"

namespace rattle_planner {

class GlobalPlannerNodelet final : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros_ = std::make_unique<GlobalPlannerRos>();
    std::string error;
    if (!ros_->Initialize(getNodeHandle(), getPrivateNodeHandle(), &error)) {
      NODELET_ERROR_STREAM("rattle_planner/GlobalPlanner: configuration error: " << error);
    }
  }
  std::unique_ptr<GlobalPlannerRos> ros_;
};

}  // namespace rattle_planner

PLUGINLIB_EXPORT_CLASS(rattle_planner::GlobalPlannerNodelet, nodelet::Nodelet)
