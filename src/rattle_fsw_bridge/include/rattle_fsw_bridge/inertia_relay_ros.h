#pragma once
// Inertia ownership: FSW's choreographer owns mob/inertia (the model FSW's controller and FAM fly with);
// RATTLE's estimator publishes only mob/inertia_est. On an explicit request (rattle/fsw/forward_inertia,
// std_srvs/Trigger) this node sends RATTLE's latest estimate to the choreographer's mob/set_inertia
// (ff_msgs/SetInertia) with the choreographer's own centre of mass: mass and principal inertia are what
// RATTLE learns, the centre of mass is not. The request is served on a thread of its own: it blocks in
// the choreographer's service, which may run in the same nodelet manager (service_caller.h says why that
// must not happen on a manager thread).

#include <geometry_msgs/InertiaStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

namespace rattle_fsw_bridge {

class InertiaRelayRos {
 public:
  ~InertiaRelayRos();
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void OnEstimate(const geometry_msgs::InertiaStamped::ConstPtr& msg);
  void OnFswInertia(const geometry_msgs::InertiaStamped::ConstPtr& msg);
  bool Forward(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  std::mutex mutex_;
  geometry_msgs::InertiaStamped estimate_, fsw_;
  bool have_estimate_ = false, have_fsw_ = false;
  std::uint32_t forwarded_ = 0;
  ros::Subscriber sub_estimate_, sub_fsw_;
  ros::ServiceServer srv_forward_;
  ros::ServiceClient set_inertia_client_;
  ros::CallbackQueue service_queue_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace rattle_fsw_bridge
