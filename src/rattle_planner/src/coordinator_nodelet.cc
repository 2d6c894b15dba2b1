// Nodelet wrapper of the coordinator: rattle_planner/Coordinator.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>
#include <string>

#include "rattle_planner/coordinator_ros.h"

namespace rattle_planner {

class CoordinatorNodelet final : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros_ = std::make_unique<CoordinatorRos>();
    std::string error;
    if (!ros_->Initialize(getNodeHandle(), getPrivateNodeHandle(), &error)) {
      NODELET_ERROR_STREAM("rattle_planner/Coordinator: configuration error: " << error);
    }
  }
  std::unique_ptr<CoordinatorRos> ros_;
};

}  // namespace rattle_planner

PLUGINLIB_EXPORT_CLASS(rattle_planner::CoordinatorNodelet, nodelet::Nodelet)
