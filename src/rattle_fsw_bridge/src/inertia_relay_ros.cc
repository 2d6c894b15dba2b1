#include "rattle_fsw_bridge/inertia_relay_ros.h"

#include <ff_msgs/SetInertia.h>

#include <cstdio>

#include "rattle_core/settings_table.h"
#include "rattle_core/topics.h"
#include "rattle_fsw_bridge/conversions.h"
#include "rattle_ros/ros_params.h"

namespace rattle_fsw_bridge {

namespace topics = rattle::topics;

bool InertiaRelayRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  bool shutdown_on_error = false;
  try {
    rattle::SettingsTable table(rattle::ParamPrefix(pnh));
    table.Add("shutdown_on_error", &shutdown_on_error);
    table.Load(rattle::PrivateParams(pnh));
  } catch (const rattle::SettingsError& e) {
    *error = e.what();
    return false;
  }
  sub_estimate_ = nh.subscribe(topics::kMobInertiaEst, 1, &InertiaRelayRos::OnEstimate, this);
  sub_fsw_ = nh.subscribe(topics::kMobInertia, 1, &InertiaRelayRos::OnFswInertia, this);
  set_inertia_client_ = nh.serviceClient<ff_msgs::SetInertia>(topics::kMobSetInertia);
  ros::NodeHandle service_nh(nh);
  service_nh.setCallbackQueue(&service_queue_);
  srv_forward_ = service_nh.advertiseService(topics::kForwardInertia, &InertiaRelayRos::Forward, this);
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &service_queue_);
  spinner_->start();
  return true;
}

InertiaRelayRos::~InertiaRelayRos() {
  srv_forward_.shutdown();
  if (spinner_) spinner_->stop();
}

void InertiaRelayRos::OnEstimate(const geometry_msgs::InertiaStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  estimate_ = *msg;
  have_estimate_ = true;
}

void InertiaRelayRos::OnFswInertia(const geometry_msgs::InertiaStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  fsw_ = *msg;
  have_fsw_ = true;
}

bool InertiaRelayRos::Forward(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  ff_msgs::SetInertia srv;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!have_estimate_ || !have_fsw_) {
      res.success = false;
      res.message =
          !have_estimate_ ? "no estimate on mob/inertia_est yet" : "no mob/inertia from the choreographer yet";
      return true;
    }
    std::string reason;
    if (!MergeInertia(estimate_, fsw_, &srv.request.inertia, &reason)) {
      res.success = false;
      res.message = reason;
      return true;
    }
  }
  srv.request.inertia.header.stamp = ros::Time::now();
  if (!set_inertia_client_.call(srv)) {
    res.success = false;
    res.message = std::string(topics::kMobSetInertia) + " not available";
    return true;
  }
  res.success = srv.response.success;
  char buf[200];
  std::snprintf(buf, sizeof(buf), "%s mass %.4f kg, inertia [%.5f %.5f %.5f] kg m^2 (centre of mass kept)",
                res.success ? "forwarded" : "choreographer refused", srv.request.inertia.inertia.m,
                srv.request.inertia.inertia.ixx, srv.request.inertia.inertia.iyy, srv.request.inertia.inertia.izz);
  res.message = buf;
  if (res.success) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++forwarded_;
  }
  return true;
}

}  // namespace rattle_fsw_bridge
