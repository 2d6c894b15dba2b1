#pragma once
// The RATTLE coordinator's state machine (rattle_planner/README.md, "Coordinator"): global plan ->
// successive local plans tracked by the controller -> goal within tolerance at low speed -> DONE; a global replan (an
// obstacle on the plan, the mass estimate, a request) passes through REPLANNING; anything
// unrecoverable is FAULT with its reason. ROS-free: the ROS layer feeds it events and publishes
// its phase.
//
//   IDLE --Start--> GLOBAL_PLANNING --global plan--> TRACKING --goal reached--> DONE
//                        |                             |  ^
//                        | planning failed             |  | global plan
//                        v                             v  |
//                      FAULT <--planning failed-- REPLANNING <--replan started-- TRACKING
//   any active phase --time limit / no state / no local plan for too long--> FAULT
//
// A fault while RATTLE still flies the robot (planning failed, no local plan, the time limit) first
// brakes it: STOPPING (the controller brakes to rest and holds), then FAULT with the same reason once the
// robot is at rest (speed_tolerance, rate_tolerance) or after stopping_timeout. Handed back to FSW with
// the robot moving, FSW's controller holds it with FSW's belief of the mass, which a grasped payload made
// wrong (rattle faults' payload_10kg left the bounds so). No state, or FSW took the robot: FAULT at once.

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "rattle_core/rigid_body_model.h"
#include "rattle_core/scenario.h"
#include "rattle_core/settings_table.h"

namespace rattle_planner {

using rattle::SettingsError;

enum class Phase : std::uint8_t {
  kIdle = 0,
  kGlobalPlanning = 1,
  kTracking = 2,
  kReplanning = 3,
  kDone = 4,
  kFault = 5,
  kStopping = 6
};

const char* PhaseName(Phase phase);

struct CoordinatorSettings {
  Eigen::Vector3d goal_position = Eigen::Vector3d::Zero();
  Eigen::Vector4d goal_attitude = Eigen::Vector4d(0, 0, 0, 1);  // x y z w
  double position_tolerance = 0.1;                              // [m]
  // The estimate must be this much inside position_tolerance (gnc/ekf's error; at most 80 % of it) [m].
  double navigation_margin = 0.0;
  double attitude_tolerance = 0.1745;  // [rad]
  // The estimated attitude must be this much inside attitude_tolerance (gnc/ekf's attitude error; at most
  // 80 % of it) [rad].
  double attitude_navigation_margin = 0.0;
  double speed_tolerance = 0.01;     // "low speed" at the goal [m/s]
  double rate_tolerance = 0.02;      // ... and low rate [rad/s]
  double duration_limit = 400.0;     // sim time before the run is declared failed [s]
  double state_timeout = 2.0;        // no state for longer while active -> FAULT [s]
  double local_plan_timeout = 30.0;  // no local plan for longer while tracking -> FAULT [s]
  double stopping_timeout = 30.0;    // STOPPING for longer (not at rest) -> FAULT anyway [s]
  void Validate() const;             // throws SettingsError
};

// The keys of CoordinatorSettings (tolerances and time limits; the goal comes from the scenario).
void DescribeCoordinatorSettings(CoordinatorSettings* s, rattle::SettingsTable* table);

// Goal and time limit from the scenario.
CoordinatorSettings CoordinatorSettingsFromScenario(const rattle::Scenario& scenario);

class Coordinator {
 public:
  explicit Coordinator(const CoordinatorSettings& settings);  // throws SettingsError

  // Events. Each returns true when the phase changed (the ROS layer then publishes it).
  bool Start(double t);
  bool OnGlobalPlan(double t);
  bool OnGlobalPlanningStarted(double t, const std::string& why);  // a replan began (obstacle, mass, request)
  // The global planner reported a plan finished (on its status topic, so always after the start:
  // the plan message itself, on another topic, can arrive before the start was seen). Leaves
  // REPLANNING like OnGlobalPlan once a plan exists.
  bool OnGlobalPlanningDone(double t);
  // A replan failed but the global planner keeps the current plan (still clear): back to TRACKING.
  bool OnGlobalPlanKept(double t, const std::string& reason);
  bool OnGlobalPlanningFailed(double t, const std::string& reason);
  // The local planner's FAULT: unsolved plans in a row beyond its retries (it flies a braking fallback).
  bool OnLocalPlanningFailed(double t, const std::string& reason);
  bool OnLocalPlan(double t, bool fallback, const std::string& reason);
  bool OnState(double t, const rattle::State& x);
  bool OnTick(double t);  // time limits and timeouts
  // The FSW bridge took control back (RATTLE's commands went stale, the impellers went off ...): FAULT
  // while active.
  bool OnHandedBack(double t, const std::string& reason);

  Phase phase() const { return phase_; }
  const std::string& reason() const { return reason_; }
  std::uint32_t global_replans() const { return global_replans_; }
  std::uint32_t faults() const { return faults_; }
  std::uint32_t local_fallbacks() const { return local_fallbacks_; }
  double time_to_goal() const { return time_to_goal_; }  // sim time from Start to DONE (< 0 until then)
  bool active() const;  // RATTLE is flying the robot: planning, tracking, replanning or stopping

 private:
  bool Enter(Phase phase, const std::string& reason);
  bool Fault(const std::string& reason);
  bool Stop(double t, const std::string& reason);  // STOPPING, then Fault(reason) at rest
  bool flying() const;                             // active() but STOPPING: the phases that follow plans

  double stop_t_ = -1.0;
  std::string stop_reason_;

  CoordinatorSettings settings_;
  Phase phase_ = Phase::kIdle;
  std::string reason_ = "waiting to start";
  double t_start_ = 0.0;
  double last_state_t_ = -1.0;
  double last_local_t_ = -1.0;
  bool have_global_plan_ = false;
  std::uint32_t global_replans_ = 0;
  std::uint32_t faults_ = 0;
  std::uint32_t local_fallbacks_ = 0;
  double time_to_goal_ = -1.0;
};

}  // namespace rattle_planner
