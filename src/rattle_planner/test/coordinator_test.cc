// The coordinator's state machine: the nominal run, a replan, every fault, and the goal test.
#include "rattle_planner/coordinator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rattle_core/quaternion.h"
#include "rattle_core/scenario.h"
#include "rattle_planner/global_planner_settings.h"

namespace rattle_planner {
namespace {

CoordinatorSettings Settings() {
  CoordinatorSettings s;
  s.goal_position = Eigen::Vector3d(10.5, -7.8, 4.8);
  s.goal_attitude = rattle::QuatFromAxisAngle(Eigen::Vector3d::UnitZ(), M_PI / 2);
  s.duration_limit = 400.0;
  return s;
}

rattle::State At(const Eigen::Vector3d& p, const Eigen::Vector4d& q, double speed = 0.0) {
  rattle::State x = rattle::State::Zero();
  x.segment<3>(rattle::kPos) = p;
  x(rattle::kVel) = speed;
  x.segment<4>(rattle::kQuat) = q;
  return x;
}

TEST(Coordinator, NominalRunWithOneReplan) {
  const CoordinatorSettings s = Settings();
  Coordinator c(s);
  EXPECT_EQ(c.phase(), Phase::kIdle);
  EXPECT_TRUE(c.Start(1.0));
  EXPECT_EQ(c.phase(), Phase::kGlobalPlanning);
  EXPECT_FALSE(c.Start(2.0));  // once
  EXPECT_TRUE(c.OnGlobalPlan(1.1));
  EXPECT_EQ(c.phase(), Phase::kTracking);
  EXPECT_EQ(c.global_replans(), 0u);
  c.OnLocalPlan(1.2, false, "");
  EXPECT_TRUE(c.OnGlobalPlanningStarted(60.0, "obstacle astronaut on the plan"));
  EXPECT_EQ(c.phase(), Phase::kReplanning);
  EXPECT_NE(c.reason().find("astronaut"), std::string::npos);
  EXPECT_TRUE(c.OnGlobalPlan(60.1));
  EXPECT_EQ(c.phase(), Phase::kTracking);
  EXPECT_EQ(c.global_replans(), 1u);
  EXPECT_TRUE(c.OnLocalPlan(60.2, true, "non-informative plan"));
  EXPECT_EQ(c.local_fallbacks(), 1u);
  EXPECT_EQ(c.phase(), Phase::kTracking);
  // Near the goal but still moving, or not yet turned: not done.
  EXPECT_FALSE(c.OnState(100.0, At(s.goal_position, s.goal_attitude, 0.03)));
  EXPECT_FALSE(c.OnState(100.0, At(s.goal_position, rattle::QuatIdentity())));
  EXPECT_FALSE(c.OnState(100.0, At(s.goal_position + Eigen::Vector3d(0.2, 0, 0), s.goal_attitude)));
  EXPECT_TRUE(c.OnState(101.0, At(s.goal_position + Eigen::Vector3d(0.05, 0, 0), s.goal_attitude)));
  EXPECT_EQ(c.phase(), Phase::kDone);
  EXPECT_NEAR(c.time_to_goal(), 100.0, 1e-12);
  EXPECT_FALSE(c.OnTick(1000.0));  // DONE is final
  EXPECT_EQ(c.faults(), 0u);
}

// The goal test is made on gnc/ekf's estimate, so the estimate must be inside each tolerance by
// gnc/ekf's error at 3.9 sigma (found in a run: done at 0.174 rad by the estimate, outside 0.1745 in
// truth with the 0.5 deg attitude bias).
TEST(Coordinator, GoalTestLeavesRoomForTheNavigationError) {
  rattle::Scenario scenario;
  scenario.goal.position = Eigen::Vector3d(10.5, -7.8, 4.8);
  scenario.goal.orientation = rattle::QuatFromAxisAngle(Eigen::Vector3d::UnitZ(), M_PI / 2);
  scenario.goal.tolerance = 0.1;
  scenario.goal.attitude_tolerance = 0.1745;
  const CoordinatorSettings s = CoordinatorSettingsFromScenario(scenario);
  const double attitude_margin = 3.9 * std::hypot(scenario.noise.measurement(2), scenario.nav.attitude_bias);
  EXPECT_GT(attitude_margin, 0.03);
  EXPECT_NEAR(s.attitude_navigation_margin, attitude_margin, 1e-12);
  EXPECT_GT(s.navigation_margin, 0.02);
  const auto turned = [&](double angle) {
    return rattle::QuatMultiply(s.goal_attitude, rattle::QuatFromAxisAngle(Eigen::Vector3d::UnitX(), angle));
  };
  {
    Coordinator c(s);
    c.Start(0.0);
    c.OnGlobalPlan(0.1);
    // Inside the attitude tolerance, not inside it by the margin: not done.
    EXPECT_FALSE(c.OnState(50.0, At(s.goal_position, turned(0.174))));
    EXPECT_FALSE(c.OnState(50.0, At(s.goal_position, turned(0.1745 - attitude_margin + 0.002))));
    EXPECT_TRUE(c.OnState(51.0, At(s.goal_position, turned(0.1745 - attitude_margin - 0.002))));
  }
  {
    Coordinator c(s);
    c.Start(0.0);
    c.OnGlobalPlan(0.1);
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    EXPECT_FALSE(c.OnState(50.0, At(s.goal_position + (0.1 - s.navigation_margin + 0.002) * x, s.goal_attitude)));
    EXPECT_TRUE(c.OnState(51.0, At(s.goal_position + (0.1 - s.navigation_margin - 0.002) * x, s.goal_attitude)));
  }
  // A margin larger than the tolerance leaves 20 % of it, so the goal stays reachable.
  CoordinatorSettings wide = s;
  wide.attitude_navigation_margin = 1.0;
  Coordinator c(wide);
  c.Start(0.0);
  c.OnGlobalPlan(0.1);
  EXPECT_FALSE(c.OnState(50.0, At(s.goal_position, turned(0.2 * 0.1745 + 0.002))));
  EXPECT_TRUE(c.OnState(51.0, At(s.goal_position, turned(0.2 * 0.1745 - 0.002))));
}

// Found in an ISS run: the replan's plan message arrived before its "replan started" status (two
// topics), the coordinator then waited in REPLANNING for a plan that had come, and timed out at the
// goal. The planner's "plan finished" status (same topic as the start, so after it) ends REPLANNING.
TEST(Coordinator, PlanArrivingBeforeItsStartIsNotWaitedFor) {
  Coordinator c(Settings());
  c.Start(0.0);
  c.OnGlobalPlan(0.2);
  EXPECT_FALSE(c.OnGlobalPlanningDone(5.0));  // not replanning: nothing to end
  c.OnGlobalPlanningStarted(10.0, "mass estimate changed");
  c.OnGlobalPlan(10.2);  // plan 2
  EXPECT_EQ(c.phase(), Phase::kTracking);
  c.OnGlobalPlan(10.21);  // plan 3, before its start status
  c.OnGlobalPlanningStarted(10.22, "mass estimate changed");
  EXPECT_EQ(c.phase(), Phase::kReplanning);
  EXPECT_TRUE(c.OnGlobalPlanningDone(10.23));
  EXPECT_EQ(c.phase(), Phase::kTracking);
  EXPECT_EQ(c.global_replans(), 2u);
  // A mass replan that found no plan in time, with the current plan kept: tracking, no fault.
  c.OnGlobalPlanningStarted(20.0, "mass estimate changed");
  EXPECT_TRUE(c.OnGlobalPlanKept(21.0, "keeping plan 3: no plan within 1.00 s"));
  EXPECT_EQ(c.phase(), Phase::kTracking);
  EXPECT_EQ(c.faults(), 0u);
  EXPECT_EQ(c.global_replans(), 2u);
}

TEST(Coordinator, FaultsCarryTheirReason) {
  {
    Coordinator c(Settings());
    c.Start(0.0);
    EXPECT_TRUE(c.OnGlobalPlanningFailed(0.5, "start in collision: obstacle wall_a"));
    EXPECT_EQ(c.phase(), Phase::kStopping);
    EXPECT_EQ(c.faults(), 0u);
    EXPECT_TRUE(c.OnState(0.6, At(Eigen::Vector3d(11, -9, 4.8), rattle::QuatIdentity())));
    EXPECT_EQ(c.phase(), Phase::kFault);
    EXPECT_NE(c.reason().find("wall_a"), std::string::npos);
    EXPECT_EQ(c.faults(), 1u);
    EXPECT_FALSE(c.OnGlobalPlan(1.0));  // FAULT is final
  }
  {
    Coordinator c(Settings());
    c.Start(0.0);
    c.OnGlobalPlan(0.1);
    for (double t = 0.0; t <= 396.0; t += 12.0) c.OnLocalPlan(t, false, "");
    c.OnState(399.0, At(Eigen::Vector3d(11, -9, 4.8), rattle::QuatIdentity()));
    EXPECT_FALSE(c.OnTick(399.0));
    c.OnState(401.0, At(Eigen::Vector3d(11, -9, 4.8), rattle::QuatIdentity()));
    EXPECT_TRUE(c.OnTick(401.0));
    EXPECT_NE(c.reason().find("duration limit"), std::string::npos);
  }
  {
    Coordinator c(Settings());
    c.Start(0.0);
    c.OnGlobalPlan(0.1);
    EXPECT_TRUE(c.OnTick(2.5));
    EXPECT_NE(c.reason().find("no state"), std::string::npos);
  }
  {
    Coordinator c(Settings());
    c.Start(0.0);
    c.OnGlobalPlan(0.1);
    for (double t = 0.0; t < 31.0; t += 0.5) c.OnState(t, At(Eigen::Vector3d(11, -9, 4.8), rattle::QuatIdentity()));
    EXPECT_TRUE(c.OnTick(31.0));
    EXPECT_NE(c.reason().find("no local plan"), std::string::npos);
  }
  {
    Coordinator c(Settings());
    c.Start(0.0);
    c.OnGlobalPlan(0.1);
    c.OnGlobalPlanningStarted(10.0, "mass estimate changed");
    EXPECT_TRUE(c.OnGlobalPlanningFailed(10.5, "no plan within 1.00 s"));
    EXPECT_EQ(c.phase(), Phase::kStopping);  // braking first; at rest, the FAULT with the same reason
    EXPECT_FALSE(c.OnGlobalPlan(10.6));      // a plan arriving now is not flown
    EXPECT_EQ(c.phase(), Phase::kStopping);
    EXPECT_TRUE(c.OnState(11.0, At(Eigen::Vector3d(11, -9, 4.8), rattle::QuatIdentity())));
    EXPECT_EQ(c.phase(), Phase::kFault);
    EXPECT_EQ(c.reason().find("global planning failed: no plan within 1.00 s (at rest 0.5 s after it)"), 0u)
        << c.reason();
    EXPECT_EQ(c.faults(), 1u);
  }
  {
    // Not at rest within stopping_timeout: the FAULT anyway, saying so; FSW taking the robot back while
    // stopping: the FAULT at once.
    Coordinator c(Settings());
    c.Start(0.0);
    c.OnGlobalPlan(0.1);
    rattle::State moving = At(Eigen::Vector3d(11, -9, 4.8), rattle::QuatIdentity());
    moving.segment<3>(rattle::kVel) << 0.03, 0.0, 0.0;
    EXPECT_TRUE(c.OnLocalPlanningFailed(20.0, "local planning failed 5 times in a row"));
    for (double t = 20.0; t <= 50.0; t += 0.5) {
      EXPECT_FALSE(c.OnState(t, moving));
      EXPECT_FALSE(c.OnTick(t)) << t;
    }
    EXPECT_EQ(c.phase(), Phase::kStopping);
    c.OnState(50.5, moving);
    EXPECT_TRUE(c.OnTick(50.5));
    EXPECT_EQ(c.phase(), Phase::kFault);
    EXPECT_NE(c.reason().find("(not at rest 30 s after it)"), std::string::npos) << c.reason();
    Coordinator d(Settings());
    d.Start(0.0);
    d.OnGlobalPlan(0.1);
    EXPECT_TRUE(d.OnLocalPlanningFailed(20.0, "local planning failed 5 times in a row"));
    EXPECT_TRUE(d.OnHandedBack(21.0, "RATTLE's commands stale"));
    EXPECT_EQ(d.phase(), Phase::kFault);
  }
  {
    // The local planner's FAULT (unsolved plans in a row beyond its retries) ends the mission; before
    // the start it is nothing to act on.
    Coordinator c(Settings());
    EXPECT_FALSE(c.OnLocalPlanningFailed(0.0, "local planning failed 5 times in a row"));
    c.Start(0.0);
    c.OnGlobalPlan(0.1);
    EXPECT_TRUE(c.OnLocalPlanningFailed(30.0, "local planning failed 5 times in a row (2 retries per period): brake"));
    EXPECT_EQ(c.phase(), Phase::kStopping);
    EXPECT_TRUE(c.OnState(30.1, At(Eigen::Vector3d(11, -9, 4.8), rattle::QuatIdentity())));
    EXPECT_EQ(c.phase(), Phase::kFault);
    EXPECT_EQ(c.reason().find("local planning failed 5 times"), 0u) << c.reason();
  }
}

TEST(Coordinator, NonFiniteStatesAreIgnoredAndBadSettingsRefused) {
  Coordinator c(Settings());
  c.Start(0.0);
  c.OnGlobalPlan(0.1);
  rattle::State bad = rattle::State::Constant(std::nan(""));
  EXPECT_FALSE(c.OnState(1.0, bad));
  EXPECT_TRUE(c.OnTick(2.5));  // a NaN state does not count as a state
  CoordinatorSettings s = Settings();
  s.position_tolerance = 0.0;
  EXPECT_THROW(Coordinator{s}, SettingsError);
  s = Settings();
  s.goal_attitude = Eigen::Vector4d(0, 0, 0, 2);
  EXPECT_THROW(Coordinator{s}, SettingsError);
}

}  // namespace
}  // namespace rattle_planner
