#include "rattle_fsw_bridge/handover.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "rattle_core/fam_model.h"
#include "rattle_core/settings_error.h"

namespace rattle_fsw_bridge {

const char* HandoverPhaseName(HandoverPhase phase) {
  switch (phase) {
    case HandoverPhase::kWaitingForFsw:
      return "WAITING_FOR_FSW";
    case HandoverPhase::kSettingFlightMode:
      return "SETTING_FLIGHT_MODE";
    case HandoverPhase::kSpinningUp:
      return "SPINNING_UP";
    case HandoverPhase::kWaitingForRattle:
      return "WAITING_FOR_RATTLE";
    case HandoverPhase::kDisablingFswCtl:
      return "DISABLING_FSW_CTL";
    case HandoverPhase::kRattleInControl:
      return "RATTLE_IN_CONTROL";
    case HandoverPhase::kFswInControl:
      return "FSW_IN_CONTROL";
  }
  return "UNKNOWN";
}

void HandoverSettings::Validate() const {
  const auto positive = [](const char* key, double v) {
    if (!(std::isfinite(v) && v > 0.0)) throw rattle::SettingsError(key, "must be > 0, got " + std::to_string(v));
  };
  positive("command_timeout", command_timeout);
  positive("first_command_timeout", first_command_timeout);
  positive("retry_period", retry_period);
  if (!(std::isfinite(stale_confirm_wall) && stale_confirm_wall >= 0.0)) {
    throw rattle::SettingsError("stale_confirm_wall", "must be >= 0, got " + std::to_string(stale_confirm_wall));
  }
  if (flight_mode.empty()) throw rattle::SettingsError("flight_mode", "must name a flight mode");
  if (rattle_controller.empty()) throw rattle::SettingsError("rattle_controller", "must name RATTLE's controller node");
  if (!(std::isfinite(planner_heartbeat_timeout) && planner_heartbeat_timeout >= 0.0)) {
    throw rattle::SettingsError("planner_heartbeat_timeout",
                                "must be >= 0, got " + std::to_string(planner_heartbeat_timeout));
  }
  positive("arrive_tolerance", arrive_tolerance);
  positive("depart_tolerance", depart_tolerance);
  positive("telemetry_steady", telemetry_steady);
  positive("impeller_ramp_rate", impeller_ramp_rate);
  if (!(std::isfinite(command_spinup_margin) && command_spinup_margin >= 0.0)) {
    throw rattle::SettingsError("command_spinup_margin", "must be >= 0, got " + std::to_string(command_spinup_margin));
  }
  if (!(std::isfinite(redisable_grace) && redisable_grace >= 0.0)) {
    throw rattle::SettingsError("redisable_grace", "must be >= 0, got " + std::to_string(redisable_grace));
  }
  if (planner_heartbeat_timeout > 0.0 && rattle_planner.empty()) {
    throw rattle::SettingsError("rattle_planner", "must name RATTLE's coordinator node");
  }
}

void DescribeHandoverSettings(HandoverSettings* s, rattle::SettingsTable* table) {
  using rattle::Range;
  table->Add("flight_mode", &s->flight_mode);
  table->Add("set_flight_mode", &s->set_flight_mode);
  table->Add("command_timeout", &s->command_timeout, Range::Positive());
  table->Add("first_command_timeout", &s->first_command_timeout, Range::Positive());
  table->Add("retry_period", &s->retry_period, Range::Positive());
  table->Add("stale_confirm_wall", &s->stale_confirm_wall, Range::NonNegative());
  table->Add("rattle_controller", &s->rattle_controller);
  table->Add("rattle_planner", &s->rattle_planner);
  table->Add("planner_heartbeat_timeout", &s->planner_heartbeat_timeout, Range::NonNegative());
  table->Add("arrive_tolerance", &s->arrive_tolerance, Range::Positive());
  table->Add("depart_tolerance", &s->depart_tolerance, Range::Positive());
  table->Add("telemetry_steady", &s->telemetry_steady, Range::Positive());
  table->Add("impeller_ramp_rate", &s->impeller_ramp_rate, Range::Positive());
  table->Add("command_spinup_margin", &s->command_spinup_margin, Range::NonNegative());
  table->Add("redisable_grace", &s->redisable_grace, Range::NonNegative());
}

Handover::Handover(const HandoverSettings& settings) : settings_(settings) { settings_.Validate(); }

void Handover::Enter(HandoverPhase phase, const std::string& reason) {
  if (phase != phase_ || reason != reason_) changed_ = true;
  if (phase != phase_) last_request_t_ = -1.0;  // a new phase's service call is due at once
  phase_ = phase;
  reason_ = reason;
}

bool Handover::TakeChanged() {
  const bool c = changed_;
  changed_ = false;
  return c;
}

void Handover::HandBack(double t, const std::string& reason, bool fault) {
  if (phase_ == HandoverPhase::kFswInControl) return;
  ++handbacks_;
  handback_fault_ = fault;
  handback_t_ = t;
  enable_confirmed_ = false;
  Enter(HandoverPhase::kFswInControl, reason);
}

double Handover::ModeSpeed() const { return std::max(0.0, rattle::fam::ImpellerSpeed(speed_gain_)); }

void Handover::SetReady(bool ready, const std::string& how) {
  if (ready && !pmc_ready_) {
    ready_how_ = how;
    ready_gain_ = speed_gain_;
  }
  pmc_ready_ = ready;
}

void Handover::OnFlightMode(double t, int speed_gain, const std::string& name) {
  // A new impeller speed: what showed the old one no longer counts (hw/pmc/state is published on
  // change, so the READY for the new speed comes after the ramp).
  if (!heard_mode_ || speed_gain != speed_gain_) {
    pmc_ready_ = false;
    steady_since_ = commanded_since_ = -1.0;
  }
  heard_mode_ = true;
  speed_gain_ = speed_gain;
  if (InControl()) {
    if (speed_gain <= 0) {
      HandBack(t, "flight mode '" + name + "' has the impellers off");
      return;
    }
    // FSW's older controller re-enables itself on every flight mode: disable it again, unless FSW's
    // mobility turns out to be stopping (the choreographer republishes the mode first).
    pending_disable_ = true;
    redisable_due_ = t + settings_.redisable_grace;
    last_request_t_ = -1.0;  // due at redisable_due_, whatever the last call's retry period
  }
  if (phase_ == HandoverPhase::kSpinningUp && speed_gain <= 0) {
    Enter(HandoverPhase::kWaitingForFsw, "flight mode '" + name + "' has the impellers off");
  }
}

void Handover::OnInertia(double) { heard_inertia_ = true; }

void Handover::OnPmcStates(double t, bool all_ready, bool any_ramping) {
  heard_pmc_ = true;
  if (any_ramping) ramping_since_command_ = true;
  if (InControl() && any_ramping && speed_gain_ == ready_gain_) {
    // Nobody changed the speed: the impellers are leaving it (FSW's PMC watchdog shuts them down after
    // 0.32 s without a command).
    HandBack(t, PmcDepartReason(t, "the PMCs left READY at the flight mode's speed"));
    return;
  }
  if (all_ready && heard_mode_) {
    SetReady(true, "hw/pmc/state READY");
  } else if (!all_ready) {
    pmc_ready_ = false;
  }
}

void Handover::OnPmcSpeeds(double t, double speed0, double speed1) {
  heard_pmc_ = true;
  if (!heard_mode_ || !std::isfinite(speed0) || !std::isfinite(speed1)) {
    steady_since_ = -1.0;
    return;
  }
  const double target = ModeSpeed();
  const double off = std::max(std::abs(speed0 - target), std::abs(speed1 - target));
  // Read as counts, FSW's Gazebo rpm (0 at flight speeds) would look like impellers at rest: a departure
  // counts only once the readings have shown the real PMC's convention (steady at a flight speed).
  if (InControl() && counts_confirmed_ && speed_gain_ == ready_gain_ &&
      target - std::min(speed0, speed1) > settings_.depart_tolerance) {
    char buf[120];
    std::snprintf(buf, sizeof(buf), "the PMCs' impellers dropped to %.0f rad/s of the flight mode's %.0f",
                  std::min(speed0, speed1), target);
    HandBack(t, PmcDepartReason(t, buf));
    return;
  }
  if (target <= 0.0 || off > settings_.arrive_tolerance) {
    steady_since_ = -1.0;
    return;
  }
  if (steady_since_ < 0.0) steady_since_ = t;
  if (t - steady_since_ < settings_.telemetry_steady) return;
  counts_confirmed_ = true;  // a Gazebo rpm reading passes a flight speed's count within milliseconds
  SetReady(true, "hw/pmc/telemetry at the flight mode's speed");
}

std::string Handover::PmcDepartReason(double t, const std::string& what) const {
  const double since = commanded_since_grant_ ? t - last_command_t_ : t - granted_t_;
  if (since > settings_.command_timeout) {
    // The cause, and what it did: FSW's PMC watchdog stops the impellers 0.32 s after the last command.
    char buf[120];
    std::snprintf(buf, sizeof(buf), "RATTLE's gnc/ctl/command stale (%s %.2f s ago): ",
                  commanded_since_grant_ ? "last" : "none since the grant", since);
    return buf + what + " (FSW's PMC watchdog spins the impellers down)";
  }
  return what + " (impellers spinning down)";
}

void Handover::OnPmcCommandSpeed(double t, double speed) {
  heard_pmc_ = true;
  const double target = ModeSpeed();
  if (!heard_mode_ || target <= 0.0 || std::abs(speed - target) > settings_.arrive_tolerance) {
    commanded_since_ = -1.0;
    return;
  }
  if (commanded_since_ < 0.0) {
    commanded_since_ = t;
    ramping_since_command_ = false;
  }
  const double needed = target / settings_.impeller_ramp_rate + settings_.command_spinup_margin;
  if (!ramping_since_command_ && t - commanded_since_ >= needed) {
    SetReady(true, "hw/pmc/command at the flight mode's speed for the whole ramp");
  }
}

void Handover::OnMobilityState(double t, int state) {
  mobility_state_ = state;
  // ff_msgs/MotionState: INITIALIZING 0, IDLE 1, STOPPED 2 are at rest; from IDLING (3) on FSW's mobility
  // acts (STOPPING 4 on a STOP, then planning, controlling ...), in every version of the message.
  if (state < 3) return;
  if (InControl()) {
    const std::string name = state == 3   ? std::string("IDLING")
                             : state == 4 ? std::string("STOPPING")
                                          : "active (state " + std::to_string(state) + ")";
    pending_disable_ = false;
    HandBack(t, "FSW's mobility is " + name + ": FSW takes the robot (a stop from the operator or a fault response)");
  }
}

void Handover::OnControllerHeartbeat(double t, bool has_faults, const std::string& fault_message) {
  controller_alive_ = !has_faults;
  if (has_faults && InControl()) {
    HandBack(t, "RATTLE's controller faulted: " + fault_message);
  }
}

void Handover::OnRattleCommand(double t) {
  if (phase_ != HandoverPhase::kRattleInControl) return;
  last_command_t_ = t;
  commanded_since_grant_ = true;
  stale_seen_ = false;
}

void Handover::OnPlannerHeartbeat(double wall) { planner_heartbeat_wall_ = wall; }

void Handover::OnRattleFinished(double t, bool fault, const std::string& reason) {
  const std::string why = fault ? "RATTLE faulted: " + reason : "RATTLE finished: " + reason;
  if (InControl()) {
    HandBack(t, why, fault);
  } else if (phase_ != HandoverPhase::kFswInControl) {
    // Never handed over: FSW's controller still has the robot, and keeps it.
    Enter(HandoverPhase::kFswInControl, why + " (before the hand-over)");
    enable_confirmed_ = true;
  }
}

void Handover::OnShutdown(double t) { HandBack(t, "the bridge is shutting down"); }

void Handover::OnFlightModeRequest(double, bool ok, const std::string& message) {
  if (!ok && phase_ == HandoverPhase::kSettingFlightMode) {
    Enter(phase_, "setting flight mode '" + settings_.flight_mode + "' failed: " + message + " (retrying)");
  }
}

void Handover::OnFswCtlRequest(double t, bool enable, bool ok, const std::string& message) {
  // FSW answers a request for the state it is already in with success false, "Requested current state.":
  // the controller is then as asked.
  const bool as_asked = ok || message == "Requested current state.";
  if (enable) {
    if (as_asked && phase_ == HandoverPhase::kFswInControl) enable_confirmed_ = true;
    return;
  }
  if (!as_asked) {
    if (phase_ == HandoverPhase::kDisablingFswCtl) {
      Enter(phase_, "gnc/ctl/enable false failed: " + message + " (retrying)");
    }
    return;
  }
  if (phase_ == HandoverPhase::kDisablingFswCtl) {
    granted_t_ = t;
    granted_wall_ = -1.0;
    commanded_since_grant_ = false;
    Enter(HandoverPhase::kRattleInControl, "FSW's controller disabled; RATTLE commands the FAM");
  } else if (phase_ == HandoverPhase::kRattleInControl && pending_disable_) {
    pending_disable_ = false;
    ++redisables_;
  }
}

HandoverAction Handover::Update(double t, double wall) {
  switch (phase_) {
    case HandoverPhase::kWaitingForFsw:
      if (!(heard_mode_ && heard_inertia_ && heard_pmc_)) return HandoverAction::kNone;
      if (speed_gain_ > 0) {
        Enter(HandoverPhase::kSpinningUp, "waiting for every PMC to report READY");
      } else if (settings_.set_flight_mode) {
        Enter(HandoverPhase::kSettingFlightMode,
              "impellers off: asking for flight mode '" + settings_.flight_mode + "'");
      } else {
        Enter(HandoverPhase::kWaitingForFsw, "impellers off: waiting for a flight mode with speed > 0");
        return HandoverAction::kNone;
      }
      return Update(t, wall);
    case HandoverPhase::kSettingFlightMode:
      if (speed_gain_ > 0) {
        Enter(HandoverPhase::kSpinningUp, "waiting for every PMC to report READY");
        return Update(t, wall);
      }
      if (!Due(t)) return HandoverAction::kNone;
      last_request_t_ = t;
      return HandoverAction::kSetFlightMode;
    case HandoverPhase::kSpinningUp:
      if (!pmc_ready_) return HandoverAction::kNone;
      Enter(HandoverPhase::kWaitingForRattle,
            "PMCs at speed (" + ready_how_ + "); waiting for the heartbeat of '" + settings_.rattle_controller + "'");
      return Update(t, wall);
    case HandoverPhase::kWaitingForRattle:
      if (!controller_alive_) return HandoverAction::kNone;
      Enter(HandoverPhase::kDisablingFswCtl, "disabling FSW's controller (gnc/ctl/enable false)");
      return Update(t, wall);
    case HandoverPhase::kDisablingFswCtl:
      if (!Due(t)) return HandoverAction::kNone;
      last_request_t_ = t;
      return HandoverAction::kDisableFswCtl;
    case HandoverPhase::kRattleInControl: {
      if (settings_.planner_heartbeat_timeout > 0.0 && std::isfinite(wall)) {
        if (granted_wall_ < 0.0) granted_wall_ = wall;
        const double heard = std::max(granted_wall_, planner_heartbeat_wall_);
        if (wall - heard > settings_.planner_heartbeat_timeout) {
          char buf[160];
          std::snprintf(buf, sizeof(buf), "heartbeat of RATTLE's '%s' lost (none for %.1f s wall)",
                        settings_.rattle_planner.c_str(), wall - heard);
          HandBack(t, buf);
          return Update(t, wall);
        }
      }
      const double since = commanded_since_grant_ ? t - last_command_t_ : t - granted_t_;
      const double limit = commanded_since_grant_ ? settings_.command_timeout : settings_.first_command_timeout;
      if (since > limit && std::isfinite(wall) && settings_.stale_confirm_wall > 0.0) {
        if (!stale_seen_) {
          stale_seen_ = true;
          stale_wall_ = wall;
        }
        if (wall - stale_wall_ < settings_.stale_confirm_wall) return HandoverAction::kNone;
      }
      if (since > limit) {
        char buf[160];
        std::snprintf(buf, sizeof(buf), "RATTLE's gnc/ctl/command stale (%s %.2f s ago)",
                      commanded_since_grant_ ? "last" : "none since the grant", since);
        HandBack(t, buf);
        return Update(t, wall);
      }
      if (!pending_disable_ || t < redisable_due_ || !Due(t)) return HandoverAction::kNone;
      last_request_t_ = t;
      return HandoverAction::kDisableFswCtl;
    }
    case HandoverPhase::kFswInControl:
      if (enable_confirmed_ || !Due(t)) return HandoverAction::kNone;
      last_request_t_ = t;
      return HandoverAction::kEnableFswCtl;
  }
  return HandoverAction::kNone;
}

}  // namespace rattle_fsw_bridge
