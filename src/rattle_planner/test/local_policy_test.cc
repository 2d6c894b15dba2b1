// The local planner node's policy around its solves, without a master: the tube's tightening, a retry's
// limits, and the results in a row (retries, the unsolved streak's fault, holding while the model is learned
// again, the fallback streak FSW hears of).
#include "rattle_planner/local_policy.h"

#include <gtest/gtest.h>

namespace rattle_planner {
namespace {

LocalPlannerNodeSettings Settings() {
  LocalPlannerNodeSettings s;
  s.fault_after_failures = 5;
  s.relearn_wait = 30.0;
  s.plan_retries = 2;
  return s;
}

TEST(LocalPolicy, TubeTightensMarginForceSpeedAndTerminalSpeed) {
  LocalPlannerSettings base;
  base.obstacle_margin = 0.05;
  base.force_max = 0.5;
  base.max_speed = 0.2;
  base.terminal_speed = 0.15;
  TubeTightening tube;
  tube.margin = 0.03;
  tube.force = 0.4;
  tube.speed = 0.08;
  tube.perceived_relief = 0.01;
  const LocalPlannerSettings s = TightenByTube(base, tube, 0.8);
  EXPECT_DOUBLE_EQ(s.obstacle_margin, 0.08);
  EXPECT_DOUBLE_EQ(s.perceived_relief, 0.01);
  EXPECT_DOUBLE_EQ(s.force_max, 0.32);  // 0.8 of the tube's 0.4
  EXPECT_DOUBLE_EQ(s.max_speed, 0.12);
  EXPECT_DOUBLE_EQ(s.terminal_speed, 0.12);  // at most the new limit
  // No force bound from the tube: the base's; a tube speed above the limit leaves a fifth of it.
  tube.force = 0.0;
  tube.speed = 1.0;
  const LocalPlannerSettings t = TightenByTube(base, tube, 0.8);
  EXPECT_DOUBLE_EQ(t.force_max, 0.5);
  EXPECT_DOUBLE_EQ(t.max_speed, 0.04);
  // A tube of zeros changes nothing but the relief.
  const LocalPlannerSettings u = TightenByTube(base, TubeTightening(), 0.8);
  EXPECT_DOUBLE_EQ(u.obstacle_margin, base.obstacle_margin);
  EXPECT_DOUBLE_EQ(u.max_speed, base.max_speed);
  EXPECT_DOUBLE_EQ(u.terminal_speed, base.terminal_speed);
}

TEST(LocalPolicy, RetryDoublesTheSolverLimitsPerRetry) {
  LocalPlannerSettings base;
  base.time_limit = 0.5;
  base.max_iterations = 60;
  EXPECT_DOUBLE_EQ(RetrySettings(base, 1).time_limit, 1.0);
  EXPECT_EQ(RetrySettings(base, 1).max_iterations, 120);
  EXPECT_DOUBLE_EQ(RetrySettings(base, 2).time_limit, 2.0);
  EXPECT_EQ(RetrySettings(base, 2).max_iterations, 240);
}

// Unsolved plans are retried plan_retries times per period; fault_after_failures in a row end the mission,
// reported once per streak; a solved plan ends the streak.
TEST(LocalPolicy, RetriesThenFaultOncePerStreak) {
  LocalResultPolicy p(Settings());
  auto d = p.OnResult(true, -1.0);
  EXPECT_TRUE(d.retry);
  EXPECT_EQ(p.period_retries(), 1);
  d = p.OnResult(true, -1.0);
  EXPECT_TRUE(d.retry);
  d = p.OnResult(true, -1.0);  // the period's retries are spent
  EXPECT_FALSE(d.retry);
  EXPECT_FALSE(d.fault_now);
  p.OnPeriod();
  EXPECT_TRUE(p.OnResult(true, -1.0).retry);  // a new period, the streak goes on (4)
  d = p.OnResult(true, -1.0);                 // 5 in a row
  EXPECT_TRUE(d.fault_now);
  EXPECT_FALSE(d.retry);
  EXPECT_EQ(p.failure_streak(), 5);
  EXPECT_FALSE(p.OnResult(true, -1.0).fault_now);  // reported once
  EXPECT_EQ(p.retries(), 3u);
  EXPECT_FALSE(p.OnResult(false, -1.0).fault_now);
  EXPECT_EQ(p.failure_streak(), 0);
  EXPECT_EQ(p.period_retries(), 0);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(p.OnResult(true, -1.0).fault_now);
  EXPECT_TRUE(p.OnResult(true, -1.0).fault_now);  // a new streak is reported again
}

// Within relearn_wait of the estimator's last model change (a grasp: the robot brakes and holds while the
// new mass is learned) the streak is held one short of the fault; once the wait is over, one more ends it.
TEST(LocalPolicy, HoldsWhileTheModelIsLearnedAgain) {
  LocalResultPolicy p(Settings());
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(p.OnResult(true, 1.0).holding);
  for (int i = 0; i < 20; ++i) {
    const auto d = p.OnResult(true, 2.0 + i);
    EXPECT_TRUE(d.holding);
    EXPECT_FALSE(d.fault_now);
    EXPECT_EQ(p.failure_streak(), 4);
  }
  const auto d = p.OnResult(true, 30.0);
  EXPECT_FALSE(d.holding);
  EXPECT_TRUE(d.fault_now);
  // relearn_wait 0: no hold.
  LocalPlannerNodeSettings off = Settings();
  off.relearn_wait = 0.0;
  LocalResultPolicy q(off);
  for (int i = 0; i < 4; ++i) q.OnResult(true, 0.5);
  EXPECT_TRUE(q.OnResult(true, 0.5).fault_now);
}

TEST(LocalPolicy, FallbacksInARowAreFailing) {
  LocalResultPolicy p(Settings());
  EXPECT_FALSE(p.OnPublished(true));
  EXPECT_FALSE(p.OnPublished(true));
  EXPECT_TRUE(p.OnPublished(true));  // LocalResultPolicy::kFailingStreak
  EXPECT_TRUE(p.OnPublished(true));
  EXPECT_EQ(p.fallback_streak(), 4);
  EXPECT_FALSE(p.OnPublished(false));
  EXPECT_EQ(p.fallback_streak(), 0);
  EXPECT_FALSE(p.OnPublished(true));
}

}  // namespace
}  // namespace rattle_planner
