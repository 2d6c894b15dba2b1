// Scripted wrench commands on gnc/ctl/command (stands in for the controller); a bad ~segments shuts the manager down
// unless ~shutdown_on_error is false.
#include <pluginlib/class_list_macros.hpp>

#include "astrobee_sim_lite/scripted_wrench_ros.h"
#include "rattle_ros/nodelet_host.h"

RATTLE_NODELET(astrobee_sim_lite, ScriptedWrenchNodelet, ScriptedWrenchRos, "scripted_wrench", true,
               kScriptedWrenchInitFailed)
