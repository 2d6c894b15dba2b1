// Nodelet wrapper of the information-aware local planner: rattle_planner/LocalPlanner.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>
#include <string>

#include "rattle_planner/local_planner_ros.h"

namespace rattle_planner {

class LocalPlannerNodelet final : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros_ = std::make_unique<LocalPlannerRos>();
    std::string error;
    if (!ros_->Initialize(getNodeHandle(), getPrivateNodeHandle(), &error)) {
      NODELET_ERROR_STREAM("rattle_planner/LocalPlanner: configuration error: " << error);
    }
  }
  std::unique_ptr<LocalPlannerRos> ros_;
};

}  // namespace rattle_planner

PLUGINLIB_EXPORT_CLASS(rattle_planner::LocalPlannerNodelet, nodelet::Nodelet)
