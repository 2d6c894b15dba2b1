#pragma once
// Helpers the planner rostests share: waiting on a condition guarded by the test's mutex, and the
// recorded truth position nearest a stamp.

#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>

#include <Eigen/Core>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <mutex>

namespace rattle_planner {
namespace test {

// Polls `done` (under `mutex`) until it holds or `wall_seconds` pass; returns its last value.
inline bool WaitFor(std::mutex& mutex, const std::function<bool()>& done, double wall_seconds) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_seconds);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (done()) return true;
    }
    ros::WallDuration(0.001).sleep();
  }
  std::lock_guard<std::mutex> lock(mutex);
  return done();
}

// Position of the pose nearest `stamp` (NaN when there is none). The caller holds the lock.
inline Eigen::Vector3d NearestPosition(const std::deque<geometry_msgs::PoseStamped>& poses, const ros::Time& stamp) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d p = Eigen::Vector3d::Constant(std::nan(""));
  for (const auto& m : poses) {
    const double d = std::abs((m.header.stamp - stamp).toSec());
    if (d < best) {
      best = d;
      p = Eigen::Vector3d(m.pose.position.x, m.pose.position.y, m.pose.position.z);
    }
  }
  return p;
}

}  // namespace test
}  // namespace rattle_planner
