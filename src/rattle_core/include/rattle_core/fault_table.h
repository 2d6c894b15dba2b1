#pragma once
// RATTLE's entries in FSW's fault table (ids in the 200s, clear of FSW's, astrobee/config/faults.config
// and management/fault_table.config), each id raised by one node only: what each RATTLE node raises in its
// ff_msgs/Heartbeat. The same table in FSW's Lua formats is in rattle_fsw_bridge/config/ (faults.config and
// fault_table.config entries), checked against the sys_monitor stand-in. ROS-free.

#include <cstdint>

namespace rattle {
namespace faults {

// INITIALIZATION_FAILED, raised by a nodelet (rattle_ros/nodelet_host.h) when it cannot start: a
// configuration error (the message names it). One id per node: FSW's sys_monitor keeps the first entry of
// an id (management/sys_monitor/src/sys_monitor.cc, all_faults_.emplace), so a shared id would be reported
// against the wrong node.
constexpr std::uint32_t kEstimatorInitFailed = 210;
constexpr std::uint32_t kControlInitFailed = 211;
constexpr std::uint32_t kLocalPlannerInitFailed = 212;
constexpr std::uint32_t kGlobalPlannerInitFailed = 213;
constexpr std::uint32_t kCoordinatorInitFailed = 214;
constexpr std::uint32_t kHandoverInitFailed = 215;
constexpr std::uint32_t kInverseFamInitFailed = 216;
constexpr std::uint32_t kInertiaRelayInitFailed = 217;
// The simulator's nodelets (never in an FSW fault table; their own ids all the same).
constexpr std::uint32_t kSimInitFailed = 290;
constexpr std::uint32_t kVizInitFailed = 291;
constexpr std::uint32_t kFamStandInInitFailed = 292;
constexpr std::uint32_t kCtlStandInInitFailed = 293;
constexpr std::uint32_t kChoreographerStandInInitFailed = 294;
constexpr std::uint32_t kScriptedWrenchInitFailed = 295;
// Inputs that stopped arriving while the node needs them.
constexpr std::uint32_t kEstimatorStarved = 201;  // rattle_estimator: no gnc/ekf or no applied wrench for too long
constexpr std::uint32_t kControlStarved = 202;    // rattle_control: gnc/ekf stale while commanding
// Solvers that keep failing.
constexpr std::uint32_t kLocalPlannerFailing = 203;  // local planner: consecutive solver failures (fallbacks)
constexpr std::uint32_t kGlobalPlannerFailed = 204;  // rattle_global_planner: no plan within the limit
constexpr std::uint32_t kCoordinatorFault = 205;     // rattle_coordinator: the mission ended in FAULT
constexpr std::uint32_t kEstimateReset = 206;        // rattle_estimator: estimate infeasible, filter reset (warning)
// The bridge.
constexpr std::uint32_t kHandedBack = 207;         // rattle_fsw_bridge: control handed back to FSW's controller
constexpr std::uint32_t kInverseFamStarved = 208;  // rattle_fsw_bridge: PMC commands without flight mode / inertia

// FSW's key for an id (its fault tables index faults by key within a node).
const char* FaultKey(std::uint32_t id);

}  // namespace faults
}  // namespace rattle
