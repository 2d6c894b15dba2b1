#pragma once
// rviz helpers for the simulator: obstacles and the robot as markers (latched) and the truth path.

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>
#include <rattle_msgs/EllipsoidArray.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "rattle_core/scenario.h"

namespace astrobee_sim_lite {

class VizRos {
 public:
  // Subscribes to rattle/obstacles and loc/truth/pose; publishes rattle/viz/markers and rattle/viz/truth_path.
  // Reads ~robot_radius; false with a message naming a bad parameter.
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void OnObstacles(const rattle_msgs::EllipsoidArray& msg);
  void OnPose(const geometry_msgs::PoseStamped& msg);

  double robot_radius_ = rattle::RobotSpec().radius;  // [m]
  double path_spacing_ = 0.01;                        // [m] minimum distance between path points
  std::size_t max_path_points_ = 20000;
  int previous_obstacles_ = 0;
  visualization_msgs::MarkerArray robot_markers_;  // re-sent with every obstacle update (the topic is latched)
  nav_msgs::Path path_;
  ros::Time last_path_publish_;
  ros::Publisher pub_markers_, pub_path_;
  ros::Subscriber sub_obstacles_, sub_pose_;
};

}  // namespace astrobee_sim_lite
