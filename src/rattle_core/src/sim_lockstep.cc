#include "rattle_core/sim_lockstep.h"

#include <rattle_msgs/SimAck.h>

#include "rattle_core/topics.h"

namespace rattle {

void SimLockstep::Start(ros::NodeHandle nh, const std::string& component, bool ready_now) {
  on_ = nh.param<bool>(topics::kDeterministicParam, false);
  component_ = component;
  nh_ = nh;
  if (!on_) return;
  pub_ = nh.advertise<rattle_msgs::SimAck>(topics::kSimAck, 10, true);
  if (ready_now) Ready();
}

void SimLockstep::Ready() {
  if (!on_ || ready_) return;
  ready_ = true;
  Ack(ros::Time(0), rattle_msgs::SimAck::READY);
  ready_timer_ = nh_.createWallTimer(ros::WallDuration(0.5), [this](const ros::WallTimerEvent&) {
    if (ros::Time::now() > ros::Time(0)) {
      ready_timer_.stop();  // the simulator has started: it had every ready
      return;
    }
    Ack(ros::Time(0), rattle_msgs::SimAck::READY);
  });
}

void SimLockstep::Ack(const ros::Time& stamp, int commands) {
  if (on_) Publish(component_, stamp, commands);
}

void SimLockstep::AnswerLink(const std::string& link, const ros::Time& stamp, int forwarded) {
  if (on_) Publish(link, stamp, forwarded);
}

void SimLockstep::Publish(const std::string& component, const ros::Time& stamp, int commands) {
  rattle_msgs::SimAck msg;
  msg.header.stamp = stamp;
  msg.component = component;
  msg.commands = static_cast<std::uint8_t>(commands);
  msg.late_inputs = static_cast<std::uint32_t>(late_inputs_);
  pub_.publish(msg);
}

}  // namespace rattle
