#pragma once
// The planner nodelets' settings (global planner, local planner, coordinator): the component
// settings plus each node's own, loaded from one mapping — a config file or the node's private ROS
// parameters — over the scenario's values over the defaults. ROS-free, so the tests and benchmarks
// load the shipped config files through exactly what the nodes run. Each loader throws
// SettingsError naming the key (with `prefix`, e.g. "/local_planner/", before it).

#include <yaml-cpp/yaml.h>

#include <string>

#include "rattle_core/scenario.h"
#include "rattle_planner/coordinator.h"
#include "rattle_planner/covar_weight.h"
#include "rattle_planner/global_planner_settings.h"
#include "rattle_planner/local_planner_settings.h"
#include "rattle_planner/replan_policy.h"

namespace rattle_planner {

struct GlobalPlannerNodeSettings {
  std::string scenario_path;  // scenario: the scenario file (required)
  rattle::Scenario scenario;
  GlobalPlannerSettings planner;
  ReplanPolicySettings replan;    // mass_replan_threshold, mass_replan_min_interval, stall_replan_{timeout,
                                  // progress, goal_distance}
  bool plan_on_start = true;      // plan as soon as a state arrives (and RATTLE is in control)
  bool wait_for_handover = true;  // the first plan waits for rattle/fsw/handover's rattle_in_control
  bool publish_tree = true;       // RRT tree markers
  int max_tree_markers = 20000;   // tree edges drawn at most
  int seed = -1;                  // first plan's seed (then +1 per plan); < 0: the scenario's
  // A plan that timed out is retried (plan_retries, each with a new seed and the budget grown by
  // retry_budget_growth) while the robot holds; only then is planning reported failed.
  GlobalRetrySettings retry;
  // One clearance model with the local planner (clearance_model.h): plan with its obstacle margin
  // (local_obstacle_margin, the local planner's obstacle_margin) plus rattle/tube's margin plus
  // clearance_slack, within the bounds less Z's position bound (follow_tube). A route that exists only
  // with less clearance waits up to tube_wait s of sim time for the tube to shrink enough (when it can:
  // its margin once the mass is known fits), else it is refused at once, naming the passage.
  bool follow_tube = true;
  double local_obstacle_margin = 0.02;
  // The room the local planner has beside the global plan's passages. Safety is the local planner's (its
  // rows keep its margin and the tube); the slack only spares it a reference at its limit. 1 cm made ~10 %
  // of the passage family's openings (0.70-1.10 m) unflyable at the 2 cm bias default; 5 mm ~6 %.
  double clearance_slack = 0.005;
  // 25 s: the refusal after the wait, its last plan included, comes within 30 s of the first (30 s put it
  // at 30.0 s after the hand-over).
  double tube_wait = 25.0;
  // While it waits, the route is sought again at the tube's clearance every tube_retry_period s of sim time
  // (0: only when the tube changes and at the wait's end): the RRT's failures there are no proof that no route
  // exists. In iss_default at the schema's 2 cm bias the route past wall_a keeps 0.110-0.114 m with the
  // bounds shrunk by Z, where one attempt of 10 000 iterations finds it 40 % of the time: with the robot
  // held at rest (the inertias unlearnt, the tube not shrinking) a run refused it after 8 attempts.
  double tube_retry_period = 4.0;
};

struct LocalPlannerNodeSettings {
  std::string scenario_path;  // scenario: the scenario file (required)
  rattle::Scenario scenario;
  LocalPlannerSettings planner;
  CovarWeightSettings weights;  // gamma0, alpha, beta, sigma_floor: the scenario's unless set here
  bool info_aware = true;       // default: the scenario's rattle.info_aware
  // T_l [s sim time]: half the horizon (N dt = 12 s). A plan ends nearly at rest (terminal_speed), so at
  // T_l = N dt the robot flew every plan's braking to its end and crept at a third of the speed limit
  // (median time to goal 1.8-3.0x the lower bound on the fresh family draws 326-350); at N dt / 2 it flies the
  // first half of each and the braking is the fallback, not the flight (1.6-2.2x on draws 326-335). The paper
  // replans every 12 s (Fig. 11) for a 2-7 s solve on the robot's processor; ours takes ~20 ms.
  double replan_period = 6.0;
  // Plans start this far ahead on the plan being flown (a node: a multiple of dt), so the solve runs
  // while the robot flies on and the controller switches at t0 without a jump. It must cover the
  // solve time in sim time: informative p95 ~0.6 s wall = 3 s of sim time at real_time_factor 5.
  double plan_lead = 3.0;  // [s sim time]
  // The local reference runs at most this far ahead of where the plan's start is on the global plan [s sim
  // time] (the clock's time on it, when the robot is not that far behind). Local plans end near rest, so
  // the robot falls behind the global plan's clock; some lead makes up for it, an unbounded one (20 s in a
  // passage draw) pulled each plan across the corner toward a point far along the path, against the
  // obstacles' margins.
  double reference_lead = 6.0;
  double max_deviation = 0.05;  // farther than this from the plan being flown: plan from the current state [m]
  // Gamma = 0 on the horizon that ends at the goal, so the robot settles at the goal attitude (with
  // it on, 5 of 10 informative runs ended outside the attitude tolerance).
  bool info_on_final_horizon = false;
  // Tighten by the controller's tube (rattle/tube): obstacle margin + sqrt(3) z_box + z_round, force
  // limit to the tube's nominal bound, speed limit by sqrt(3) z_v, position bounds by z_p. The tube's
  // guarantee then carries to the obstacle clearance (false: the settings' limits alone).
  bool follow_tube = true;
  // The share of the tube's nominal force bound the plans use: the nominal MPC keeps the rest to catch
  // up with the plan. At the whole bound (1.0) a plan accelerating at it for 10 s left the nominal 2 mm/s
  // behind, 2 cm off the plan beside wall_a, a gap the margin (which covers x - z_bar) does not cover:
  // clearance 4.5 mm below the tube's bound in one of ten informative runs.
  double tube_force_share = 0.8;
  // A plan that is not solved (the chain fell back to the previous plan's remainder or to braking;
  // the fallback is flown meanwhile) is retried at once, up to plan_retries times per replan period,
  // each with the solver's time and iteration limits doubled. After fault_after_failures unsolved
  // plans in a row the node reports FAULT (the coordinator ends the mission, FSW's controller takes
  // the robot); a non-informative fallback is a solved plan.
  int plan_retries = 2;
  int fault_after_failures = 5;
  // For this long after the estimator reports a model change (a grasp), unsolved plans do not end the
  // mission: the covariance is back at the prior's spread, the tube's nominal force bound collapses (0.043
  // -> 0.002 N after a 10 kg grasp) until the mass is learned again, and no plan can be flown meanwhile.
  // The robot brakes and holds (the braking fallback) while it learns; then the streak counts again.
  double relearn_wait = 30.0;  // [s sim time]
  // Plan again when a perceived obstacle within reach is re-detected more than ClearanceModel::replan_shift
  // from the report the plan in force was made with. Off: on fresh corridor draws 326-350 the replans,
  // each starting plan_lead ahead on the last, carried the robot into the crew member's margin (5 collisions
  // in 50 runs); the relief keeps the shift's 1 cm either way.
  bool replan_on_redetection = false;
  // Plan again at once when the mass estimate moved more than mass_replan_threshold (relative) from the
  // mass the plan in force was made with (at most once per mass_replan_interval), or the estimator reports
  // a model change: a plan made for the old mass brakes too late for the new one. After a 10 kg grasp
  // flying at 0.029 m/s toward the bounds 0.39 m away (rattle faults' payload_10kg, seed 3), the next
  // replan period came 7 s later, from 0.13 m: the braking fallback carried the robot 3.5 cm out.
  double mass_replan_threshold = 0.1;
  double mass_replan_interval = 2.0;  // [s sim time]
};

struct CoordinatorNodeSettings {
  std::string scenario_path;            // scenario: the scenario file (required)
  CoordinatorSettings coordinator;      // goal from the scenario; tolerances and limits
  bool shutdown_when_finished = false;  // request a ROS shutdown after DONE or FAULT
  double shutdown_delay = 3.0;          // ... this long after [s wall]
  bool wait_for_handover = true;  // start when rattle/fsw/handover gives RATTLE control; FAULT when it is taken back
};

GlobalPlannerNodeSettings LoadGlobalPlannerNodeSettings(const YAML::Node& params, const std::string& prefix = "");
LocalPlannerNodeSettings LoadLocalPlannerNodeSettings(const YAML::Node& params, const std::string& prefix = "");
CoordinatorNodeSettings LoadCoordinatorNodeSettings(const YAML::Node& params, const std::string& prefix = "");

}  // namespace rattle_planner
