#include "rattle_planner/replan_policy.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rattle_planner {
namespace {

TEST(ReplanPolicy, MassTriggerNeedsAPlanTheThresholdAndTheInterval) {
  ReplanPolicySettings s;
  s.mass_threshold = 0.1;
  s.mass_min_interval = 10.0;
  ReplanPolicy policy(s);
  EXPECT_EQ(policy.OnMass(5.0, 0.0), ReplanTrigger::kNone);  // no plan yet
  policy.OnPlanned(15.0, 0.0);
  EXPECT_EQ(policy.OnMass(14.0, 20.0), ReplanTrigger::kNone);  // 6.7 % change
  EXPECT_EQ(policy.OnMass(13.0, 5.0), ReplanTrigger::kNone);   // 13 % but too soon
  EXPECT_EQ(policy.OnMass(13.0, 20.0), ReplanTrigger::kMass);
  EXPECT_EQ(policy.OnMass(17.0, 20.0), ReplanTrigger::kMass);  // either direction
  EXPECT_EQ(policy.OnMass(std::nan(""), 20.0), ReplanTrigger::kNone);
  EXPECT_EQ(policy.OnMass(-1.0, 20.0), ReplanTrigger::kNone);
  policy.OnPlanned(13.0, 20.0);
  EXPECT_EQ(policy.OnMass(13.0, 40.0), ReplanTrigger::kNone);
  policy.OnFailed(45.0);
  EXPECT_EQ(policy.OnMass(10.0, 50.0), ReplanTrigger::kNone);  // a failure also waits out the interval
  EXPECT_EQ(policy.OnMass(10.0, 56.0), ReplanTrigger::kMass);
}

TEST(ReplanPolicy, ObstacleTriggerOnlyWhenThePlanIsBlocked) {
  ReplanPolicy policy;
  EXPECT_EQ(policy.OnObstacles(false, false), ReplanTrigger::kNone);
  EXPECT_EQ(policy.OnObstacles(true, true), ReplanTrigger::kNone);
  EXPECT_EQ(policy.OnObstacles(true, false), ReplanTrigger::kObstacles);
}

// The no-progress trigger: only with a plan, only after stall_timeout without getting stall_progress
// closer, never in the goal region, then again one timeout later if still stuck; a new plan restarts it.
TEST(ReplanPolicy, StallTriggerAfterNoProgressForTheTimeout) {
  ReplanPolicySettings settings;
  settings.stall_timeout = 40.0;
  settings.stall_progress = 0.05;
  settings.stall_goal_distance = 0.2;
  ReplanPolicy policy(settings);
  EXPECT_EQ(policy.OnGoalDistance(1.0, 100.0), ReplanTrigger::kNone);  // no plan
  policy.OnPlanned(10.0, 0.0);
  for (double t = 0.0; t <= 30.0; t += 1.0) EXPECT_EQ(policy.OnGoalDistance(2.0 - 0.01 * t, t), ReplanTrigger::kNone);
  // Progress 0.3 m by t = 30 (best 1.70 m since t = 30). Now stuck at 1.69 m: less than stall_progress closer.
  for (double t = 31.0; t < 70.0; t += 1.0) EXPECT_EQ(policy.OnGoalDistance(1.69, t), ReplanTrigger::kNone) << t;
  EXPECT_EQ(policy.OnGoalDistance(1.69, 70.0), ReplanTrigger::kStall);
  EXPECT_EQ(policy.OnGoalDistance(1.69, 71.0), ReplanTrigger::kNone);  // the window starts again
  EXPECT_EQ(policy.OnGoalDistance(1.69, 110.0), ReplanTrigger::kStall);
  policy.OnPlanned(10.0, 111.0);
  EXPECT_EQ(policy.OnGoalDistance(1.69, 112.0), ReplanTrigger::kNone);  // the new plan's window starts here
  EXPECT_EQ(policy.OnGoalDistance(1.69, 151.0), ReplanTrigger::kNone);
  EXPECT_EQ(policy.OnGoalDistance(1.69, 152.0), ReplanTrigger::kStall);
  // Settling in the goal region is not a stall, nor is a bad reading.
  policy.OnPlanned(10.0, 200.0);
  for (double t = 200.0; t < 400.0; t += 1.0) EXPECT_EQ(policy.OnGoalDistance(0.15, t), ReplanTrigger::kNone);
  EXPECT_EQ(policy.OnGoalDistance(std::nan(""), 500.0), ReplanTrigger::kNone);
  settings.stall_timeout = 0.0;  // off
  ReplanPolicy off(settings);
  off.OnPlanned(10.0, 0.0);
  EXPECT_EQ(off.OnGoalDistance(1.0, 1000.0), ReplanTrigger::kNone);
}

}  // namespace
}  // namespace rattle_planner
