#pragma once
// When the global planner replans (paper section IV-C2): on request, when the obstacle set changes
// and the rest of the current plan is no longer collision-free, and when the mass estimate moved
// by more than a threshold from the mass the plan was made with (rate-limited). ROS-free.

#include <string>

namespace rattle_planner {

struct ReplanPolicySettings {
  double mass_threshold = 0.1;     // relative change of the mass estimate that triggers a replan
  double mass_min_interval = 10.0;  // at most one mass-triggered replan per this many seconds [s]
};

enum class ReplanTrigger { kNone, kInitial, kRequest, kObstacles, kMass };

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

  bool has_plan() const { return has_plan_; }
  double plan_mass() const { return plan_mass_; }

 private:
  ReplanPolicySettings settings_;
  bool has_plan_ = false;
  double plan_mass_ = 0.0;
  double last_attempt_t_ = -1e300;
};

}  // namespace rattle_planner
