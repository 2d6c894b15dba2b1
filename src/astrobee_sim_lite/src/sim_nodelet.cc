// The simulator nodelet. A bad scenario is fatal: logged, reported on diagnostics and, unless ~shutdown_on_error is
// false, the manager shuts down.
#include <pluginlib/class_list_macros.hpp>

#include "astrobee_sim_lite/sim_ros.h"
#include "rattle_ros/nodelet_host.h"

RATTLE_NODELET(astrobee_sim_lite, SimNodelet, SimRos, "astrobee_sim_lite", true, kSimInitFailed)
