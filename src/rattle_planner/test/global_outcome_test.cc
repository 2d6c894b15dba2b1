// The global planner node's decision on a search's result, and the passage's room, without a master.
#include "rattle_planner/global_outcome.h"

#include <gtest/gtest.h>

#include <vector>

namespace rattle_planner {
namespace {

GlobalResultFacts Facts(bool planned, bool clear, bool wait, bool escape) {
  GlobalResultFacts f;
  f.planned = planned;
  f.current_plan_clear = clear;
  f.wait_for_tube = wait;
  f.escape_failed = escape;
  return f;
}

TEST(GlobalOutcome, PublishThenKeepThenEscapeThenWaitThenFault) {
  GlobalOutcomePolicy p;
  EXPECT_EQ(p.Decide(Facts(true, true, false, false)), GlobalOutcome::kPublish);
  EXPECT_EQ(p.Decide(Facts(false, true, true, true)), GlobalOutcome::kKeep);  // a clear plan is kept first
  EXPECT_EQ(p.Decide(Facts(false, false, false, true)), GlobalOutcome::kRetryEscape);
  EXPECT_EQ(p.Decide(Facts(false, false, true, true)), GlobalOutcome::kWaitForTube);  // waiting beats the escape
  EXPECT_EQ(p.Decide(Facts(false, false, false, false)), GlobalOutcome::kFault);
}

TEST(GlobalOutcome, AFailedEscapeIsRetriedFiveTimesInARowThenFaults) {
  GlobalOutcomePolicy p;
  const GlobalResultFacts escape = Facts(false, false, false, true);
  for (int i = 1; i <= GlobalOutcomePolicy::kEscapeRetries; ++i) {
    EXPECT_EQ(p.Decide(escape), GlobalOutcome::kRetryEscape);
    EXPECT_EQ(p.escape_failures(), i);
  }
  EXPECT_EQ(p.Decide(escape), GlobalOutcome::kFault);
  EXPECT_EQ(p.escape_failures(), 0);
  EXPECT_EQ(p.Decide(escape), GlobalOutcome::kRetryEscape);  // the fault ended the run of them
  // Any other outcome ends the run too.
  EXPECT_EQ(p.Decide(Facts(true, false, false, false)), GlobalOutcome::kPublish);
  EXPECT_EQ(p.escape_failures(), 0);
}

void ExpectTried(const std::vector<double>& tried, const std::vector<double>& want) {
  ASSERT_EQ(tried.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(tried[i], want[i], 1e-12) << i;
}

// The ladder: the clearance once the mass is known first, then from it down to none in quarter steps.
TEST(GlobalOutcome, PassageRoomIsTheLargestClearanceWithARoute) {
  std::vector<double> tried;
  const auto route_below = [&](double room) {
    return [&, room](double margin, unsigned int) {
      tried.push_back(margin);
      return margin <= room + 1e-12;
    };
  };
  // The floor (0.08 < the tube's 0.12) plans: waiting for the tube can open it.
  PassageRoom r = FindPassageRoom(0.12, 0.08, 0.0, route_below(0.1));
  EXPECT_DOUBLE_EQ(r.flyable, 0.08);
  EXPECT_DOUBLE_EQ(r.not_flyable, 0.12);
  EXPECT_EQ(tried.size(), 1u);
  // Not at the floor: 0.06, 0.04 fail, 0.02 plans.
  tried.clear();
  r = FindPassageRoom(0.12, 0.08, 0.0, route_below(0.03));
  EXPECT_NEAR(r.flyable, 0.02, 1e-12);
  EXPECT_NEAR(r.not_flyable, 0.04, 1e-12);
  ExpectTried(tried, {0.08, 0.06, 0.04, 0.02});
  // No route even with no tube.
  tried.clear();
  r = FindPassageRoom(0.12, 0.08, 0.01, route_below(0.0));
  EXPECT_LT(r.flyable, 0.0);
  EXPECT_DOUBLE_EQ(r.not_flyable, 0.01);
  // The floor is the tube's clearance already: not tried twice.
  tried.clear();
  r = FindPassageRoom(0.08, 0.08, 0.0, route_below(0.05));
  EXPECT_NEAR(r.flyable, 0.04, 1e-12);
  ExpectTried(tried, {0.06, 0.04});
}

TEST(GlobalOutcome, WaitForTheTubeOnlyWhereItCanOpenAndWhileTheWaitLasts) {
  EXPECT_TRUE(WaitForTube(0.05, 0.06, 10.0, 30.0));
  EXPECT_FALSE(WaitForTube(0.07, 0.06, 10.0, 30.0));  // even the smallest tube needs more room
  EXPECT_FALSE(WaitForTube(0.05, 0.06, 30.0, 30.0));  // the wait is over
  EXPECT_FALSE(WaitForTube(0.05, -1.0, 0.0, 30.0));   // no route at all
}

}  // namespace
}  // namespace rattle_planner
