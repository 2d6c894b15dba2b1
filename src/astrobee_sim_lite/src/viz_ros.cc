#include "astrobee_sim_lite/viz_ros.h"

#include <cmath>

#include "rattle_core/settings_table.h"
#include "rattle_core/topics.h"
#include "rattle_ros/ros_params.h"

namespace astrobee_sim_lite {

namespace topics = rattle::topics;

namespace {

constexpr double kAstrobeeSide = 0.32;      // [m] cube side
constexpr double kPathPublishPeriod = 0.5;  // [s] sim time

}  // namespace

bool VizRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  try {
    rattle::SettingsTable table(rattle::ParamPrefix(pnh));
    table.Add("robot_radius", &robot_radius_, rattle::Range::Positive());
    table.Load(rattle::PrivateParams(pnh));
  } catch (const rattle::SettingsError& e) {
    *error = e.what();
    return false;
  }
  pub_markers_ = nh.advertise<visualization_msgs::MarkerArray>("rattle/viz/markers", 1, true);
  pub_path_ = nh.advertise<nav_msgs::Path>("rattle/viz/truth_path", 1, true);
  path_.header.frame_id = topics::kFrameWorld;

  visualization_msgs::Marker body;
  body.header.frame_id = topics::kFrameBody;
  body.ns = "robot";
  body.id = 0;
  body.type = visualization_msgs::Marker::CUBE;
  body.pose.orientation.w = 1.0;
  body.scale.x = body.scale.y = body.scale.z = kAstrobeeSide;
  body.color.r = 0.9f;
  body.color.g = 0.8f;
  body.color.b = 0.2f;
  body.color.a = 1.0f;
  robot_markers_.markers.push_back(body);
  visualization_msgs::Marker sphere = body;
  sphere.id = 1;
  sphere.type = visualization_msgs::Marker::SPHERE;
  sphere.scale.x = sphere.scale.y = sphere.scale.z = 2.0 * robot_radius_;
  sphere.color.a = 0.25f;
  robot_markers_.markers.push_back(sphere);
  pub_markers_.publish(robot_markers_);
  // Subscribe last: the latched obstacle set may arrive at once, on another thread.
  sub_obstacles_ = nh.subscribe(topics::kObstacles, 1, &VizRos::OnObstacles, this);
  sub_pose_ = nh.subscribe(topics::kLocTruthPose, 10, &VizRos::OnPose, this);
  return true;
}

void VizRos::OnObstacles(const rattle_msgs::EllipsoidArray& msg) {
  visualization_msgs::MarkerArray array = robot_markers_;
  for (std::size_t i = 0; i < msg.ellipsoids.size(); ++i) {
    const auto& e = msg.ellipsoids[i];
    visualization_msgs::Marker m;
    m.header.frame_id = topics::kFrameWorld;
    m.header.stamp = msg.header.stamp;
    m.ns = "obstacles";
    m.id = static_cast<int>(i);
    m.type = visualization_msgs::Marker::SPHERE;
    m.pose.position = e.center;
    m.pose.orientation.w = 1.0;
    m.scale.x = 2.0 * e.semi_axes.x;
    m.scale.y = 2.0 * e.semi_axes.y;
    m.scale.z = 2.0 * e.semi_axes.z;
    m.color.r = 0.8f;
    m.color.g = 0.2f;
    m.color.b = 0.2f;
    m.color.a = 0.6f;
    array.markers.push_back(m);
    visualization_msgs::Marker label = m;
    label.ns = "obstacle_names";
    label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    label.text = e.name;
    label.pose.position.z += e.semi_axes.z + 0.05;
    label.scale.x = label.scale.y = label.scale.z = 0.06;
    label.color.r = label.color.g = label.color.b = 1.0f;
    label.color.a = 1.0f;
    array.markers.push_back(label);
  }
  for (int i = static_cast<int>(msg.ellipsoids.size()); i < previous_obstacles_; ++i) {
    for (const char* ns : {"obstacles", "obstacle_names"}) {
      visualization_msgs::Marker del;
      del.header.frame_id = topics::kFrameWorld;
      del.ns = ns;
      del.id = i;
      del.action = visualization_msgs::Marker::DELETE;
      array.markers.push_back(del);
    }
  }
  previous_obstacles_ = static_cast<int>(msg.ellipsoids.size());
  pub_markers_.publish(array);
}

void VizRos::OnPose(const geometry_msgs::PoseStamped& msg) {
  if (!path_.poses.empty()) {
    const auto& last = path_.poses.back().pose.position;
    const double d = std::hypot(std::hypot(last.x - msg.pose.position.x, last.y - msg.pose.position.y),
                                last.z - msg.pose.position.z);
    if (d < path_spacing_) return;
  }
  if (path_.poses.size() < max_path_points_) path_.poses.push_back(msg);
  if ((msg.header.stamp - last_path_publish_).toSec() >= kPathPublishPeriod) {
    path_.header.stamp = msg.header.stamp;
    pub_path_.publish(path_);
    last_path_publish_ = msg.header.stamp;
  }
}

}  // namespace astrobee_sim_lite
