// FSW stand-ins below RATTLE: FAM, FSW's controller, choreographer. A bad configuration shuts the manager
// down unless ~shutdown_on_error is false.
#include <pluginlib/class_list_macros.hpp>

#include "astrobee_sim_lite/choreographer_ros.h"
#include "astrobee_sim_lite/ctl_ros.h"
#include "astrobee_sim_lite/fam_ros.h"
#include "rattle_ros/nodelet_host.h"

RATTLE_NODELET(astrobee_sim_lite, FamNodelet, FamRos, "fam", true, kFamStandInInitFailed)
RATTLE_NODELET(astrobee_sim_lite, CtlNodelet, CtlRos, "ctl", true, kCtlStandInInitFailed)
RATTLE_NODELET(astrobee_sim_lite, ChoreographerNodelet, ChoreographerRos, "choreographer", true,
               kChoreographerStandInInitFailed)
