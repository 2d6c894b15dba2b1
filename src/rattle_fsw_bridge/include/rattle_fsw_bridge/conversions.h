#pragma once
// Message <-> core conversions of the bridge, as free functions (one place).

#include <ff_hw_msgs/PmcCommand.h>
#include <ff_hw_msgs/PmcTelemetry.h>
#include <geometry_msgs/InertiaStamped.h>
#include <geometry_msgs/Wrench.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

#include "rattle_core/rigid_body_model.h"
#include "rattle_fsw_bridge/inverse_fam.h"

namespace rattle_fsw_bridge {

// hw/pmc/command -> NozzleCommand; false with a reason unless it has exactly two goals.
bool NozzleCommandFromMsg(const ff_hw_msgs::PmcCommand& msg, NozzleCommand* command, std::string* reason);
// hw/pmc/telemetry -> the measured impeller speeds (counts); false with a reason unless two statuses.
bool ImpellerCountsFromMsg(const ff_hw_msgs::PmcTelemetry& msg, std::array<std::uint8_t, rattle::fam::kModules>* counts,
                           std::string* reason);
// The `state` of a serialized ff_msgs/MotionState (mob/state), whatever the version of FSW's definition:
// the byte after the std_msgs/Header (FSW's versions number the states past HALTING differently, so their
// MD5 sums differ; the bridge subscribes to the bytes). False when the buffer is too short.
bool MotionStateFromBytes(const std::uint8_t* data, std::size_t size, int* state);
// [F; tau] -> geometry_msgs/Wrench.
void WrenchToMsg(const rattle::Input& wrench, geometry_msgs::Wrench* msg);
// mob/inertia's centre of mass.
Eigen::Vector3d CenterOfMassFromMsg(const geometry_msgs::InertiaStamped& msg);
// The inertia FSW is asked to fly with (mob/set_inertia): mass and principal inertia from RATTLE's
// estimate, the centre of mass (and frame) from the choreographer's current mob/inertia. False with a
// reason when the estimate is not finite or not physical.
bool MergeInertia(const geometry_msgs::InertiaStamped& estimate, const geometry_msgs::InertiaStamped& fsw,
                  geometry_msgs::InertiaStamped* merged, std::string* reason);

}  // namespace rattle_fsw_bridge
