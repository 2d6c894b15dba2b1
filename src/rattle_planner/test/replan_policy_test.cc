#include <gtest/gtest.h>
#include <cmath>

#include "rattle_planner/replan_policy.h"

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

}  // namespace
}  // namespace rattle_planner
