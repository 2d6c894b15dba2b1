#include "rattle_ros/heartbeat.h"

#include <algorithm>

#include "rattle_core/topics.h"

namespace rattle {

namespace {
constexpr std::size_t kMaxFaultMessage = 128;  // ff_util::FreeFlyerNodelet::AssertFault
constexpr double kFirstBeat = 0.05;            // [s wall] after Start
}  // namespace

void Heartbeat::Start(ros::NodeHandle nh, const std::string& node, double rate) {
  std::lock_guard<std::mutex> lock(mutex_);
  msg_.node = node;
  msg_.nodelet_manager = ros::this_node::getName();
  pub_ = nh.advertise<ff_msgs::Heartbeat>(topics::kHeartbeat, 5);
  const auto beat = [this](const ros::WallTimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    Publish();
  };
  first_ = nh.createWallTimer(ros::WallDuration(std::min(kFirstBeat, 1.0 / rate)), beat, /*oneshot=*/true);
  timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate), beat);
}

void Heartbeat::Raise(std::uint32_t id, const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string text = message.substr(0, kMaxFaultMessage);
  for (ff_msgs::Fault& f : msg_.faults) {
    if (f.id != id) continue;
    if (f.msg != text) {
      f.msg = text;
      Publish();
    }
    return;
  }
  ff_msgs::Fault fault;
  fault.id = id;
  fault.time_of_fault = ros::Time::now();
  fault.msg = text;
  msg_.faults.push_back(fault);
  Publish();
}

void Heartbeat::Clear(std::uint32_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it =
      std::find_if(msg_.faults.begin(), msg_.faults.end(), [id](const ff_msgs::Fault& f) { return f.id == id; });
  if (it == msg_.faults.end()) return;
  msg_.faults.erase(it);
  Publish();
}

bool Heartbeat::Has(std::uint32_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::any_of(msg_.faults.begin(), msg_.faults.end(), [id](const ff_msgs::Fault& f) { return f.id == id; });
}

void Heartbeat::Publish() {
  if (!pub_) return;
  msg_.header.stamp = ros::Time::now();
  pub_.publish(msg_);
}

}  // namespace rattle
