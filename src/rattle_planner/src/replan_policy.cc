#include "rattle_planner/replan_policy.h"

#include <algorithm>
#include <cmath>

namespace rattle_planner {

const char* ReplanTriggerName(ReplanTrigger trigger) {
  switch (trigger) {
    case ReplanTrigger::kNone:
      return "none";
    case ReplanTrigger::kInitial:
      return "initial plan";
    case ReplanTrigger::kRequest:
      return "request";
    case ReplanTrigger::kObstacles:
      return "obstacle on the plan";
    case ReplanTrigger::kMass:
      return "mass estimate changed";
    case ReplanTrigger::kStall:
      return "no progress toward the goal";
    case ReplanTrigger::kTube:
      return "the tube's clearance changed";
  }
  return "unknown";
}

void ReplanPolicy::OnPlanned(double mass, double t) {
  has_plan_ = true;
  plan_mass_ = mass;
  last_attempt_t_ = t;
  best_distance_ = 1e300;
  best_t_ = t;
}

void ReplanPolicy::OnFailed(double t) { last_attempt_t_ = t; }

ReplanTrigger ReplanPolicy::OnMass(double mass, double t) const {
  if (!has_plan_ || !std::isfinite(mass) || mass <= 0.0) return ReplanTrigger::kNone;
  if (std::abs(mass - plan_mass_) <= settings_.mass_threshold * plan_mass_) return ReplanTrigger::kNone;
  if (t - last_attempt_t_ < settings_.mass_min_interval) return ReplanTrigger::kNone;
  return ReplanTrigger::kMass;
}

ReplanTrigger ReplanPolicy::OnGoalDistance(double distance, double t) {
  if (!has_plan_ || !(settings_.stall_timeout > 0.0) || !std::isfinite(distance) || !std::isfinite(t)) {
    return ReplanTrigger::kNone;
  }
  if (distance < best_distance_ - settings_.stall_progress || distance <= settings_.stall_goal_distance) {
    best_distance_ = std::min(best_distance_, distance);
    best_t_ = t;
    return ReplanTrigger::kNone;
  }
  if (t - best_t_ < settings_.stall_timeout) return ReplanTrigger::kNone;
  best_distance_ = distance;
  best_t_ = t;
  return ReplanTrigger::kStall;
}

ReplanTrigger ReplanPolicy::OnObstacles(bool has_plan, bool plan_still_free) const {
  return has_plan && !plan_still_free ? ReplanTrigger::kObstacles : ReplanTrigger::kNone;
}

}  // namespace rattle_planner
