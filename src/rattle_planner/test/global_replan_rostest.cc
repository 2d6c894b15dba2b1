// The global planner nodelet among the real sim, estimator and tube MPC: the first plan is
// collision-free; an obstacle dropped across the current path yields a new collision-free plan from
// the current state within 0.5 s wall time; the replan service answers; a bad obstacle set is
// rejected and an obstacle on the robot is reported as a fault with its reason.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <rattle_msgs/EllipsoidArray.h>
#include <rattle_msgs/Event.h>
#include <rattle_msgs/Plan.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "rattle_core/scenario.h"
#include "rattle_planner/plan_verification.h"
#include "rattle_planner/planner_conversions.h"
#include "rostest_helpers.h"

namespace rattle_planner {
namespace {

constexpr double kReplanWallLimit = 0.5;  // [s] issue acceptance
constexpr double kStartTolerance = 0.02;  // [m] plan start vs the true position at its stamp

std::mutex mutex;
std::vector<rattle_msgs::Plan> plans;
std::vector<ros::WallTime> plan_wall_times;
std::vector<rattle_msgs::Event> events;
std::deque<geometry_msgs::PoseStamped> truth;

void OnPlan(const rattle_msgs::Plan::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex);
  plans.push_back(*msg);
  plan_wall_times.push_back(ros::WallTime::now());
}

void OnEvent(const rattle_msgs::Event::ConstPtr& msg) {
  if (msg->source != "global_planner") return;
  std::lock_guard<std::mutex> lock(mutex);
  events.push_back(*msg);
}

void OnTruth(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex);
  truth.push_back(*msg);
  if (truth.size() > 5000) truth.pop_front();
}

bool WaitFor(const std::function<bool()>& done, double wall_seconds) {
  return test::WaitFor(mutex, done, wall_seconds);
}

Eigen::Vector3d TruthAt(const ros::Time& stamp) {
  std::lock_guard<std::mutex> lock(mutex);
  return test::NearestPosition(truth, stamp);
}

rattle_msgs::EllipsoidArray ObstacleMsg(const std::vector<rattle::Ellipsoid>& set, std::uint32_t revision) {
  rattle_msgs::EllipsoidArray msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = "world";
  msg.revision = revision;
  for (const auto& o : set) {
    rattle_msgs::Ellipsoid e;
    e.name = o.name;
    e.center.x = o.center.x();
    e.center.y = o.center.y();
    e.center.z = o.center.z();
    e.semi_axes.x = o.semi_axes.x();
    e.semi_axes.y = o.semi_axes.y();
    e.semi_axes.z = o.semi_axes.z();
    msg.ellipsoids.push_back(e);
  }
  return msg;
}

GlobalPlan FromMsg(const rattle_msgs::Plan& msg) {
  GlobalPlan plan;
  std::string reason;
  EXPECT_TRUE(GlobalPlanFromMsg(msg, &plan, &reason)) << reason;
  return plan;
}

PlanVerification Verify(const rattle_msgs::Plan& msg, const std::vector<rattle::Ellipsoid>& obstacles,
                        const rattle::Scenario& s) {
  for (double v : msg.states) EXPECT_TRUE(std::isfinite(v));
  return VerifyGlobalPlan(FromMsg(msg), obstacles, s.robot.radius, s.bounds, 0.05);
}

TEST(GlobalPlannerRos, ReplansAroundANewObstacleFromTheCurrentState) {
  ros::NodeHandle nh, pnh("~");
  std::string scenario_path;
  ASSERT_TRUE(pnh.getParam("scenario", scenario_path));
  const rattle::Scenario s = rattle::LoadScenarioFile(scenario_path);
  ros::Publisher obstacles_pub = nh.advertise<rattle_msgs::EllipsoidArray>("test/obstacles", 1, true);
  ros::Subscriber plan_sub = nh.subscribe("rattle/global_plan", 10, OnPlan, ros::TransportHints().tcpNoDelay());
  ros::Subscriber event_sub = nh.subscribe("rattle/events", 50, OnEvent);
  ros::Subscriber truth_sub = nh.subscribe("loc/truth/pose", 200, OnTruth);
  std::vector<rattle::Ellipsoid> obstacles = s.obstacles;
  obstacles_pub.publish(ObstacleMsg(obstacles, 1));

  // 1. The first plan, from the start, collision-free by the independent dense check.
  ASSERT_TRUE(WaitFor([] { return !plans.empty(); }, 60.0)) << "no global plan";
  const rattle_msgs::Plan first = plans.front();
  EXPECT_EQ(first.plan_id, 1u);
  PlanVerification v = Verify(first, obstacles, s);
  EXPECT_TRUE(v.ok) << v.reason;
  std::printf("plan 1: %zu waypoints, %.0f s, solved in %.1f ms, min clearance %.3f m\n", first.times.size(),
              first.times.back(), 1e3 * first.solve_time, v.min_clearance);

  // 2. Let the controller fly it for a while, then drop an "astronaut" on the path ahead: the first
  // point of the remaining plan at least 6 s ahead, 0.45 m from the robot, in open space.
  const double t_drop = first.header.stamp.toSec() + 12.0;
  ASSERT_TRUE(WaitFor([&] { return ros::Time::now().toSec() >= t_drop; }, 60.0));
  const GlobalPlan plan1 = FromMsg(first);
  const ros::Time now = ros::Time::now();
  const Eigen::Vector3d robot = TruthAt(now);
  ASSERT_TRUE(robot.allFinite());
  std::printf("robot after %.1f s: %.3f m from the plan\n", (now - first.header.stamp).toSec(),
              (robot - plan1.StateAt((now - first.header.stamp).toSec()).head<3>()).norm());
  rattle::Ellipsoid astronaut;
  astronaut.name = "astronaut";
  astronaut.semi_axes = Eigen::Vector3d::Constant(0.06);
  bool placed = false;
  for (double t = (now - first.header.stamp).toSec() + 6.0; t < plan1.Duration() && !placed; t += 0.5) {
    const Eigen::Vector3d p = plan1.StateAt(t).head<3>();
    if ((p - robot).norm() > 0.45 && (p - s.goal.position).norm() > 0.5 &&
        rattle::MinSphereDistance(s.obstacles, p, s.robot.radius) > 0.2) {
      astronaut.center = p;
      placed = true;
    }
  }
  ASSERT_TRUE(placed) << "no open point on the plan ahead to drop the obstacle on";
  obstacles.push_back(astronaut);
  EXPECT_FALSE(VerifyGlobalPlan(plan1, obstacles, s.robot.radius, s.bounds, 0.05).ok) << "test premise";
  const ros::Time drop_sim = ros::Time::now();
  const ros::WallTime drop_wall = ros::WallTime::now();
  obstacles_pub.publish(ObstacleMsg(obstacles, 2));

  // 3. A new plan within 0.5 s wall time, from the current state, collision-free with the astronaut.
  ASSERT_TRUE(WaitFor([] { return plans.size() >= 2; }, 5.0)) << "no replan";
  rattle_msgs::Plan second;
  double latency = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    second = plans[1];
    latency = (plan_wall_times[1] - drop_wall).toSec();
  }
  std::printf("replan: %.1f ms wall after the obstacle (solve %.1f ms), %zu waypoints\n", 1e3 * latency,
              1e3 * second.solve_time, second.times.size());
  EXPECT_LT(latency, kReplanWallLimit);
  EXPECT_EQ(second.plan_id, 2u);
  EXPECT_GE(second.header.stamp.toSec(), drop_sim.toSec() - 0.05) << "not planned from the current state";
  const Eigen::Vector3d start2(second.states[0], second.states[1], second.states[2]);
  const Eigen::Vector3d truth_then = TruthAt(second.header.stamp);
  std::printf("plan 2 starts %.4f m from the true position at its stamp\n", (start2 - truth_then).norm());
  EXPECT_LT((start2 - truth_then).norm(), kStartTolerance);
  v = Verify(second, obstacles, s);
  EXPECT_TRUE(v.ok) << v.reason;
  EXPECT_GT(v.min_clearance, 0.0);
  std::printf("plan 2 min clearance %.3f m (astronaut at %.3f %.3f %.3f)\n", v.min_clearance, astronaut.center.x(),
              astronaut.center.y(), astronaut.center.z());
  bool saw_replanning = false;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& ev : events) {
      saw_replanning |=
          ev.event == rattle_msgs::Event::GLOBAL_PLANNING_STARTED && ev.reason.find("astronaut") != std::string::npos;
    }
  }
  EXPECT_TRUE(saw_replanning) << "no GLOBAL_PLANNING_STARTED event naming the obstacle";

  // 4. The service replans on request.
  std_srvs::Trigger srv;
  ASSERT_TRUE(ros::service::waitForService("rattle/replan", 5000));
  ASSERT_TRUE(ros::service::call("rattle/replan", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_NE(srv.response.message.find("request"), std::string::npos) << srv.response.message;
  ASSERT_TRUE(WaitFor([] { return plans.size() >= 3; }, 5.0));
  {
    std::lock_guard<std::mutex> lock(mutex);
    v = Verify(plans[2], obstacles, s);
  }
  EXPECT_TRUE(v.ok) << v.reason;

  // 5. A malformed obstacle set is rejected (no replan, no crash) ...
  std::vector<rattle::Ellipsoid> bad = obstacles;
  bad.back().semi_axes.x() = std::nan("");
  obstacles_pub.publish(ObstacleMsg(bad, 3));
  ros::WallDuration(0.5).sleep();
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_EQ(plans.size(), 3u);
  }
  // ... and an obstacle engulfing the robot is a fault with its reason, never a colliding plan.
  rattle::Ellipsoid engulf;
  engulf.name = "engulf";
  engulf.center = TruthAt(ros::Time::now());
  engulf.semi_axes = Eigen::Vector3d::Constant(0.05);
  obstacles.push_back(engulf);
  const std::size_t n_events = events.size();
  obstacles_pub.publish(ObstacleMsg(obstacles, 4));
  ASSERT_TRUE(WaitFor(
      [&] {
        for (std::size_t i = n_events; i < events.size(); ++i) {
          if (events[i].event == rattle_msgs::Event::GLOBAL_PLANNING_FAILED) return true;
        }
        return false;
      },
      5.0))
      << "no GLOBAL_PLANNING_FAILED event";
  std::lock_guard<std::mutex> lock(mutex);
  std::string fault;
  for (std::size_t i = n_events; i < events.size(); ++i) {
    if (events[i].event == rattle_msgs::Event::GLOBAL_PLANNING_FAILED) fault = events[i].reason;
  }
  std::printf("fault: %s\n", fault.c_str());
  EXPECT_NE(fault.find("start in collision"), std::string::npos) << fault;
  EXPECT_NE(fault.find("engulf"), std::string::npos) << fault;
  EXPECT_EQ(plans.size(), 3u) << "a plan was published although the start is in collision";
}

}  // namespace
}  // namespace rattle_planner

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "global_replan_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  return rc;
}
