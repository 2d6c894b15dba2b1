#pragma once
// RATTLE's entries in FSW's fault table (ids in the 200s, clear of FSW's, astrobee/config/faults.config
// and management/fault_table.config): what each RATTLE node raises in its ff_msgs/Heartbeat. The same
// table in FSW's Lua format is in the README ("Porting into the Astrobee FSW"). ROS-free.

#include <cstdint>

namespace rattle {
namespace faults {

// Raised by every RATTLE nodelet (rattle_core/nodelet_host.h) when it cannot start.
// key INITIALIZATION_FAILED: a configuration error (the message names it).
constexpr std::uint32_t kInitializationFailed = 200;
// Inputs that stopped arriving while the node needs them.
constexpr std::uint32_t kEstimatorStarved = 201;      // rattle_estimator: no gnc/ekf or no applied wrench for too long
constexpr std::uint32_t kControlStarved = 202;        // rattle_control: gnc/ekf stale while commanding
// Solvers that keep failing.
constexpr std::uint32_t kLocalPlannerFailing = 203;   // local planner: consecutive solver failures (fallbacks)
constexpr std::uint32_t kGlobalPlannerFailed = 204;   // rattle_global_planner: no plan within the limit
constexpr std::uint32_t kCoordinatorFault = 205;      // rattle_coordinator: the mission ended in FAULT
constexpr std::uint32_t kEstimateReset = 206;         // rattle_estimator: estimate infeasible, filter reset (warning)
// The bridge.
constexpr std::uint32_t kHandedBack = 207;            // rattle_fsw_bridge: control handed back to FSW's controller
constexpr std::uint32_t kInverseFamStarved = 208;     // rattle_fsw_bridge: PMC commands without flight mode / inertia

// FSW's key for an id (its fault tables index faults by key within a node).
const char* FaultKey(std::uint32_t id);

}  // namespace faults
}  // namespace rattle
