#pragma once
// When the global planner replans (paper section IV-C2): on request, when the obstacle set changes
// and the rest of the current plan is no longer collision-free, and when the mass estimate moved
// by more than a threshold from the mass the plan was made with (rate-limited), and when the robot has
// made no progress toward the goal for a while (stuck behind an obstacle in a local planner's local
// minimum: a new plan from where it is leads around). ROS-free.

#include <string>

namespace rattle_planner {

struct ReplanPolicySettings {
  double mass_threshold = 0.1;      // relative change of the mass estimate that triggers a replan
  double mass_min_interval = 10.0;  // at most one mass-triggered replan per this many seconds [s]
  // No progress: the distance to the goal not `stall_progress` below its best for `stall_timeout` while a
  // plan is flown, farther than `stall_goal_distance` from the goal (0 timeout: off). 40 s is over three
  // local replan periods; an iss_replan run sat 0.93 m from the goal behind the astronaut for 300 s, every
  // local plan solved and ending 0.945 m from its reference.
  double stall_timeout = 40.0;       // [s]
  double stall_progress = 0.05;      // [m]
  double stall_goal_distance = 0.2;  // [m] (the goal region)
};

enum class ReplanTrigger { kNone, kInitial, kRequest, kObstacles, kMass, kStall, kTube };

const char* ReplanTriggerName(ReplanTrigger trigger);

class ReplanPolicy {
 public:
  explicit ReplanPolicy(const ReplanPolicySettings& settings = ReplanPolicySettings()) : settings_(settings) {}

  // A plan made with `mass` was published at time t.
  void OnPlanned(double mass, double t);
  // Planning failed at time t (a mass trigger waits out the interval before trying again).
  void OnFailed(double t);

  // A new mass estimate at time t: kMass when it warrants a replan (kNone otherwise or with no plan).
  ReplanTrigger OnMass(double mass, double t) const;
  // The obstacle set changed; `plan_still_free` is the check of the current plan's remainder.
  ReplanTrigger OnObstacles(bool has_plan, bool plan_still_free) const;
  // The robot's distance to the goal at time t: kStall when it has not improved for stall_timeout (then
  // the window starts again, so a robot that stays stuck gets a replan every stall_timeout).
  ReplanTrigger OnGoalDistance(double distance, double t);

  bool has_plan() const { return has_plan_; }
  double plan_mass() const { return plan_mass_; }

 private:
  ReplanPolicySettings settings_;
  bool has_plan_ = false;
  double plan_mass_ = 0.0;
  double last_attempt_t_ = -1e300;
  double best_distance_ = 1e300;  // since the plan (or the last stall)
  double best_t_ = 0.0;
};

}  // namespace rattle_planner
