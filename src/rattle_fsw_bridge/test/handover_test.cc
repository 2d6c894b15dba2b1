// The hand-over state machine, event by event (ROS-free).
#include "rattle_fsw_bridge/handover.h"

#include <gtest/gtest.h>

#include "rattle_core/settings_error.h"

namespace rattle_fsw_bridge {
namespace {

// Drives FSW to "impellers on, PMCs ready, RATTLE's controller alive" and RATTLE into control.
HandoverPhase GrantControl(Handover* h, double* t) {
  h->OnFlightMode(*t, 0, "off");
  h->OnInertia(*t);
  h->OnPmcStates(*t, false);
  EXPECT_EQ(h->Update(*t), HandoverAction::kSetFlightMode);
  EXPECT_EQ(h->phase(), HandoverPhase::kSettingFlightMode);
  h->OnFlightModeRequest(*t, true, "");
  EXPECT_EQ(h->Update(*t += 0.05), HandoverAction::kNone);  // retried only after retry_period
  h->OnFlightMode(*t += 0.1, 2, "nominal");
  EXPECT_EQ(h->Update(*t), HandoverAction::kNone);
  EXPECT_EQ(h->phase(), HandoverPhase::kSpinningUp);
  h->OnPmcStates(*t += 12.5, true);
  EXPECT_EQ(h->Update(*t), HandoverAction::kNone);
  EXPECT_EQ(h->phase(), HandoverPhase::kWaitingForRattle);
  h->OnControllerHeartbeat(*t, false, "");
  EXPECT_EQ(h->Update(*t), HandoverAction::kDisableFswCtl);
  EXPECT_FALSE(h->rattle_in_control());
  h->OnFswCtlRequest(*t, false, true, "Onboard controller disabled.");
  return h->phase();
}

TEST(Handover, SpinsUpThenHandsOver) {
  Handover h{HandoverSettings()};
  double t = 1.0;
  EXPECT_EQ(GrantControl(&h, &t), HandoverPhase::kRattleInControl);
  EXPECT_TRUE(h.rattle_in_control());
  EXPECT_TRUE(h.TakeChanged());
  EXPECT_FALSE(h.TakeChanged());
}

TEST(Handover, ReadyAtTheOldSpeedDoesNotCount) {
  // hw/pmc/state says READY (at rest, impellers off) and only changes after the new flight mode's ramp
  // has started: that READY must not hand over a robot whose impellers are still spinning up.
  Handover h{HandoverSettings()};
  h.OnFlightMode(0.0, 0, "off");
  h.OnInertia(0.0);
  h.OnPmcStates(0.02, true);
  h.OnControllerHeartbeat(0.03, false, "");
  EXPECT_EQ(h.Update(0.05), HandoverAction::kSetFlightMode);
  h.OnFlightMode(0.08, 2, "nominal");
  EXPECT_EQ(h.Update(0.1), HandoverAction::kNone);
  EXPECT_EQ(h.phase(), HandoverPhase::kSpinningUp);
  h.OnPmcStates(0.11, false);  // RAMPING_UP
  EXPECT_EQ(h.Update(5.0), HandoverAction::kNone);
  EXPECT_EQ(h.phase(), HandoverPhase::kSpinningUp);
  h.OnPmcStates(12.1, true);
  EXPECT_EQ(h.Update(12.1), HandoverAction::kDisableFswCtl);
}

TEST(Handover, WaitsForTheOperatorWhenNotAllowedToSetTheFlightMode) {
  HandoverSettings s;
  s.set_flight_mode = false;
  Handover h(s);
  h.OnFlightMode(0.0, 0, "off");
  h.OnInertia(0.0);
  h.OnPmcStates(0.0, false);
  for (double t = 0.0; t < 10.0; t += 0.5) EXPECT_EQ(h.Update(t), HandoverAction::kNone);
  EXPECT_EQ(h.phase(), HandoverPhase::kWaitingForFsw);
  h.OnFlightMode(10.0, 2, "nominal");
  h.Update(10.0);
  EXPECT_EQ(h.phase(), HandoverPhase::kSpinningUp);
}

// A process woken after the machine descheduled it runs its watchdog before the commands waiting in its
// socket: stale by sim time on that check, fresh again a moment later. Only a stream stale on every
// check over stale_confirm_wall of wall time hands back.
TEST(Handover, StaleOnlyWhenStaleOverTheWallConfirmation) {
  HandoverSettings s;
  Handover h(s);
  double t = 0.0, wall = 100.0;
  ASSERT_EQ(GrantControl(&h, &t), HandoverPhase::kRattleInControl);
  h.OnRattleCommand(t += 0.016);
  EXPECT_EQ(h.Update(t, wall), HandoverAction::kNone);
  // The stall: 0.32 s of sim time in 64 ms of wall; the first check after it finds no command ...
  t += 0.32;
  wall += 0.064;
  h.Update(t, wall);
  EXPECT_TRUE(h.rattle_in_control());
  // ... and the commands queued meanwhile arrive 1 ms of wall later.
  h.OnRattleCommand(t);
  h.Update(t + 0.02, wall + 0.001);
  EXPECT_TRUE(h.rattle_in_control());
  // A controller that stopped: stale on every check for stale_confirm_wall, then handed back.
  const double last_wall = wall;
  while (h.rattle_in_control()) {
    t += 0.02;
    wall += 0.004;  // real_time_factor 5
    h.Update(t, wall);
    ASSERT_LT(wall - last_wall, s.command_timeout / 5.0 + s.stale_confirm_wall + 0.01);
  }
  EXPECT_NE(h.reason().find("stale"), std::string::npos) << h.reason();
  EXPECT_GE(wall - last_wall, s.stale_confirm_wall);
}

TEST(Handover, StaleCommandsHandBackWithinTheTimeout) {
  HandoverSettings s;
  Handover h(s);
  double t = 0.0;
  ASSERT_EQ(GrantControl(&h, &t), HandoverPhase::kRattleInControl);
  for (int i = 0; i < 100; ++i) {
    h.OnRattleCommand(t += 0.016);
    EXPECT_EQ(h.Update(t), HandoverAction::kNone);
  }
  const double last = t;
  while (h.rattle_in_control()) {
    t += 0.05;
    h.Update(t);
    ASSERT_LT(t - last, s.command_timeout + 0.06);
  }
  EXPECT_EQ(h.phase(), HandoverPhase::kFswInControl);
  EXPECT_TRUE(h.handed_back_on_fault());
  EXPECT_NE(h.reason().find("stale"), std::string::npos) << h.reason();
  // FSW's controller is enabled, retried until confirmed, then nothing more.
  EXPECT_EQ(h.Update(t), HandoverAction::kNone);  // asked at the hand-back's own Update
  EXPECT_EQ(h.Update(t += s.retry_period), HandoverAction::kEnableFswCtl);
  h.OnFswCtlRequest(t, true, true, "Onboard controller enabled.");
  EXPECT_EQ(h.Update(t += s.retry_period), HandoverAction::kNone);
  // Commands from anyone after the hand-back do not bring RATTLE back.
  h.OnRattleCommand(t);
  EXPECT_FALSE(h.rattle_in_control());
}

TEST(Handover, NoFirstCommandHandsBack) {
  HandoverSettings s;
  Handover h(s);
  double t = 0.0;
  ASSERT_EQ(GrantControl(&h, &t), HandoverPhase::kRattleInControl);
  h.Update(t + 0.5 * s.first_command_timeout);
  EXPECT_TRUE(h.rattle_in_control());
  h.Update(t + 1.01 * s.first_command_timeout);
  EXPECT_FALSE(h.rattle_in_control());
}

TEST(Handover, FlightModeChangeRedisablesFswController) {
  Handover h{HandoverSettings()};
  double t = 0.0;
  ASSERT_EQ(GrantControl(&h, &t), HandoverPhase::kRattleInControl);
  h.OnRattleCommand(t);
  h.OnFlightMode(t, 1, "quiet");
  // Not at once: a STOP republishes the flight mode just before FSW's mobility enters STOPPING.
  EXPECT_EQ(h.Update(t + 0.2), HandoverAction::kNone);
  h.OnRattleCommand(t += 0.26);
  EXPECT_EQ(h.Update(t), HandoverAction::kDisableFswCtl);
  h.OnFswCtlRequest(t, false, true, "Onboard controller disabled.");
  EXPECT_EQ(h.redisables(), 1u);
  EXPECT_TRUE(h.rattle_in_control());
  h.OnRattleCommand(t += 0.016);
  EXPECT_EQ(h.Update(t), HandoverAction::kNone);
  // The impellers switched off: nothing can fly, FSW takes it back.
  h.OnFlightMode(t, 0, "off");
  EXPECT_FALSE(h.rattle_in_control());
  EXPECT_TRUE(h.handed_back_on_fault());
}

// FSW already flying (nominal, PMCs ready), RATTLE's controller alive: the bridge asks to disable FSW's.
void ReadyToDisable(Handover* h, double t) {
  h->OnFlightMode(t, 2, "nominal");
  h->OnInertia(t);
  h->OnPmcStates(t, true);
  h->OnControllerHeartbeat(t, false, "");
  EXPECT_EQ(h->Update(t), HandoverAction::kDisableFswCtl);
}

TEST(Handover, AlreadyDisabledCountsAsDisabled) {
  Handover h{HandoverSettings()};
  double t = 0.0;
  ReadyToDisable(&h, t);
  h.OnFswCtlRequest(t, false, false, "Requested current state.");
  EXPECT_TRUE(h.rattle_in_control());
}

TEST(Handover, FailedDisableIsRetried) {
  HandoverSettings s;
  Handover h(s);
  double t = 0.0;
  ReadyToDisable(&h, t);
  h.OnFswCtlRequest(t, false, false, "gnc/ctl/enable not available");
  EXPECT_FALSE(h.rattle_in_control());
  EXPECT_EQ(h.Update(t + 0.5 * s.retry_period), HandoverAction::kNone);
  EXPECT_EQ(h.Update(t + s.retry_period), HandoverAction::kDisableFswCtl);
}

TEST(Handover, NormalFinishHandsBackWithoutFault) {
  Handover h{HandoverSettings()};
  double t = 0.0;
  ASSERT_EQ(GrantControl(&h, &t), HandoverPhase::kRattleInControl);
  h.OnRattleCommand(t);
  h.OnRattleFinished(t, false, "goal reached");
  EXPECT_EQ(h.phase(), HandoverPhase::kFswInControl);
  EXPECT_EQ(h.handbacks(), 1u);
  EXPECT_FALSE(h.handed_back_on_fault());
  EXPECT_EQ(h.Update(t), HandoverAction::kEnableFswCtl);
}

TEST(Handover, ControllerFaultHandsBack) {
  Handover h{HandoverSettings()};
  double t = 0.0;
  ASSERT_EQ(GrantControl(&h, &t), HandoverPhase::kRattleInControl);
  h.OnControllerHeartbeat(t, true, "gnc/ekf stale");
  EXPECT_FALSE(h.rattle_in_control());
  EXPECT_NE(h.reason().find("gnc/ekf stale"), std::string::npos);
}

// The MLP-like manager killed: RATTLE's controller keeps commanding (its last plan, then holding), so
// only the coordinator's missing heartbeat shows that no one plans or ends the mission any more.
TEST(Handover, LostPlannerHeartbeatHandsBack) {
  HandoverSettings settings;
  ASSERT_EQ(settings.rattle_planner, "coordinator");
  ASSERT_DOUBLE_EQ(settings.planner_heartbeat_timeout, 3.0);
  Handover h{settings};
  double t = 0.0;
  ASSERT_EQ(GrantControl(&h, &t), HandoverPhase::kRattleInControl);
  double wall = 100.0, last = 0.0;
  for (int k = 0; k < 10; ++k) {  // heartbeats at 1 Hz, commands at 62.5 Hz: stays in control
    h.OnPlannerHeartbeat(last = wall);
    for (int i = 0; i < 62; ++i) {
      h.OnRattleCommand(t += 0.016);
      EXPECT_EQ(h.Update(t, wall += 0.016), HandoverAction::kNone);
    }
  }
  EXPECT_TRUE(h.rattle_in_control());
  while (h.rattle_in_control() && wall < last + 10.0) {  // heartbeats stop, commands go on
    h.OnRattleCommand(t += 0.016);
    h.Update(t, wall += 0.016);
  }
  EXPECT_FALSE(h.rattle_in_control());
  EXPECT_NEAR(wall - last, 3.0, 0.02);
  EXPECT_TRUE(h.handed_back_on_fault());
  EXPECT_NE(h.reason().find("heartbeat of RATTLE's 'coordinator' lost"), std::string::npos) << h.reason();

  // A coordinator never heard of since the grant counts from the grant; 0 disables the watch.
  settings.planner_heartbeat_timeout = 0.0;
  Handover off{settings};
  t = 0.0;
  ASSERT_EQ(GrantControl(&off, &t), HandoverPhase::kRattleInControl);
  for (wall = 0.0; wall < 20.0; wall += 0.016) {
    off.OnRattleCommand(t += 0.016);
    off.Update(t, wall);
  }
  EXPECT_TRUE(off.rattle_in_control());
  settings.planner_heartbeat_timeout = -1.0;
  EXPECT_THROW(Handover{settings}, rattle::SettingsError);
}

TEST(Handover, FinishedBeforeHandoverLeavesFswInControl) {
  Handover h{HandoverSettings()};
  h.OnRattleFinished(1.0, true, "global planning failed");
  EXPECT_EQ(h.phase(), HandoverPhase::kFswInControl);
  EXPECT_EQ(h.handbacks(), 0u);
  EXPECT_EQ(h.Update(2.0), HandoverAction::kNone);  // FSW's controller was never disabled
  h.OnControllerHeartbeat(3.0, false, "");
  EXPECT_EQ(h.Update(3.0), HandoverAction::kNone);
}

// FSW's choreographer on a STOP (mobility/choreographer/src/choreographer_nodelet.cc): the flight mode
// again, then its controller's STOP, then mob/state STOPPING. The bridge must hand back, never re-disable.
TEST(Handover, StopFromFswHandsBackAndNeverRedisables) {
  Handover h{HandoverSettings()};
  double t = 0.0;
  ASSERT_EQ(GrantControl(&h, &t), HandoverPhase::kRattleInControl);
  h.OnMobilityState(t, 1);  // IDLE
  h.OnRattleCommand(t);
  EXPECT_TRUE(h.rattle_in_control());
  h.OnFlightMode(t += 0.01, 2, "nominal");
  h.OnRattleCommand(t);
  EXPECT_EQ(h.Update(t), HandoverAction::kNone);
  h.OnMobilityState(t += 0.01, 4);  // STOPPING
  EXPECT_FALSE(h.rattle_in_control());
  EXPECT_NE(h.reason().find("STOPPING"), std::string::npos) << h.reason();
  EXPECT_TRUE(h.handed_back_on_fault());
  for (int k = 0; k < 10; ++k) EXPECT_NE(h.Update(t += 0.1), HandoverAction::kDisableFswCtl);
  EXPECT_EQ(h.redisables(), 0u);
}

// A robot hovering in "nominal" as the bridge starts: flight mode, inertia and RATTLE's controller heard, no
// PMC message yet. Returns the flight mode's impeller speed [rad/s].
double HeardHoveringRobot(Handover* h) {
  h->OnFlightMode(0.0, 2, "nominal");
  h->OnInertia(0.0);
  h->OnControllerHeartbeat(0.0, false, "");
  return 2500.0 * 2.0 * 3.14159265358979323846 / 60.0;
}

// FSW's current pmc_actuator publishes hw/pmc/state on change and not latched: a bridge started on a robot
// already at speed hears no state. The real PMC's telemetry (counts) at the flight mode's speed, steady
// for telemetry_steady, shows it.
TEST(Handover, RobotAlreadyAtSpeedHandsOverFromTelemetry) {
  HandoverSettings s;
  Handover h(s);
  const double speed = HeardHoveringRobot(&h);
  double t = 0.0;
  for (; t < 0.9; t += 0.016) {
    h.OnPmcSpeeds(t, speed - 1.0, speed + 0.5);
    EXPECT_EQ(h.Update(t), HandoverAction::kNone);
  }
  for (; t < 1.2; t += 0.016) h.OnPmcSpeeds(t, speed, speed);
  EXPECT_EQ(h.Update(t), HandoverAction::kDisableFswCtl);
  EXPECT_NE(h.reason().find("disabling"), std::string::npos);
}

// FSW's Gazebo plugin reports rpm, 0 above 255: read as counts the impellers look at rest, forever.
// Neither a handover from it nor, once in control, a hand-back for "spinning down".
TEST(Handover, GazeboRpmTelemetryNeitherHandsOverNorBack) {
  Handover h{HandoverSettings()};
  HeardHoveringRobot(&h);
  for (double t = 0.0; t < 5.0; t += 0.016) {
    h.OnPmcSpeeds(t, 0.0, 0.0);
    EXPECT_EQ(h.Update(t), HandoverAction::kNone);
  }
  EXPECT_EQ(h.phase(), HandoverPhase::kSpinningUp);
  Handover flying{HandoverSettings()};
  double t = 10.0;
  ASSERT_EQ(GrantControl(&flying, &t), HandoverPhase::kRattleInControl);
  flying.OnRattleCommand(t);
  flying.OnPmcSpeeds(t, 0.0, 0.0);
  EXPECT_TRUE(flying.rattle_in_control());
}

// With neither state nor readable telemetry: the PMC commands at the flight mode's speed for the whole of
// FSW's ramp (200 rpm/s) and a margin.
TEST(Handover, CommandsAtSpeedForTheWholeRampShowTheSpeed) {
  HandoverSettings s;
  Handover h(s);
  const double speed = HeardHoveringRobot(&h);
  const double needed = speed / s.impeller_ramp_rate + s.command_spinup_margin;
  double t = 0.0;
  for (; t < needed - 0.05; t += 0.016) {
    h.OnPmcCommandSpeed(t, speed + 0.5);
    EXPECT_EQ(h.Update(t), HandoverAction::kNone);
  }
  for (; t < needed + 0.05; t += 0.016) h.OnPmcCommandSpeed(t, speed + 0.5);
  EXPECT_EQ(h.Update(t), HandoverAction::kDisableFswCtl);
}

// FSW's PMC watchdog (0.32 s without a command) shuts the impellers down: the PMCs report RAMPING_DOWN at
// an unchanged flight mode, or the telemetry (once seen in counts) drops. RATTLE hands back and says so.
TEST(Handover, PmcsSpinningDownHandBack) {
  for (int via_telemetry = 0; via_telemetry < 2; ++via_telemetry) {
    Handover h{HandoverSettings()};
    const double speed = 2500.0 * 2.0 * 3.14159265358979323846 / 60.0;
    double t = 0.0;
    ASSERT_EQ(GrantControl(&h, &t), HandoverPhase::kRattleInControl);
    for (double end = t + 1.1; t < end; t += 0.016) {
      h.OnPmcSpeeds(t, speed, speed);
      h.OnRattleCommand(t);
      h.Update(t);
    }
    ASSERT_TRUE(h.rattle_in_control());
    if (via_telemetry) {
      h.OnPmcSpeeds(t, speed - 35.0, speed);
    } else {
      h.OnPmcStates(t, false, true);
    }
    EXPECT_FALSE(h.rattle_in_control());
    EXPECT_NE(h.reason().find("spinning down"), std::string::npos) << h.reason();
    EXPECT_EQ(h.reason().find("stale"), std::string::npos) << h.reason();
  }
  // RATTLE's commands stopped (its manager killed): the PMC watchdog is the effect, the stale stream the cause.
  Handover h{HandoverSettings()};
  double t = 0.0;
  ASSERT_EQ(GrantControl(&h, &t), HandoverPhase::kRattleInControl);
  h.OnRattleCommand(t);
  h.OnPmcStates(t + 0.33, false, true);
  EXPECT_NE(h.reason().find("stale"), std::string::npos) << h.reason();
  EXPECT_NE(h.reason().find("PMC watchdog"), std::string::npos) << h.reason();
}

TEST(Handover, BadSettingsNameTheKey) {
  HandoverSettings s;
  s.command_timeout = 0.0;
  try {
    Handover h(s);
    FAIL() << "accepted command_timeout 0";
  } catch (const rattle::SettingsError& e) {
    EXPECT_EQ(e.key(), "command_timeout");
  }
}

}  // namespace
}  // namespace rattle_fsw_bridge
