// The clearance model shared by the planners (clearance_model.h).
#include "rattle_planner/clearance_model.h"

#include <gtest/gtest.h>

namespace rattle_planner {
namespace {

TEST(ClearanceModel, GlobalMarginIsTheLocalPlannersPlusTheTubesPlusSlack) {
  ClearanceModel model;
  TubeClearance tube;
  tube.margin = 0.077;
  tube.floor = 0.070;
  EXPECT_DOUBLE_EQ(model.GlobalMargin(tube), 0.02 + 0.077 + 0.005);
  EXPECT_DOUBLE_EQ(model.FloorMargin(tube), 0.02 + 0.070 + 0.005);
}

// A perceived obstacle needs the tube's navigation-frame part plus the perception's staleness and the
// report's shift the local planner lets pass before it plans again, never more than the others; a tube
// without that part gives no relief.
TEST(ClearanceModel, PerceivedObstaclesNeedTheNavigationFramePartAndTheStaleness) {
  ClearanceModel model;
  TubeClearance tube;
  tube.margin = 0.077;
  EXPECT_DOUBLE_EQ(model.PerceivedRelief(tube), 0.0);  // perceived < 0: unknown
  EXPECT_DOUBLE_EQ(model.PerceivedMargin(tube), model.GlobalMargin(tube));
  tube.perceived = 0.044;
  const double lag = model.perception_staleness + model.replan_shift;
  EXPECT_NEAR(model.PerceivedRelief(tube), 0.077 - 0.044 - lag, 1e-12);
  EXPECT_NEAR(model.PerceivedMargin(tube), 0.02 + 0.044 + lag + 0.005, 1e-12);
  EXPECT_NEAR(model.LocalPerceivedMargin(tube), 0.02 + 0.044 + lag, 1e-12);
  // A plan in force keeps half the local planner's clearance from a perceived obstacle that only moved.
  EXPECT_NEAR(model.KeptPlanPerceivedMargin(tube), 0.5 * (0.02 + 0.044 + lag), 1e-12);
  tube.perceived = 0.09;  // larger than the whole: no relief, never a larger margin
  EXPECT_DOUBLE_EQ(model.PerceivedRelief(tube), 0.0);
}

// The local planner plans again when a perceived obstacle it can reach was re-detected more than the shift
// away from the report its plan was made with (or is new); map obstacles and far ones do not count.
// A perceived crew member 1 m along x and a map wall 1 m along y, both 0.1 x 0.1 x 0.3 m.
void CrewAndWall(rattle::Ellipsoid* crew, rattle::Ellipsoid* wall) {
  crew->name = "crew";
  crew->center = Eigen::Vector3d(1.0, 0.0, 0.0);
  crew->semi_axes = Eigen::Vector3d(0.1, 0.1, 0.3);
  crew->perceived = true;
  *wall = *crew;
  wall->name = "wall";
  wall->perceived = false;
  wall->center = Eigen::Vector3d(0.0, 1.0, 0.0);
}

TEST(ClearanceModel, AReachablePerceivedObstacleThatMovedAsksForANewLocalPlan) {
  rattle::Ellipsoid crew, wall;
  CrewAndWall(&crew, &wall);
  const std::vector<rattle::Ellipsoid> planned = {wall, crew};
  const Eigen::Vector3d p(0.4, 0.0, 0.0);  // box clearance 0.5 - 0.25 = 0.25 m
  std::vector<rattle::Ellipsoid> now = planned;
  EXPECT_EQ(MovedPerceivedNear(planned, now, p, 0.25, 0.3, 0.01), -1);
  now[1].center.x() -= 0.008;  // within the shift
  EXPECT_EQ(MovedPerceivedNear(planned, now, p, 0.25, 0.3, 0.01), -1);
  now[1].center.x() -= 0.004;
  EXPECT_EQ(MovedPerceivedNear(planned, now, p, 0.25, 0.3, 0.01), 1);
  EXPECT_EQ(MovedPerceivedNear(planned, now, p, 0.25, 0.2, 0.01), -1);  // out of reach
  now = planned;
  now[0].center.x() += 0.05;  // a map obstacle: not re-detected
  EXPECT_EQ(MovedPerceivedNear(planned, now, p, 0.25, 0.3, 0.01), -1);
  EXPECT_EQ(MovedPerceivedNear({wall}, planned, p, 0.25, 0.3, 0.01), 1);  // new to the plan
}

// A crew member who appeared within reach makes the local planner plan again at once, from the current state;
// one that was already planned with (whatever it did since), or out of reach, does not.
TEST(ClearanceModel, AnObstacleThatAppearedWithinReachIsFound) {
  rattle::Ellipsoid crew, wall;
  CrewAndWall(&crew, &wall);
  const Eigen::Vector3d p(0.4, 0.0, 0.0);  // crew's box clearance 0.5 - 0.25 = 0.25 m
  EXPECT_EQ(AppearedNear({wall}, {wall, crew}, p, 0.25, 0.3), 1);
  EXPECT_EQ(AppearedNear({wall}, {wall, crew}, p, 0.25, 0.2), -1);  // out of reach
  rattle::Ellipsoid moved = crew;
  moved.center.x() -= 0.2;
  EXPECT_EQ(AppearedNear({wall, crew}, {wall, moved}, p, 0.25, 0.3), -1);  // known: a re-detection
  EXPECT_EQ(AppearedNear({}, {}, p, 0.25, 0.3), -1);
}

TEST(ClearanceModel, BoundsShrinkByZButNeverPastTheStartOrGoal) {
  ClearanceModel model;
  TubeClearance tube;
  tube.position = 0.08;
  rattle::Bounds b;
  b.min = Eigen::Vector3d(0.0, 0.0, 0.0);
  b.max = Eigen::Vector3d(1.0, 1.0, 0.1);
  const Eigen::Vector3d start(0.03, 0.5, 0.05), goal(0.5, 0.99, 0.05);
  const rattle::Bounds out = model.GlobalBounds(b, tube, start, goal);
  EXPECT_DOUBLE_EQ(out.min(0), 0.03);  // the start is nearer the bound than Z: the bound stops at it
  EXPECT_DOUBLE_EQ(out.max(0), 0.92);
  EXPECT_DOUBLE_EQ(out.min(1), 0.08);
  EXPECT_DOUBLE_EQ(out.max(1), 0.99);  // the goal likewise
  EXPECT_DOUBLE_EQ(out.min(2), 0.0);   // 0.1 m high, shrunk by 0.08 m each side: nothing left, kept as it is
  EXPECT_DOUBLE_EQ(out.max(2), 0.1);
}

TEST(ClearanceModel, RefusalNamesThePassageAndWhatItNeeds) {
  ClearanceModel model;
  TubeClearance tube;
  tube.margin = 0.077;
  tube.floor = 0.075;
  const std::string s = DescribeNarrowPassage(0.030, 0.049, model.GlobalMargin(tube), model, tube);
  EXPECT_NE(s.find("no route flyable with the current tube"), std::string::npos) << s;
  EXPECT_NE(s.find("0.030-0.049 m"), std::string::npos) << s;
  EXPECT_NE(s.find("needs 0.102 m"), std::string::npos) << s;
  EXPECT_NE(s.find("0.100 m once the mass is known"), std::string::npos) << s;
}

}  // namespace
}  // namespace rattle_planner
