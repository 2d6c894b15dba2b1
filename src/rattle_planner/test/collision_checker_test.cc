// Bullet ellipsoid checks against rattle_core's exact analytic distances, and whole-segment checks.
#include "rattle_planner/collision_checker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "rattle_planner/translational_model.h"

namespace rattle_planner {
namespace {

// GJK's centre-to-obstacle distance is made a certified lower bound by scaling it by (1 - 1e-4);
// relative to that distance it must still be this close.
constexpr double kRelativeTolerance = 2e-4;
constexpr double kDistanceTolerance = 1e-3;  // [m], for distances below 1 m

rattle::Ellipsoid MakeEllipsoid(const std::string& name, const Eigen::Vector3d& c, const Eigen::Vector3d& a) {
  rattle::Ellipsoid e;
  e.name = name;
  e.center = c;
  e.semi_axes = a;
  return e;
}

TEST(CollisionChecker, SphereClearanceMatchesAnalyticDistanceAndIsALowerBound) {
  const double r = 0.25;
  CollisionChecker checker(Eigen::Vector3d::Constant(r), 0.0);
  const auto wall = MakeEllipsoid("wall", {10.55, -8.9, 4.75}, {0.25, 0.1, 0.55});
  const auto blob = MakeEllipsoid("blob", {10.9, -8.2, 4.9}, {0.2, 0.3, 0.15});
  checker.SetObstacles({wall, blob});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(10.0, 11.5), uy(-9.8, -7.5), uz(4.0, 5.5);
  int outside = 0;
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
    const double exact = std::min(wall.SphereDistance(p, r), blob.SphereDistance(p, r));
    const double bullet = checker.Clearance(p);
    if (exact > 0.0) {
      ++outside;
      EXPECT_LE(bullet, exact + 1e-12) << "not a lower bound at " << p.transpose();
      worst = std::max(worst, exact - bullet);
      EXPECT_NEAR(bullet, exact, kRelativeTolerance * (exact + r) + 1e-6) << p.transpose();
    } else {
      EXPECT_LT(bullet, 1e-6) << "penetration not reported at " << p.transpose();
    }
  }
  EXPECT_GT(outside, 1000);
  RecordProperty("worst_gap_m", std::to_string(worst));
}

TEST(CollisionChecker, EllipsoidRobotAgainstEllipsoidObstacle) {
  // Two axis-aligned ellipsoids along x: distance = gap between their x extents.
  CollisionChecker checker(Eigen::Vector3d(0.3, 0.1, 0.1), 0.0);
  checker.SetObstacles({MakeEllipsoid("o", {0, 0, 0}, {0.2, 0.5, 0.5})});
  EXPECT_NEAR(checker.Clearance({1.0, 0, 0}), 0.5, kDistanceTolerance);
  EXPECT_NEAR(checker.Clearance({0, 1.0, 0}), 0.4, kDistanceTolerance);
  EXPECT_LT(checker.Clearance({0.45, 0, 0}), 0.0);
}

TEST(CollisionChecker, NoObstaclesIsAlwaysFree) {
  CollisionChecker checker(Eigen::Vector3d::Constant(0.25), 0.02);
  EXPECT_TRUE(std::isinf(checker.Clearance({0, 0, 0})));
  Vector6d x0 = Vector6d::Zero();
  x0(3) = 0.05;
  EXPECT_TRUE(checker.SegmentFree(x0, Eigen::Vector3d::Zero(), 2.0));
}

TEST(CollisionChecker, SegmentThroughAThinObstacleIsCaughtWhereEndPointsAreFree) {
  // A 2 mm thick plate between the two ends of a 10 cm segment: both ends are clear, the middle is not.
  const double r = 0.05;
  CollisionChecker checker(Eigen::Vector3d::Constant(r), 0.0);
  checker.SetObstacles({MakeEllipsoid("plate", {0.05, 0, 0}, {0.001, 0.5, 0.5})});
  Vector6d start = Vector6d::Zero();
  start(0) = -0.01;  // 0.05 m/s along x for 2.4 s: from -0.01 to 0.11, through the plate at 0.05;
  start(3) = 0.05;   // both ends are 0.009 m clear of contact
  const Vector6d end = PropagateConstantAccel(start, Eigen::Vector3d::Zero(), 2.4);
  ASSERT_GT(checker.Clearance(start.head<3>()), 0.0);
  ASSERT_GT(checker.Clearance(end.head<3>()), 0.0);
  int hit = -2;
  EXPECT_FALSE(checker.SegmentFree(start, Eigen::Vector3d::Zero(), 2.4, nullptr, &hit));
  EXPECT_EQ(hit, 0);
}

TEST(CollisionChecker, SegmentCheckIsSparseFarFromObstacles) {
  CollisionChecker checker(Eigen::Vector3d::Constant(0.25), 0.02);
  checker.SetObstacles({MakeEllipsoid("far", {5, 5, 5}, {0.2, 0.2, 0.2})});
  Vector6d x0 = Vector6d::Zero();
  x0(3) = 0.05;
  int checks = 0;
  EXPECT_TRUE(checker.SegmentFree(x0, Eigen::Vector3d(0.01, 0, 0), 2.0, &checks));
  EXPECT_EQ(checks, 1);
}

TEST(CollisionChecker, SegmentKeepsTheMarginThroughout) {
  // Passing an obstacle at a closest approach of 0.015 m: free with margin 0.01, not with 0.02.
  const double r = 0.1;
  rattle::Ellipsoid o = MakeEllipsoid("o", {0.0, 0.3, 0.0}, {0.1, 0.1, 0.1});
  Vector6d x0 = Vector6d::Zero();
  x0(0) = -0.05;
  x0(1) = 0.3 - 0.1 - r - 0.015;
  x0(3) = 0.05;  // along x, closest approach at t = 1 s
  for (double margin : {0.01, 0.02}) {
    CollisionChecker checker(Eigen::Vector3d::Constant(r), margin);
    checker.SetObstacles({o});
    EXPECT_EQ(checker.SegmentFree(x0, Eigen::Vector3d::Zero(), 2.0), margin < 0.015) << margin;
  }
}

// A perceived obstacle needs the perceived margin, the others the full one; Clearance() credits the
// difference, so a point between the two margins is free only beside the perceived one.
TEST(CollisionChecker, PerceivedObstaclesNeedThePerceivedMargin) {
  const double r = 0.25;
  auto crew = MakeEllipsoid("crew", {10.6, -8.3, 4.8}, {0.12, 0.12, 0.4});
  const Eigen::Vector3d p = crew.center + Eigen::Vector3d(0.12 + r + 0.06, 0.0, 0.0);  // 6 cm beyond contact
  for (const bool perceived : {false, true}) {
    crew.perceived = perceived;
    CollisionChecker checker(Eigen::Vector3d::Constant(r), 0.10);
    checker.SetObstacles({crew});
    checker.SetPerceivedMargin(0.04);
    EXPECT_NEAR(checker.MarginFor(0), perceived ? 0.04 : 0.10, 1e-12);
    EXPECT_EQ(checker.PointFree(p), perceived) << perceived;
    EXPECT_NEAR(checker.Clearance(p), 0.06 + (perceived ? 0.06 : 0.0), 1e-3);
  }
  CollisionChecker unset(Eigen::Vector3d::Constant(r), 0.10);
  crew.perceived = true;
  unset.SetObstacles({crew});
  unset.SetPerceivedMargin(-1.0);  // none: the full margin
  EXPECT_FALSE(unset.PointFree(p));
}

// An escape made for one obstacle set carries to the next by identity: a wall the robot escapes keeps its
// start margin when a crew member beside it is re-detected (moved within the tolerance) or appears; one
// that moved further, or a new one, gets none; nothing left to escape from clears it.
TEST(CollisionChecker, AnEscapeCarriesToTheSameObstacles) {
  rattle::Ellipsoid crew = MakeEllipsoid("crew", Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(0.12, 0.12, 0.4));
  crew.perceived = true;
  const rattle::Ellipsoid wall = MakeEllipsoid("wall", Eigen::Vector3d(0.0, 0.5, 0.0), Eigen::Vector3d(2.0, 0.05, 0.4));
  Escape escape;
  escape.anchor = Eigen::Vector3d(0.0, 0.2, 0.0);
  escape.free_radius = 0.05;
  escape.start_margin = {0.01, std::numeric_limits<double>::infinity()};  // wall, crew
  const std::vector<rattle::Ellipsoid> before = {wall, crew};
  rattle::Ellipsoid moved = crew;
  moved.center.x() += 0.005;
  const Escape same = CarryEscape(escape, before, {moved, wall}, 0.01);  // reordered, crew re-detected
  ASSERT_EQ(same.start_margin.size(), 2u);
  EXPECT_TRUE(std::isinf(same.start_margin[0]));
  EXPECT_EQ(same.start_margin[1], 0.01);
  EXPECT_EQ(same.anchor, escape.anchor);
  rattle::Ellipsoid other = MakeEllipsoid("crew_2", Eigen::Vector3d(-1.0, 0.0, 0.0), Eigen::Vector3d(0.12, 0.12, 0.4));
  const Escape added = CarryEscape(escape, before, {wall, crew, other}, 0.01);
  ASSERT_EQ(added.start_margin.size(), 3u);
  EXPECT_EQ(added.start_margin[0], 0.01);
  EXPECT_TRUE(std::isinf(added.start_margin[2]));
  // The escaped wall moved (a map obstacle moves only if the map changed): nothing to escape, cleared.
  rattle::Ellipsoid shifted = wall;
  shifted.center.y() += 0.001;
  EXPECT_TRUE(CarryEscape(escape, before, {shifted, crew}, 0.01).start_margin.empty());
  EXPECT_TRUE(CarryEscape(Escape(), before, {wall, crew}, 0.01).start_margin.empty());
  // Carried to a checker of the new set, the wall's margin near the anchor is the escape's.
  CollisionChecker checker(Eigen::Vector3d::Constant(0.25), 0.1);
  checker.SetObstacles({moved, wall});
  checker.SetEscape(same);
  const Eigen::Vector3d p(0.0, 0.2, 0.0);  // 0.3 m from the wall's centre plane: clearance 0.0 to its surface
  CollisionChecker plain(Eigen::Vector3d::Constant(0.25), 0.1);
  plain.SetObstacles({moved, wall});
  EXPECT_FALSE(plain.PointFree(p));
  EXPECT_TRUE(checker.PointFree(p + Eigen::Vector3d(0.0, -0.02, 0.0)));
}

}  // namespace
}  // namespace rattle_planner
