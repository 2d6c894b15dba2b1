#include "rattle_planner/local_policy.h"

#include <algorithm>
#include <cmath>

namespace rattle_planner {

LocalPlannerSettings TightenByTube(const LocalPlannerSettings& base, const TubeTightening& tube, double force_share) {
  LocalPlannerSettings s = base;
  s.obstacle_margin += tube.margin;
  s.perceived_relief = tube.perceived_relief;
  if (tube.force > 0.0) s.force_max = std::min(s.force_max, force_share * tube.force);
  s.max_speed = std::max(0.2 * base.max_speed, s.max_speed - tube.speed);
  s.terminal_speed = std::min(s.terminal_speed, s.max_speed);
  return s;
}

LocalPlannerSettings RetrySettings(const LocalPlannerSettings& settings, int retry) {
  LocalPlannerSettings s = settings;
  const double scale = std::pow(2.0, retry);
  s.time_limit *= scale;
  s.max_iterations = static_cast<int>(std::lround(scale * s.max_iterations));
  return s;
}

LocalResultPolicy::Decision LocalResultPolicy::OnResult(bool unsolved, double since_change) {
  Decision d;
  if (!unsolved) {
    failure_streak_ = 0;
    period_retries_ = 0;
    faulted_ = false;
    return d;
  }
  ++failure_streak_;
  const bool relearning = since_change >= 0.0 && since_change < relearn_wait_;
  if (failure_streak_ >= fault_after_ && relearning) {
    // Braking and holding while the estimator learns the new model: one more failure after the wait ends it.
    failure_streak_ = fault_after_ - 1;
    d.holding = true;
  }
  if (failure_streak_ >= fault_after_ && !relearning) {
    d.fault_now = !faulted_;
    faulted_ = true;
  } else if (period_retries_ < plan_retries_) {
    ++period_retries_;
    ++retries_;
    d.retry = true;
  }
  return d;
}

bool LocalResultPolicy::OnPublished(bool fallback) {
  fallback_streak_ = fallback ? fallback_streak_ + 1 : 0;
  return fallback_streak_ >= kFailingStreak;
}

}  // namespace rattle_planner
