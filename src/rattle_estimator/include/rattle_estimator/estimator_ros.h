#pragma once
// ROS layer of the estimator: gnc/ekf and rattle/applied_wrench (the FSW bridge's inverse FAM: torque
// about the centre of mass, moved here to the body origin of the model) in; rattle/param_est,
// rattle/com_est, mob/inertia_est (RATTLE's estimate; mob/inertia is FSW's, the choreographer's) and diagnostics out.
// Publishing is decimated by message stamps, so the output of a live run and of a bag played into this
// node are the same. Inputs that stop are raised as ESTIMATOR_STARVED in the node's heartbeat.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_msgs/EkfState.h>
#include <geometry_msgs/InertiaStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <rattle_msgs/ComEstimate.h>
#include <rattle_msgs/ParamEstimate.h>
#include <rattle_msgs/ThrustCalibration.h>
#include <rattle_ros/ros_diagnostics.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>
#include <string>

#include "rattle_estimator/param_estimator.h"
#include "rattle_ros/deterministic_mode.h"
#include "rattle_ros/heartbeat.h"
#include "rattle_ros/shared_publisher.h"

namespace rattle_estimator {

class EstimatorRos {
 public:
  void AttachHeartbeat(rattle::Heartbeat* heartbeat) { heartbeat_ = heartbeat; }
  // Loads the settings (~scenario, overrides), subscribes and advertises. False with a message
  // naming the bad parameter on a configuration error (also published on diagnostics).
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void OnEkf(const ff_msgs::EkfState::ConstPtr& msg);
  void OnWrench(const geometry_msgs::WrenchStamped::ConstPtr& msg);
  void OnInertia(const geometry_msgs::InertiaStamped::ConstPtr& msg);
  void ProcessAndPublish();
  void PublishIfDue();  // after each processed measurement: publishes when its stamp reached the grid
  void PublishDiagnostics();
  void CheckStarved();  // raises / clears ESTIMATOR_STARVED (1 Hz, with diagnostics)

  std::unique_ptr<ParamEstimator> est_;
  std::mutex mutex_;
  double publish_period_ = 0.05;  // [s of stamp time], ~publish_rate 20 Hz
  double next_publish_ = -1e300;
  bool reset_since_publish_ = false;
  bool change_since_publish_ = false;
  std::uint64_t published_ = 0;
  std::uint64_t ekf_received_ = 0;
  std::uint64_t wrench_received_ = 0;
  std::uint64_t suppressed_nonfinite_ = 0;
  std::string config_error_;
  rattle::Heartbeat* heartbeat_ = nullptr;
  bool wrench_about_com_ = true;                     // ~wrench_reference
  double starve_timeout_ = 2.0;                      // [s ROS time]
  double last_ekf_t_ = -1.0, last_wrench_t_ = -1.0;  // ROS time of arrival (< 0: never)

  rattle::TimingRing<4096> process_ms_;  // compute time of Process() calls that did work; period ~period

  rattle::SharedPublisher<rattle_msgs::ParamEstimate> pub_estimate_;
  rattle::SharedPublisher<geometry_msgs::InertiaStamped> pub_inertia_;
  rattle::SharedPublisher<rattle_msgs::ComEstimate> pub_com_;
  rattle::SharedPublisher<rattle_msgs::ThrustCalibration> pub_calibration_;
  ros::Publisher pub_diag_;
  ros::Subscriber sub_ekf_, sub_wrench_, sub_inertia_;
  rattle::DeterministicMode deterministic_;   // deterministic mode: answers each gnc/ekf once processed
  std::string com_source_ = "configuration";  // where the centre of mass in use came from
  ros::WallTimer diag_timer_;
  rattle_msgs::ParamEstimate estimate_msg_;
  rattle_msgs::ComEstimate com_msg_;
  rattle_msgs::ThrustCalibration calibration_msg_;
  geometry_msgs::InertiaStamped inertia_msg_;
};

}  // namespace rattle_estimator
