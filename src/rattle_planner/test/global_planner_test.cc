// The global planner on the default ISS scenario (50 seeds, independent dense verification), its
// failure reasons, and a narrow passage an end-point-only check would cut through.
#include "rattle_planner/global_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "rattle_core/scenario.h"
#include "rattle_planner/collision_checker.h"
#include "rattle_planner/global_plan.h"
#include "rattle_planner/plan_verification.h"
#include "rattle_planner_fixtures/start_problem.h"

namespace rattle_planner {
namespace {

constexpr int kSeeds = 50;
constexpr int kRetryTestIterations = 300;

rattle::Scenario DefaultScenario() {
  return rattle::LoadScenarioFile(RATTLE_PLANNER_DIR "/test/data/planner_core_test.yaml");
}

GlobalProblem ProblemFrom(const rattle::Scenario& s) { return StartGlobalProblem(s); }

// `whole_primitives`: every segment is a primitive held hold_time (RATTLE's planner; OMPL's KPIECE1 also
// keeps a primitive cut short where its next step was invalid).
void ExpectVerified(const GlobalPlanResult& r, const GlobalProblem& p, const rattle::Scenario& s,
                    const GlobalPlannerSettings& settings, const std::string& label, bool whole_primitives = true) {
  ASSERT_TRUE(r.ok()) << label << ": " << r.reason;
  const PlanVerification v = VerifyGlobalPlan(r.plan, p.obstacles, s.robot.radius, p.bounds, settings.max_speed);
  EXPECT_TRUE(v.ok) << label << ": " << v.reason;
  EXPECT_GT(v.min_clearance, 0.0) << label;
  EXPECT_LE((r.plan.waypoints.back().x.head<3>() - p.goal).norm(), settings.goal_tolerance) << label;
  EXPECT_EQ((r.plan.waypoints.front().x - p.start).norm(), 0.0) << label;
  for (std::size_t k = 1; k < r.plan.waypoints.size(); ++k) {
    const double dt = r.plan.waypoints[k].t - r.plan.waypoints[k - 1].t;
    if (whole_primitives) {
      EXPECT_NEAR(dt, settings.hold_time, 1e-9) << label;
    } else {
      EXPECT_GT(dt, 0.0) << label;
      EXPECT_LE(dt, settings.hold_time + 1e-9) << label;
    }
  }
}

TEST(GlobalPlanner, DefaultScenarioFiftySeedsWithinOneSecond) {
  const rattle::Scenario s = DefaultScenario();
  const GlobalPlannerSettings settings = GlobalSettingsFromScenario(s);
  ASSERT_DOUBLE_EQ(settings.time_limit, 1.0);
  const GlobalPlanner planner(settings);
  GlobalProblem p = ProblemFrom(s);
  int successes = 0;
  double worst_time = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    p.seed = seed;
    const GlobalPlanResult r = planner.Plan(p);
    successes += r.ok();
    worst_time = std::max(worst_time, r.solve_time_s);
    ExpectVerified(r, p, s, settings, "seed " + std::to_string(seed));
  }
  EXPECT_EQ(successes, kSeeds);
  RecordProperty("worst_solve_time_s", std::to_string(worst_time));
}

// With `shortcut` on, the plans found are shortcut (plan_shortcut.h) and still pass the verification: never
// longer than found, every piece hold_time long.
TEST(GlobalPlanner, ShortcutPlansAreVerifiedAndNeverLonger) {
  const rattle::Scenario s = DefaultScenario();
  GlobalPlannerSettings settings = GlobalSettingsFromScenario(s);
  settings.shortcut = true;
  const GlobalPlanner planner(settings);
  GlobalProblem p = ProblemFrom(s);
  int shortened = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    p.seed = seed;
    const GlobalPlanResult r = planner.Plan(p);
    ExpectVerified(r, p, s, settings, "seed " + std::to_string(seed));
    EXPECT_LE(r.plan.Duration(), r.found_duration + 1e-9);
    shortened += r.plan.Duration() < r.found_duration - 1e-9;
  }
  EXPECT_GT(shortened, 0);
}

// The OMPL peers the benchmark compares with run on the same problem through the same interface, and
// what they return passes the same verification (SST and the control RRT reach the goal on these seeds;
// KPIECE1 mostly runs out of iterations, which must come back as a timeout, not a bad plan; its outcome
// also varies from run to run: not all of its random choices follow the plan's seed).
TEST(GlobalPlanner, OmplPeersPlanThroughTheSameInterface) {
  const rattle::Scenario s = DefaultScenario();
  GlobalProblem p = ProblemFrom(s);
  for (const char* name : {"sst", "kpiece", "control_rrt"}) {
    GlobalPlannerSettings settings = GlobalSettingsFromScenario(s);
    settings.algorithm = ParseGlobalAlgorithm(name);
    EXPECT_STREQ(GlobalAlgorithmName(settings.algorithm), name);
    settings.time_limit = 100.0;  // iteration-limited, so the outcome does not depend on the load
    const GlobalPlanner planner(settings);
    int successes = 0;
    for (int seed = 1; seed <= 5; ++seed) {
      p.seed = seed;
      const GlobalPlanResult r = planner.Plan(p);
      if (r.ok()) {
        ++successes;
        ExpectVerified(r, p, s, settings, std::string(name) + " seed " + std::to_string(seed),
                       std::string(name) != "kpiece");
      } else {
        EXPECT_EQ(r.status, GlobalPlanStatus::kTimeout) << name << ": " << r.reason;
      }
    }
    if (std::string(name) != "kpiece") EXPECT_EQ(successes, 5) << name;
  }
}

GlobalPlanResult PlanDefault(const std::function<void(GlobalProblem*)>& edit) {
  const rattle::Scenario s = DefaultScenario();
  GlobalProblem p = ProblemFrom(s);
  edit(&p);
  return GlobalPlanner(GlobalSettingsFromScenario(s)).Plan(p);
}

// Found in an ISS run: a mass replan from a state moving at 0.0529 m/s, scaled by the node onto the
// 0.05 m/s limit, failed ("tree of 1 states"): from full speed almost no primitive stays under the
// limit. The node now plans from at most kStartSpeedFraction of the limit (the local planner starts
// from the true state anyway); from there, plans are found in every direction around the failing one.
TEST(GlobalPlanner, StartNearTheSpeedLimitPlans) {
  const rattle::Scenario s = DefaultScenario();
  const GlobalPlannerSettings settings = GlobalSettingsFromScenario(s);
  for (int k = 0; k < 20; ++k) {
    GlobalProblem p = ProblemFrom(s);
    p.start.head<3>() = Eigen::Vector3d(11.0014507, -9.28124641, 4.94914148);
    p.start.tail<3>() = Eigen::Vector3d(0.01789157 + 2e-3 * (k - 10), 0.04458638, 0.02222733 - 1e-3 * k);
    p.start.tail<3>() *= kStartSpeedFraction * settings.max_speed / p.start.tail<3>().norm();
    p.seed = k + 1;
    const GlobalPlanResult r = GlobalPlanner(settings).Plan(p);
    ExpectVerified(r, p, s, settings, "k " + std::to_string(k));
  }
}

// Found in an ISS run: a mass replan from 1.6 cm beside the wall (inside the 2 cm margin, clear of
// it) was refused as "start in collision" and the run faulted; then half the start's clearance became
// the margin of the whole plan, which routed through passages the local planner could not fly. Now the
// plan gets away from that obstacle first: its margin grows from half the start's clearance back to the
// full margin with the distance from the start; every other obstacle keeps the full margin. A start in
// contact is still refused.
TEST(GlobalPlanner, StartInsideTheMarginGetsAwayFirst) {
  const rattle::Scenario s = DefaultScenario();
  const GlobalPlannerSettings settings = GlobalSettingsFromScenario(s);
  for (const double vx : {0.0, -0.004}) {  // at rest, and still closing on the wall (it stops in 1 mm)
    GlobalProblem p = ProblemFrom(s);
    p.start.head<3>() = Eigen::Vector3d(11.06, -8.9, 4.75);  // wall_a's +x face is at 10.80; radius 0.25
    p.start(3) = vx;
    const GlobalPlanResult r = GlobalPlanner(settings).Plan(p);
    const std::string label = "1 cm from wall_a, vx " + std::to_string(vx);
    ExpectVerified(r, p, s, settings, label);
    EXPECT_DOUBLE_EQ(r.collision_margin, settings.collision_margin) << label;
    ASSERT_EQ(r.escaping, std::vector<std::string>{"wall_a"}) << label;
    const Escape& e = r.escape;
    ASSERT_EQ(e.start_margin.size(), 1u);
    EXPECT_LT(e.start_margin[0], 0.005 + 1e-9) << label;
    // Every point of the plan keeps the escape's clearance from wall_a (exact distance, every 10 ms),
    // and the plan ends with the full margin.
    const rattle::Ellipsoid& wall = p.obstacles[0];
    double worst = 1e300;
    for (double t = 0.0; t <= r.plan.Duration(); t += 0.01) {
      const Eigen::Vector3d q = r.plan.StateAt(t).head<3>();
      const double away = std::max((q - e.anchor).norm() - e.free_radius, 0.0);
      const double needed = std::min(settings.collision_margin, e.start_margin[0] + e.growth * away);
      worst = std::min(worst, wall.SignedDistance(q) - s.robot.radius - needed);
    }
    EXPECT_GE(worst, -1e-6) << label;
    EXPECT_GE(wall.SignedDistance(r.plan.waypoints.back().x.head<3>()) - s.robot.radius, settings.collision_margin);
  }
  GlobalProblem p = ProblemFrom(s);
  p.start.head<3>() = Eigen::Vector3d(11.04, -8.9, 4.75);  // 1 cm into the wall
  EXPECT_EQ(GlobalPlanner(settings).Plan(p).status, GlobalPlanStatus::kStartInCollision);
}

// Found on fresh corridor draw 327: a crew member appeared ahead of a robot at speed, outside the margin
// but closer than the robot can brake: every primitive from the start entered the margin ("tree of 1
// states"), and the failure was reported as a passage too narrow for the tube. Now such a start escapes
// too: the margin near it is half the clearance the robot keeps while braking on each axis. (From a start
// closing on a flat wall at 0.015-0.02 m/s the RRT still finds the way back out in only some seeds: the
// node plans again from the next state, GlobalPlannerRos's escape retries.)
TEST(GlobalPlanner, StartBrakingIntoTheMarginEscapes) {
  const rattle::Scenario s = DefaultScenario();
  const GlobalPlannerSettings settings = GlobalSettingsFromScenario(s);
  GlobalProblem p = ProblemFrom(s);
  // wall_a's +x face is at 10.80; radius 0.25: 1 cm beyond the margin, closing on the wall.
  p.start.head<3>() = Eigen::Vector3d(10.80 + 0.25 + settings.collision_margin + 0.01, -8.9, 4.75);
  p.start(3) = -0.02;  // brakes in 3 cm at the primitives' 0.1 N: into the margin, not into the wall
  const GlobalPlanResult r = GlobalPlanner(settings).Plan(p);
  ASSERT_EQ(r.escaping, std::vector<std::string>{"wall_a"});
  ASSERT_EQ(r.escape.start_margin.size(), 1u);
  // Half of what braking keeps: 0.07 m less the 0.03 m braking distance.
  EXPECT_NEAR(r.escape.start_margin[0], 0.5 * (settings.collision_margin + 0.01 - 0.03), 2e-3);
  if (r.ok()) ExpectVerified(r, p, s, settings, "closing on wall_a");
  // Slower, braking stays outside the margin: nothing to escape from, and it plans.
  p.start(3) = -0.01;
  const GlobalPlanResult slow = GlobalPlanner(settings).Plan(p);
  EXPECT_TRUE(slow.escaping.empty());
  ExpectVerified(slow, p, s, settings, "closing slowly on wall_a");
  // Moving away, nothing either.
  p.start(3) = 0.02;
  EXPECT_TRUE(GlobalPlanner(settings).Plan(p).escaping.empty());
}

// The checker's escape: the credited clearance equals the true clearance less the escape's margin, and
// the segment check honours it (a segment moving along the wall at constant clearance is refused once
// the margin has grown past that clearance; one moving straight away is free).
TEST(CollisionChecker, EscapeMarginGrowsBackWithTheDistance) {
  CollisionChecker checker(Eigen::Vector3d::Constant(0.25), 0.1);
  rattle::Ellipsoid wall;
  wall.name = "wall";
  wall.center = Eigen::Vector3d(0.0, 0.0, 0.0);
  wall.semi_axes = Eigen::Vector3d(0.1, 5.0, 5.0);
  checker.SetObstacles({wall});
  const Eigen::Vector3d start(0.1 + 0.25 + 0.02, 0.0, 0.0);  // 2 cm from the wall's face
  EXPECT_FALSE(checker.PointFree(start));
  Escape e;
  e.anchor = start;
  e.growth = 0.5;
  e.start_margin = {0.01};
  checker.SetEscape(e);
  EXPECT_TRUE(checker.PointFree(start));
  EXPECT_NEAR(checker.Clearance(start), 0.02 + (0.1 - 0.01), 1e-4);  // GJK: a lower bound within 1e-4 relative
  Vector6d x0 = Vector6d::Zero();
  x0.head<3>() = start;
  x0(3) = 0.05;  // straight away from the wall for 2 s: clearance +0.1 m, margin +0.05 m
  EXPECT_TRUE(checker.SegmentFree(x0, Eigen::Vector3d::Zero(), 2.0));
  x0(3) = 0.0;
  x0(4) = 0.05;  // along the wall: the margin passes the 2 cm clearance after 2 cm beyond 0.04 m... refused
  EXPECT_FALSE(checker.SegmentFree(x0, Eigen::Vector3d::Zero(), 2.0));
  checker.SetObstacles({wall});  // new obstacles clear the escape
  EXPECT_FALSE(checker.PointFree(start));
}

TEST(GlobalPlanner, FailureReasons) {
  GlobalPlanResult r = PlanDefault([](GlobalProblem* p) { p->start.head<3>() = Eigen::Vector3d(10.55, -8.9, 4.75); });
  EXPECT_EQ(r.status, GlobalPlanStatus::kStartInCollision);
  EXPECT_NE(r.reason.find("wall_a"), std::string::npos) << r.reason;

  r = PlanDefault([](GlobalProblem* p) { p->goal = Eigen::Vector3d(10.6, -8.95, 4.7); });
  EXPECT_EQ(r.status, GlobalPlanStatus::kGoalInCollision);
  EXPECT_NE(r.reason.find("wall_a"), std::string::npos) << r.reason;

  r = PlanDefault([](GlobalProblem* p) { p->start(2) = 6.0; });
  EXPECT_EQ(r.status, GlobalPlanStatus::kStartOutOfBounds);
  EXPECT_NE(r.reason.find("outside the bounds"), std::string::npos) << r.reason;

  r = PlanDefault([](GlobalProblem* p) { p->goal(0) = 9.0; });
  EXPECT_EQ(r.status, GlobalPlanStatus::kGoalOutOfBounds);

  r = PlanDefault([](GlobalProblem* p) { p->start(3) = 0.2; });
  EXPECT_EQ(r.status, GlobalPlanStatus::kInvalidInput);
  EXPECT_NE(r.reason.find("speed"), std::string::npos) << r.reason;

  r = PlanDefault([](GlobalProblem* p) { p->start(1) = std::nan(""); });
  EXPECT_EQ(r.status, GlobalPlanStatus::kInvalidInput);

  r = PlanDefault([](GlobalProblem* p) { p->mass = -1.0; });
  EXPECT_EQ(r.status, GlobalPlanStatus::kInvalidInput);
  EXPECT_NE(r.reason.find("mass"), std::string::npos) << r.reason;

  // Unreachable goal: a closed shell of obstacles around it. No plan within the limit, never a
  // colliding one, and the call returns (with the time limit honoured).
  r = PlanDefault([](GlobalProblem* p) {
    const Eigen::Vector3d g = p->goal;
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {-1.0, 1.0}) {
        rattle::Ellipsoid e;
        e.name = "cage";
        e.center = g;
        e.center(axis) += sign * 0.4;  // the goal itself stays clear (robot + collision_margin < 0.38 m)
        e.semi_axes = Eigen::Vector3d::Constant(0.6);
        e.semi_axes(axis) = 0.02;
        p->obstacles.push_back(e);
      }
    }
  });
  EXPECT_EQ(r.status, GlobalPlanStatus::kTimeout);
  EXPECT_TRUE(r.plan.waypoints.empty());
  EXPECT_LT(r.solve_time_s, 1.5);
  EXPECT_NE(r.reason.find("no plan within"), std::string::npos) << r.reason;
}

// A plan that times out is retried with a new seed and a grown budget. Iteration-limited here (the wall
// clock is not: this machine is shared), with a cap at which the first attempt often fails.
TEST(GlobalPlanner, TimeoutsAreRetriedWithNewSeedsAndGrownBudgets) {
  const rattle::Scenario s = DefaultScenario();
  GlobalPlannerSettings settings = GlobalSettingsFromScenario(s);
  settings.time_limit = 100.0;
  settings.max_iterations = kRetryTestIterations;
  const GlobalPlanner planner(settings);
  GlobalRetrySettings retry;
  ASSERT_EQ(retry.retries, 3);
  int first_failures = 0, successes = 0, retried = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    GlobalProblem p = ProblemFrom(s);
    p.seed = seed;
    first_failures += !planner.Plan(p).ok();
    std::vector<std::string> reasons;
    int attempts = 0;
    double total = 0.0;
    const GlobalPlanResult r = PlanWithRetries(
        planner, p, retry, false,
        [&](int attempt, const GlobalPlanResult& failed) {
          EXPECT_EQ(attempt, static_cast<int>(reasons.size()) + 1);
          EXPECT_EQ(failed.status, GlobalPlanStatus::kTimeout);
          reasons.push_back(failed.reason);
        },
        &attempts, &total);
    EXPECT_EQ(attempts, static_cast<int>(reasons.size()) + 1);
    EXPECT_GE(total, r.solve_time_s);
    retried += attempts > 1;
    // Each attempt's budget is twice the previous one's.
    for (std::size_t k = 0; k < reasons.size(); ++k) {
      const std::string cap = std::to_string(kRetryTestIterations << k) + " iterations";
      EXPECT_NE(reasons[k].find(cap), std::string::npos) << reasons[k];
    }
    if (r.ok()) {
      ++successes;
      ExpectVerified(r, p, s, settings, "seed " + std::to_string(seed));
    }
  }
  RecordProperty("first_attempt_failures", first_failures);
  RecordProperty("successes_with_retries", successes);
  EXPECT_GE(first_failures, 4);  // the cap is tight: retries have something to do
  EXPECT_EQ(retried, first_failures);
  EXPECT_EQ(successes, 20);

  // No retries when told so, and none for a failure a retry cannot fix (the goal in an obstacle).
  GlobalProblem p = ProblemFrom(s);
  int attempts = 0;
  retry.retries = 0;
  int calls = 0;
  const auto count = [&](int, const GlobalPlanResult&) { ++calls; };
  for (p.seed = 1; planner.Plan(p).ok(); ++p.seed) {
  }
  EXPECT_FALSE(PlanWithRetries(planner, p, retry, false, count, &attempts).ok());
  EXPECT_EQ(attempts, 1);
  retry.retries = 3;
  rattle::Ellipsoid block;
  block.name = "on_the_goal";
  block.center = p.goal;
  block.semi_axes = Eigen::Vector3d::Constant(0.3);
  p.obstacles.push_back(block);
  const GlobalPlanResult r = PlanWithRetries(planner, p, retry, false, count, &attempts);
  EXPECT_EQ(r.status, GlobalPlanStatus::kGoalInCollision);
  EXPECT_EQ(attempts, 1);
  EXPECT_EQ(calls, 0);
}

// Found by rattle faults: an obstacle reported on a robot that lagged its plan's schedule was checked
// only against the plan after the elapsed time, which was far ahead of the robot: no replan.
TEST(GlobalPlan, TheRestOfThePlanStartsWhereTheRobotIsWhenItLags) {
  GlobalPlan plan;
  plan.mass = 10.0;
  for (int k = 0; k <= 30; ++k) {  // 60 s along x at 0.02 m/s
    GlobalWaypoint w;
    w.t = 2.0 * k;
    w.x.head<3>() = Eigen::Vector3d(0.04 * k, 0.0, 0.0);
    w.x(3) = 0.02;
    plan.waypoints.push_back(w);
  }
  EXPECT_NEAR(PlanTimeFrom(plan, 40.0, Eigen::Vector3d(0.2, 0.01, 0.0)), 10.0, 0.5);    // lagging: where it is
  EXPECT_NEAR(PlanTimeFrom(plan, 5.0, Eigen::Vector3d(1.0, 0.0, 0.0)), 5.0, 1e-12);     // ahead: the schedule
  EXPECT_NEAR(PlanTimeFrom(plan, 100.0, Eigen::Vector3d(3.0, 0.0, 0.0)), 60.0, 1e-12);  // past the end
  EXPECT_EQ(PlanTimeFrom(plan, 40.0, Eigen::Vector3d(NAN, 0.0, 0.0)), 0.0);             // unknown: all of it
  EXPECT_EQ(PlanTimeFrom(GlobalPlan(), 40.0, Eigen::Vector3d::Zero()), 0.0);
  // An obstacle on the lagging robot: free after the elapsed time, blocked from where the robot is.
  CollisionChecker checker(Eigen::Vector3d::Constant(0.25), 0.06);
  rattle::Ellipsoid on_robot;
  on_robot.name = "on_robot";
  on_robot.center = Eigen::Vector3d(0.2, 0.0, 0.0);
  on_robot.semi_axes = Eigen::Vector3d::Constant(0.1);
  checker.SetObstacles({on_robot});
  EXPECT_TRUE(PlanFree(plan, 40.0, checker));
  std::string hit;
  EXPECT_FALSE(PlanFree(plan, PlanTimeFrom(plan, 40.0, Eigen::Vector3d(0.2, 0.0, 0.0)), checker, &hit));
  EXPECT_NE(hit.find("on_robot"), std::string::npos) << hit;
}

TEST(GlobalPlanner, InvalidSettingsAreRefusedNamingTheField) {
  GlobalPlannerSettings s;
  s.hold_time = 2.02;  // not a multiple of the 0.05 s step
  try {
    GlobalPlanner planner(s);
    FAIL() << "accepted";
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("hold_time"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseGlobalAlgorithm("prm"), SettingsError);
}

// Two 4 mm plates across the box leave a 12 cm slot; start and goal are on either side of the
// plate. One primitive moves the robot up to 10 cm, more than plate + robot (4.4 cm), so a planner
// that checked only segment end points could hop straight through the plate.
struct SlotWorld {
  rattle::Scenario scenario;
  GlobalProblem problem;
  GlobalPlannerSettings settings;
};

SlotWorld MakeSlotWorld() {
  SlotWorld w;
  w.problem.bounds.min = Eigen::Vector3d(0.0, 0.0, 0.3);
  w.problem.bounds.max = Eigen::Vector3d(2.0, 1.5, 0.7);
  rattle::Ellipsoid a, b;
  a.name = "plate_a";
  a.center = Eigen::Vector3d(1.0, 0.0, 0.5);
  a.semi_axes = Eigen::Vector3d(0.002, 0.7, 3.0);
  b.name = "plate_b";
  b.center = Eigen::Vector3d(1.0, 1.52, 0.5);
  b.semi_axes = Eigen::Vector3d(0.002, 0.7, 3.0);
  w.problem.obstacles = {a, b};
  w.problem.start.head<3>() = Eigen::Vector3d(0.7, 0.3, 0.5);
  w.problem.goal = Eigen::Vector3d(1.3, 0.3, 0.5);
  w.problem.mass = 9.58;
  w.scenario.robot.radius = 0.02;
  w.settings.robot_semi_axes = Eigen::Vector3d::Constant(0.02);
  w.settings.collision_margin = 0.01;
  w.settings.time_limit = 5.0;
  w.settings.max_iterations = 100000;
  return w;
}

TEST(GlobalPlanner, SegmentHoppingThePlateIsRejectedThoughBothEndsAreFree) {
  const SlotWorld w = MakeSlotWorld();
  CollisionChecker checker(w.settings.robot_semi_axes, w.settings.collision_margin);
  checker.SetObstacles(w.problem.obstacles);
  Vector6d x0 = Vector6d::Zero();
  x0.head<3>() = Eigen::Vector3d(0.955, 0.3, 0.5);
  x0(3) = 0.045;  // 2 s later at x = 1.045, on the far side of the plate
  const Vector6d x1 = PropagateConstantAccel(x0, Eigen::Vector3d::Zero(), 2.0);
  EXPECT_TRUE(checker.PointFree(x0.head<3>()));
  EXPECT_TRUE(checker.PointFree(x1.head<3>()));
  EXPECT_FALSE(checker.SegmentFree(x0, Eigen::Vector3d::Zero(), 2.0));
}

TEST(GlobalPlanner, NarrowSlotIsThreadedNotCutThrough) {
  SlotWorld w = MakeSlotWorld();
  const GlobalPlanner planner(w.settings);
  for (unsigned int seed = 1; seed <= 5; ++seed) {
    w.problem.seed = seed;
    const GlobalPlanResult r = planner.Plan(w.problem);
    ExpectVerified(r, w.problem, w.scenario, w.settings, "slot seed " + std::to_string(seed));
    if (!r.ok()) continue;
    // Where the path crosses the plate plane it is inside the slot.
    for (double t = 0.0; t < r.plan.Duration(); t += 0.01) {
      const Vector6d a = r.plan.StateAt(t), b = r.plan.StateAt(t + 0.01);
      if ((a(0) - 1.0) * (b(0) - 1.0) <= 0.0) {
        EXPECT_GT(a(1), 0.7) << "crossed the plate at y = " << a(1);
        EXPECT_LT(a(1), 0.82) << "crossed the plate at y = " << a(1);
      }
    }
  }
}

}  // namespace
}  // namespace rattle_planner
