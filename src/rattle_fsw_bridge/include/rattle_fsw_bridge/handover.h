#pragma once
// Who commands Astrobee's FAM: FSW's own controller (gnc/ctl) or RATTLE's. The sequence, driven by
// events from the ROS layer and by time (ROS time: sim time in the simulator, wall time on the robot):
//
//   WAITING_FOR_FSW --flight mode, inertia, PMC state or telemetry heard--> (impellers off?) SETTING_FLIGHT_MODE
//     --flight mode with speed > 0--> SPINNING_UP --every PMC at the flight mode's speed--> WAITING_FOR_RATTLE
//     --heartbeat of RATTLE's controller--> DISABLING_FSW_CTL --gnc/ctl/enable false done-->
//   RATTLE_IN_CONTROL --finished | fault | stale commands | PMCs spinning down | impellers off |
//                       FSW's mobility acting (a STOP) | shutdown--> FSW_IN_CONTROL
//
// The PMCs are at speed when (FSW's hw/pmc/state is published on change and, in FSW's current
// pmc_actuator nodelet, not latched: a robot already hovering sends none) any of: a READY after the
// flight mode's change; the telemetry reading the flight mode's speed in the real PMC's counts, steadily
// for telemetry_steady; the PMC commands carrying the flight mode's speed for as long as FSW's ramp needs
// from rest, with no state saying otherwise.
//
// FSW's older controller (ctl.cc) re-enables itself on every flight mode; its current one (ctl_ros.cc)
// does not. While RATTLE is in control a new flight mode is answered by disabling FSW's controller
// again, after redisable_grace: FSW's choreographer republishes the flight mode on a STOP before it
// enters STOPPING, and a STOP must find FSW's controller enabled (FSW_IN_CONTROL), never re-disabled.
// FSW_IN_CONTROL is final: FSW's controller, enabled again, holds the robot where it is. Service calls are
// retried every retry_period until they succeed. ROS-free.

#include <cstdint>
#include <limits>
#include <string>

#include "rattle_core/settings_table.h"

namespace rattle_fsw_bridge {

enum class HandoverPhase : std::uint8_t {
  kWaitingForFsw = 0,
  kSettingFlightMode = 1,
  kSpinningUp = 2,
  kWaitingForRattle = 3,
  kDisablingFswCtl = 4,
  kRattleInControl = 5,
  kFswInControl = 6,
};
const char* HandoverPhaseName(HandoverPhase phase);

struct HandoverSettings {
  std::string flight_mode = "nominal";  // asked for when the flight mode has the impellers off
  bool set_flight_mode = true;          // false: wait for the operator to set one (as on the robot)
  // RATTLE's gnc/ctl/command older than this while in control -> hand back [s]: with the wall-time confirmation
  // and the timer's period, FSW's controller then commands before FSW's PMC watchdog (0.32 s) shuts the PMCs
  // down (at 0.3 s a killed LLP manager was detected at 0.34 s: the impellers spun down, the robot drifted).
  double command_timeout = 0.2;
  // ... and for the first command after the grant [s]. No longer than FSW's PMC watchdog (0.32 s): without
  // a command the PMCs shut down and lose the 12.5 s spin-up.
  double first_command_timeout = 0.3;
  // ... and stale on every check over at least this much wall time [s wall]: a process the machine
  // descheduled wakes with its timer's callback ahead of the commands waiting in its socket, and at
  // real_time_factor 5 a 64 ms stall looked like 0.32 s without commands (a campaign run handed back
  // to FSW). A controller that stopped stays stale; 0 judges on sim time alone.
  double stale_confirm_wall = 0.05;
  double retry_period = 1.0;                  // a failed service call is retried this often [s]
  std::string rattle_controller = "control";  // heartbeat node name of RATTLE's controller
  // RATTLE's MLP-side mission node: its heartbeat missing for longer than planner_heartbeat_timeout (wall
  // time, as heartbeats are; FSW's sys_monitor allows 1.1 s, a loaded 2-core machine more) while RATTLE
  // is in control hands back: RATTLE's controller alone would fly out its last plan and hold there,
  // with no one to replan or end the mission. 0 disables the watch.
  std::string rattle_planner = "coordinator";
  double planner_heartbeat_timeout = 3.0;  // [s wall]
  // PMCs at speed from telemetry: within arrive_tolerance of the flight mode's speed for telemetry_steady
  // [rad/s, s]; once in control, below it by depart_tolerance: spinning down (FSW's pmc_actuator.config
  // arrive_tol_rads_per_sec 10 and depart_tol_rads_per_sec 30).
  double arrive_tolerance = 10.0;
  double depart_tolerance = 30.0;
  double telemetry_steady = 1.0;
  // From PMC commands alone: the flight mode's speed commanded for speed / impeller_ramp_rate + this [s]
  // (FSW's PMC ramps 200 rpm/s, gnc/pmc/src/pmc_sim.cc).
  double impeller_ramp_rate = 200.0 * 2.0 * 3.14159265358979323846 / 60.0;  // [rad/s^2]
  double command_spinup_margin = 2.0;
  double redisable_grace = 0.25;  // a flight mode in control -> FSW's controller disabled again after [s]
  void Validate() const;          // throws rattle::SettingsError naming the field
};

// The keys of HandoverSettings (the names of its fields).
void DescribeHandoverSettings(HandoverSettings* s, rattle::SettingsTable* table);

// What the ROS layer must do now.
enum class HandoverAction { kNone, kSetFlightMode, kDisableFswCtl, kEnableFswCtl };

class Handover {
 public:
  explicit Handover(const HandoverSettings& settings);  // throws rattle::SettingsError

  // Events. `t` is the current ROS time [s].
  void OnFlightMode(double t, int speed_gain, const std::string& name);
  void OnInertia(double t);
  // hw/pmc/state: every PMC READY, or any ramping.
  void OnPmcStates(double t, bool all_ready, bool any_ramping = false);
  // hw/pmc/telemetry: each PMC's motor_speed read as the real PMC's counts [rad/s] (NaN: none). FSW's
  // Gazebo plugin's rpm (0 at flight speeds) never reads steadily at a flight speed, so it never counts.
  void OnPmcSpeeds(double t, double speed0, double speed1);
  // hw/pmc/command: the impeller speed commanded [rad/s] (the lower of the two PMCs').
  void OnPmcCommandSpeed(double t, double speed);
  // mob/state (ff_msgs/MotionState::state) of FSW's choreographer.
  void OnMobilityState(double t, int state);
  void OnControllerHeartbeat(double t, bool has_faults, const std::string& fault_message);
  void OnRattleCommand(double t);
  void OnPlannerHeartbeat(double wall);  // a heartbeat of settings.rattle_planner, at monotonic wall time
  void OnRattleFinished(double t, bool fault, const std::string& reason);  // coordinator DONE / FAULT
  void OnShutdown(double t);
  // Outcome of the service call the last action asked for.
  void OnFlightModeRequest(double t, bool ok, const std::string& message);
  void OnFswCtlRequest(double t, bool enable, bool ok, const std::string& message);

  // Time limits; returns the action due now (service calls are repeated every retry_period until
  // their result is reported). `wall` is a monotonic wall clock [s] for stale_confirm_wall (NaN: sim
  // time alone).
  HandoverAction Update(double t, double wall = std::numeric_limits<double>::quiet_NaN());

  HandoverPhase phase() const { return phase_; }
  bool rattle_in_control() const { return phase_ == HandoverPhase::kRattleInControl; }
  const std::string& reason() const { return reason_; }
  // True once after every phase or reason change (the ROS layer then publishes).
  bool TakeChanged();
  std::uint32_t handbacks() const { return handbacks_; }
  // Handed back for anything but RATTLE finishing normally (a fault, stale commands, impellers off, shutdown).
  bool handed_back_on_fault() const { return handbacks_ > 0 && handback_fault_; }
  std::uint32_t redisables() const { return redisables_; }
  // Sim/ROS time of the last hand-back (< 0 before any) and of the last RATTLE command before it.
  double handback_time() const { return handback_t_; }
  double last_command_time() const { return last_command_t_; }

 private:
  void Enter(HandoverPhase phase, const std::string& reason);
  void HandBack(double t, const std::string& reason, bool fault = true);
  bool Due(double t) const { return last_request_t_ < 0.0 || t - last_request_t_ >= settings_.retry_period; }
  double ModeSpeed() const;  // the flight mode's impeller speed [rad/s]
  // RATTLE in control, or being given it (FSW's controller being disabled).
  bool InControl() const {
    return phase_ == HandoverPhase::kRattleInControl || phase_ == HandoverPhase::kDisablingFswCtl;
  }
  // Why the PMCs leaving their speed hands back: RATTLE's commands stale (the PMC watchdog's cause) or not.
  std::string PmcDepartReason(double t, const std::string& what) const;
  void SetReady(bool ready, const std::string& how);

  HandoverSettings settings_;
  HandoverPhase phase_ = HandoverPhase::kWaitingForFsw;
  std::string reason_ = "waiting for mob/flight_mode, mob/inertia and the PMCs (state, telemetry or commands)";
  bool changed_ = true;
  bool heard_mode_ = false, heard_inertia_ = false, heard_pmc_ = false;
  int speed_gain_ = 0;
  bool pmc_ready_ = false;
  std::string ready_how_;               // what showed the PMCs at speed
  int ready_gain_ = -1;                 // the speed gain they were at speed for
  double steady_since_ = -1.0;          // telemetry at the mode's speed since (< 0: not)
  bool counts_confirmed_ = false;       // the telemetry has read steadily at a flight speed in counts
  double commanded_since_ = -1.0;       // PMC commands at the mode's speed since (< 0: not)
  bool ramping_since_command_ = false;  // a ramping state heard since commanded_since_
  int mobility_state_ = -1;             // mob/state (< 0: none heard)
  double redisable_due_ = -1.0;         // FSW's controller to be disabled again from this time
  bool controller_alive_ = false;
  bool pending_disable_ = false;   // FSW's controller to be disabled again (flight-mode change)
  bool enable_confirmed_ = false;  // after a hand-back: FSW's controller confirmed enabled
  double last_request_t_ = -1.0;   // last service call asked for
  double granted_t_ = -1.0, last_command_t_ = -1.0, handback_t_ = -1.0;
  bool commanded_since_grant_ = false;
  bool stale_seen_ = false;  // the command stream was found stale by a check ...
  double stale_wall_ = 0.0;  // ... first at this wall time, and no command since
  bool handback_fault_ = false;
  double planner_heartbeat_wall_ = -1.0;  // last heartbeat of rattle_planner (< 0: none yet)
  double granted_wall_ = -1.0;            // wall time of the first check after the grant (< 0: not yet)
  std::uint32_t handbacks_ = 0, redisables_ = 0;
};

}  // namespace rattle_fsw_bridge
