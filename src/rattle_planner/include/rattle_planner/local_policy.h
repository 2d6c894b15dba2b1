#pragma once
// What the local planner node does around each solve, ROS-free and unit tested: the planner's settings
// tightened by the controller's tube, a retry's doubled solver limits, and the policy over results in a row
// (retries within a replan period, the unsolved streak that ends the mission except while the model is
// learned again, the fallback streak FSW is told about).

#include <cstdint>
#include <string>

#include "rattle_planner/local_planner_settings.h"
#include "rattle_planner/node_settings.h"

namespace rattle_planner {

// The controller's tube (rattle/tube) as the local planner tightens by it.
struct TubeTightening {
  double margin = 0.0;            // added to the obstacle margin [m]
  double force = 0.0;             // per-axis force bound (0: none) [N]
  double speed = 0.0;             // subtracted from the speed limit [m/s]
  double position = 0.0;          // per-axis bound tightening [m]
  double perceived_relief = 0.0;  // a perceived obstacle's margin is this much less (ClearanceModel) [m]
  bool operator==(const TubeTightening& o) const {
    return margin == o.margin && force == o.force && speed == o.speed && position == o.position &&
           perceived_relief == o.perceived_relief;
  }
};

// `base` tightened by `tube`: the obstacle margin grows by the tube's, a perceived obstacle's relief is the
// tube's, the force bound is at most `force_share` of the tube's, the speed limit is lowered by the tube's
// speed (to no less than a fifth of the base's) and the terminal speed is at most the new limit.
LocalPlannerSettings TightenByTube(const LocalPlannerSettings& base, const TubeTightening& tube, double force_share);

// A retry's solver: the time and iteration limits doubled per retry.
LocalPlannerSettings RetrySettings(const LocalPlannerSettings& settings, int retry);

class LocalResultPolicy {
 public:
  explicit LocalResultPolicy(const LocalPlannerNodeSettings& settings)
      : fault_after_(settings.fault_after_failures),
        relearn_wait_(settings.relearn_wait),
        plan_retries_(settings.plan_retries) {}

  struct Decision {
    bool fault_now = false;  // the streak ends the mission: report it (once per streak)
    bool retry = false;      // plan again at once, with RetrySettings(period_retries())
    bool holding = false;    // the streak is held short of the fault while the model is learned again
  };
  // A plan's outcome: `unsolved` (no plan, or a fallback flown instead), `since_change` the time since the
  // estimator's last model change [s] (< 0: none).
  Decision OnResult(bool unsolved, double since_change);
  // A new replan period: its own retries (the streak goes on).
  void OnPeriod() { period_retries_ = 0; }
  // A published plan, a fallback or not; true while `kFailingStreak` or more fallbacks came in a row
  // (LOCAL_PLANNER_FAILING in the heartbeat).
  bool OnPublished(bool fallback);

  int failure_streak() const { return failure_streak_; }
  int fallback_streak() const { return fallback_streak_; }
  int period_retries() const { return period_retries_; }
  std::uint64_t retries() const { return retries_; }
  int plan_retries() const { return plan_retries_; }

  static constexpr int kFailingStreak = 3;

 private:
  int fault_after_;
  double relearn_wait_;
  int plan_retries_;
  int failure_streak_ = 0;   // unsolved plans in a row
  int period_retries_ = 0;   // retries since the last solved plan or replan period
  int fallback_streak_ = 0;  // fallback plans in a row
  std::uint64_t retries_ = 0;
  bool faulted_ = false;  // the fault reported for the current streak
};

}  // namespace rattle_planner
