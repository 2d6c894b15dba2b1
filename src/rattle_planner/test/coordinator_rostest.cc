// The whole stack flown to the goal: the coordinator goes GLOBAL_PLANNING -> TRACKING -> DONE
// without a fault, the truth ends within the goal tolerance, and the robot never touches an obstacle.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <rattle_msgs/Status.h>
#include <ros/ros.h>

#include <mutex>
#include <string>
#include <vector>

#include "rattle_core/scenario.h"

namespace {

std::mutex mutex;
std::vector<rattle_msgs::Status> phases;
geometry_msgs::PoseStamped last_truth;
double min_clearance = 1e300;
std::vector<rattle::Ellipsoid> obstacles;
double robot_radius = 0.25;

void OnStatus(const rattle_msgs::Status::ConstPtr& m) {
  if (m->node != "coordinator") return;
  std::lock_guard<std::mutex> lock(mutex);
  phases.push_back(*m);
}

void OnTruth(const geometry_msgs::PoseStamped::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex);
  last_truth = *m;
  const Eigen::Vector3d p(m->pose.position.x, m->pose.position.y, m->pose.position.z);
  min_clearance = std::min(min_clearance, rattle::MinSphereDistance(obstacles, p, robot_radius));
}

void OnWrench(const geometry_msgs::WrenchStamped::ConstPtr&) {}

TEST(CoordinatorRos, FliesTheWholeStackToTheGoal) {
  ros::NodeHandle nh, pnh("~");
  std::string scenario_path;
  ASSERT_TRUE(pnh.getParam("scenario", scenario_path));
  const rattle::Scenario s = rattle::LoadScenarioFile(scenario_path);
  {
    std::lock_guard<std::mutex> lock(mutex);
    obstacles = s.obstacles;
    robot_radius = s.robot.radius;
  }
  ros::Subscriber a = nh.subscribe("rattle/status", 50, OnStatus);
  ros::Subscriber b = nh.subscribe("loc/truth/pose", 50, OnTruth);
  // The coordinator's first phase is published once: the simulator starts only when this node listens
  // (its ~wait_for_truth_subscribers counts the subscription below), and this node subscribes there only
  // once the manager's rattle/status is connected, so a slow start cannot lose GLOBAL_PLANNING.
  const ros::WallTime connect_deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::ok() && a.getNumPublishers() == 0 && ros::WallTime::now() < connect_deadline)
    ros::WallDuration(0.01).sleep();
  ASSERT_GT(a.getNumPublishers(), 0u) << "no rattle/status publisher after 60 s";
  ros::Subscriber c = nh.subscribe("sim/applied_wrench", 1, OnWrench);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(240.0);
  bool finished = false;
  while (ros::ok() && ros::WallTime::now() < deadline && !finished) {
    ros::WallDuration(0.05).sleep();
    std::lock_guard<std::mutex> lock(mutex);
    finished = !phases.empty() &&
               (phases.back().phase == rattle_msgs::Status::DONE || phases.back().phase == rattle_msgs::Status::FAULT);
  }
  std::lock_guard<std::mutex> lock(mutex);
  for (const auto& p : phases)
    std::printf("t = %.1f: phase %u: %s\n", p.header.stamp.toSec(), p.phase, p.reason.c_str());
  ASSERT_FALSE(phases.empty());
  EXPECT_EQ(phases.back().phase, rattle_msgs::Status::DONE) << phases.back().reason;
  bool planned = false, tracked = false;
  for (const auto& p : phases) {
    planned |= p.phase == rattle_msgs::Status::GLOBAL_PLANNING;
    tracked |= p.phase == rattle_msgs::Status::TRACKING;
    EXPECT_NE(p.phase, rattle_msgs::Status::FAULT) << p.reason;
  }
  EXPECT_TRUE(planned);
  EXPECT_TRUE(tracked);
  const Eigen::Vector3d p(last_truth.pose.position.x, last_truth.pose.position.y, last_truth.pose.position.z);
  std::printf("final position %.3f m from the goal, min clearance %.3f m\n", (p - s.goal.position).norm(),
              min_clearance);
  EXPECT_LT((p - s.goal.position).norm(), s.goal.tolerance);
  EXPECT_GT(min_clearance, 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "coordinator_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  return rc;
}
