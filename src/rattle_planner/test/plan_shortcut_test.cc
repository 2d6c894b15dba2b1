#include "rattle_planner/plan_shortcut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "rattle_planner/translational_model.h"

namespace rattle_planner {
namespace {

constexpr double kMass = 10.0;
constexpr double kHold = 2.0;

Vector6d State(double x, double y, double vx, double vy) {
  Vector6d s = Vector6d::Zero();
  s << x, y, 0.0, vx, vy, 0.0;
  return s;
}

// The joining forces take the point mass exactly from one state to the other.
TEST(PlanShortcut, JoiningForcesReachTheStateExactly) {
  const Vector6d from = State(0.0, 0.0, 0.02, -0.01), to = State(0.3, 0.1, 0.0, 0.01);
  std::vector<Eigen::Vector3d> forces;
  EXPECT_FALSE(JoiningForces(from, to, kMass, 1, kHold, &forces));  // one piece cannot set both
  for (int n : {2, 3, 7}) {
    ASSERT_TRUE(JoiningForces(from, to, kMass, n, kHold, &forces));
    ASSERT_EQ(forces.size(), static_cast<std::size_t>(n));
    Vector6d x = from;
    for (const auto& f : forces) x = PropagateConstantAccel(x, f / kMass, kHold);
    EXPECT_LT((x - to).norm(), 1e-12) << n;
  }
}

// A plan that wanders away and back (the RRT's loops) becomes a shorter one between the same end states;
// with an obstacle on the straight way the joins keep the checker's clearance and the extra beyond it.
TEST(PlanShortcut, ALoopingPlanGetsShorterKeepingItsEndsAndItsClearance) {
  GlobalPlan plan;
  plan.mass = kMass;
  // Out along +y and back, then along +x: 0.005 m/s^2 pulses.
  const double a = 0.005;
  const std::vector<Eigen::Vector3d> accels = {{0, a, 0}, {0, -a, 0}, {0, -a, 0}, {0, a, 0}, {a, 0, 0},
                                               {0, 0, 0}, {0, 0, 0},  {-a, 0, 0}, {0, 0, 0}};
  Vector6d x = State(0.0, 0.0, 0.0, 0.0);
  double t = 0.0;
  for (const auto& acc : accels) {
    GlobalWaypoint w;
    w.t = t;
    w.x = x;
    w.force = kMass * acc;
    plan.waypoints.push_back(w);
    x = PropagateConstantAccel(x, acc, kHold);
    t += kHold;
  }
  GlobalWaypoint end;
  end.t = t;
  end.x = x;
  plan.waypoints.push_back(end);
  rattle::Bounds bounds;
  bounds.min = Eigen::Vector3d(-1.0, -1.0, -1.0);
  bounds.max = Eigen::Vector3d(1.0, 1.0, 1.0);
  ShortcutLimits limits;
  limits.hold_time = kHold;
  limits.max_force = 0.1;
  limits.max_speed = 0.05;
  CollisionChecker free_space(Eigen::Vector3d::Constant(0.05), 0.02);
  GlobalPlan shortened = plan;
  const ShortcutResult r = ShortcutPlan(free_space, bounds, limits, &shortened);
  EXPECT_GT(r.shortcuts, 0);
  EXPECT_LT(shortened.Duration(), plan.Duration());
  EXPECT_LT(shortened.PathLength(), plan.PathLength());
  EXPECT_EQ((shortened.waypoints.front().x - plan.waypoints.front().x).norm(), 0.0);
  EXPECT_LT((shortened.waypoints.back().x - plan.waypoints.back().x).norm(), 1e-9);
  for (std::size_t k = 0; k + 1 < shortened.waypoints.size(); ++k) {
    const GlobalWaypoint& w = shortened.waypoints[k];
    EXPECT_NEAR(shortened.waypoints[k + 1].t - w.t, kHold, 1e-9);
    EXPECT_LE(w.force.norm(), limits.max_force + 1e-9);
    EXPECT_LE(SegmentMaxSpeed(w.x, w.force / kMass, kHold), limits.max_speed + 1e-9);
    // Each piece ends where the next begins.
    EXPECT_LT((PropagateConstantAccel(w.x, w.force / kMass, kHold) - shortened.waypoints[k + 1].x).norm(), 1e-9);
  }
  // A post 3 cm beside the plan's end (free at the 2 cm margin, not at 2 + 2 cm): joins that reach the end
  // would come nearer than the extra allows; the loop is still cut, and what is new keeps both.
  rattle::Ellipsoid post;
  post.name = "post";
  post.center = Eigen::Vector3d(plan.waypoints.back().x.x(), -0.09, 0.0);
  post.semi_axes = Eigen::Vector3d(0.01, 0.01, 0.5);
  CollisionChecker checker(Eigen::Vector3d::Constant(0.05), 0.02);
  checker.SetObstacles({post});
  ASSERT_TRUE(PlanFree(plan, 0.0, checker)) << "the test's plan must be free of the post";
  GlobalPlan around = plan;
  EXPECT_GT(ShortcutPlan(checker, bounds, limits, &around).shortcuts, 0);
  EXPECT_TRUE(PlanFree(around, 0.0, checker));
  int joined = 0;
  for (std::size_t k = 0; k + 1 < around.waypoints.size(); ++k) {
    const GlobalWaypoint& w = around.waypoints[k];
    // A piece of a join: a (state, force) the plan did not have.
    const bool original = std::any_of(plan.waypoints.begin(), plan.waypoints.end(),
                                      [&](const GlobalWaypoint& o) { return o.x == w.x && o.force == w.force; });
    if (original) continue;
    ++joined;
    for (double tt = 0.0; tt <= kHold; tt += 0.05) {
      const Eigen::Vector3d p = PropagateConstantAccel(w.x, w.force / kMass, tt).head<3>();
      EXPECT_GE(checker.Clearance(p), 0.02 + limits.extra_clearance - 1e-3) << k << " " << tt;
    }
  }
  EXPECT_GT(joined, 0);
}

}  // namespace
}  // namespace rattle_planner
