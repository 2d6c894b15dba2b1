// Scripted wrench commands on gnc/ctl/command (stands in for the controller); a bad ~segments shuts the manager down unless ~shutdown_on_error is false.
#include <pluginlib/class_list_macros.hpp>

#include "astrobee_sim_lite/scripted_wrench_ros.h"
#include "rattle_core/nodelet_host.h"

namespace astrobee_sim_lite {

class ScriptedWrenchNodelet final : public rattle::NodeletHost<ScriptedWrenchRos> {
 public:
  ScriptedWrenchNodelet() : NodeletHost("scripted_wrench", true) {}
};

}  // namespace astrobee_sim_lite

PLUGINLIB_EXPORT_CLASS(astrobee_sim_lite::ScriptedWrenchNodelet, nodelet::Nodelet)
