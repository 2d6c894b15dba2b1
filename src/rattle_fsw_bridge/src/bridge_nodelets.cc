// The bridge's nodelets: InverseFam (hw/pmc/command -> rattle/applied_wrench), Handover (FSW's controller
// <-> RATTLE's, with the command watchdog) and InertiaRelay (mob/inertia_est -> mob/set_inertia on request).
#include <pluginlib/class_list_macros.hpp>

#include "rattle_fsw_bridge/handover_ros.h"
#include "rattle_fsw_bridge/inertia_relay_ros.h"
#include "rattle_fsw_bridge/inverse_fam_ros.h"
#include "rattle_ros/nodelet_host.h"

RATTLE_NODELET(rattle_fsw_bridge, InverseFamNodelet, InverseFamRos, "rattle_fsw_bridge/InverseFam", false,
               kInverseFamInitFailed)
RATTLE_NODELET(rattle_fsw_bridge, HandoverNodelet, HandoverRos, "rattle_fsw_bridge/Handover", false,
               kHandoverInitFailed)
RATTLE_NODELET(rattle_fsw_bridge, InertiaRelayNodelet, InertiaRelayRos, "rattle_fsw_bridge/InertiaRelay", false,
               kInertiaRelayInitFailed)
