// rviz markers and truth path for the simulator.
#include <pluginlib/class_list_macros.hpp>

#include "astrobee_sim_lite/viz_ros.h"
#include "rattle_core/nodelet_host.h"

namespace astrobee_sim_lite {

class VizNodelet final : public rattle::NodeletHost<VizRos> {
 public:
  VizNodelet() : NodeletHost("viz") {}
};

}  // namespace astrobee_sim_lite

PLUGINLIB_EXPORT_CLASS(astrobee_sim_lite::VizNodelet, nodelet::Nodelet)
