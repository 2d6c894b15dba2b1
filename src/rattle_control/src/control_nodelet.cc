// The tube MPC controller nodelet. A bad configuration is logged and reported on diagnostics.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_control/control_ros.h"
#include "rattle_ros/nodelet_host.h"

RATTLE_NODELET(rattle_control, ControlNodelet, ControlRos, "rattle_control", false, kControlInitFailed)
