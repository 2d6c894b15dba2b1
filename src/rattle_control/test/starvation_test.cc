// CONTROL_STARVED: raised after kStarvedAfter of bad state in a row, once; cleared by a good tick or the
// hand-back; a single bad tick is no starvation.
#include "rattle_control/starvation.h"

#include <gtest/gtest.h>

namespace rattle_control {
namespace {

using Change = StarvationMonitor::Change;

TEST(Starvation, RaisedAfterABadRunClearedByAGoodTick) {
  StarvationMonitor m;
  const double dt = 0.016;
  EXPECT_EQ(m.OnTick(false, 0.0), Change::kNone);
  double t = dt;
  int raised = 0;
  for (; t < 0.2; t += dt) raised += m.OnTick(true, t) == Change::kRaise;
  EXPECT_EQ(raised, 1);
  EXPECT_TRUE(m.starved());
  EXPECT_EQ(m.OnTick(false, t), Change::kClear);
  EXPECT_FALSE(m.starved());
  EXPECT_EQ(m.OnTick(false, t + dt), Change::kNone);
}

TEST(Starvation, ABreakRestartsTheRun) {
  StarvationMonitor m;
  EXPECT_EQ(m.OnTick(true, 0.0), Change::kNone);
  EXPECT_EQ(m.OnTick(true, 0.09), Change::kNone);
  EXPECT_EQ(m.OnTick(false, 0.1), Change::kNone);  // one good tick
  EXPECT_EQ(m.OnTick(true, 0.11), Change::kNone);
  EXPECT_EQ(m.OnTick(true, 0.2), Change::kNone);  // 0.09 s of this run
  EXPECT_EQ(m.OnTick(true, 0.22), Change::kRaise);
}

TEST(Starvation, TheHandBackClearsIt) {
  StarvationMonitor m;
  m.OnTick(true, 0.0);
  EXPECT_EQ(m.OnTick(true, StarvationMonitor::kStarvedAfter), Change::kRaise);
  EXPECT_EQ(m.OnHandedBack(), Change::kClear);
  EXPECT_EQ(m.OnHandedBack(), Change::kNone);
  EXPECT_EQ(m.OnTick(true, 1.0), Change::kNone);  // a new run starts from here
}

}  // namespace
}  // namespace rattle_control
