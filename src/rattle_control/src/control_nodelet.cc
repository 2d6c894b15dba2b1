// The tube MPC controller nodelet. A bad configuration is logged and reported on diagnostics.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "rattle_control/control_ros.h"

namespace rattle_control {

class ControlNodelet final : public nodelet::Nodelet {
 private:
  void onInit() override {
    std::string error;
    if (!node_.Initialize(getNodeHandle(), getPrivateNodeHandle(), &error)) {
      NODELET_FATAL_STREAM("rattle_control: " << error);
    }
  }
  ControlRos node_;
};

}  // namespace rattle_control

PLUGINLIB_EXPORT_CLASS(rattle_control::ControlNodelet, nodelet::Nodelet)
