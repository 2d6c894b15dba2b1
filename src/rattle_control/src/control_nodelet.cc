// The tube MPC controller nodelet. A bad configuration is logged and reported on diagnostics.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_control/control_ros.h"
#include "rattle_core/nodelet_host.h"

namespace rattle_control {

class ControlNodelet final : public rattle::NodeletHost<ControlRos> {
 public:
  ControlNodelet() : NodeletHost("rattle_control") {}
};

}  // namespace rattle_control

PLUGINLIB_EXPORT_CLASS(rattle_control::ControlNodelet, nodelet::Nodelet)
