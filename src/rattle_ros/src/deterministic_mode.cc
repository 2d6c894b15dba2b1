#include "rattle_ros/deterministic_mode.h"

#include <rattle_msgs/SimAck.h>

#include <algorithm>
#include <cmath>

#include "rattle_core/topics.h"

namespace rattle {

void DeterministicMode::Start(ros::NodeHandle nh, const std::string& component, bool ready_now,
                              const std::string& link) {
  on_ = nh.param<bool>(topics::kDeterministicParam, false);
  component_ = component;
  link_ = link;
  if (!on_) return;
  const std::string prefix = std::string(topics::kSimAck) + "/";
  pub_ = nh.advertise<rattle_msgs::SimAck>(prefix + component, 10, true);
  if (!link.empty()) link_pub_ = nh.advertise<rattle_msgs::SimAck>(prefix + link, 10, true);
  if (ready_now) Ready();
}

double FinalDrain(const ros::NodeHandle& nh) {
  double drain = kDeterministicFinalDrain;
  nh.param<double>(topics::kDeterministicDrainParam, drain, kDeterministicFinalDrain);
  return std::isfinite(drain) ? std::max(0.0, drain) : kDeterministicFinalDrain;
}

void DeterministicMode::Ready() {
  if (!on_ || ready_) return;
  ready_ = true;
  Publish(pub_, component_, rattle_msgs::SimAck::READY, ros::Time(0), 0);
}

void DeterministicMode::Ack(const ros::Time& stamp, int commands) {
  if (on_) Publish(pub_, component_, rattle_msgs::SimAck::ANSWER, stamp, commands);
}

void DeterministicMode::AnswerLink(const ros::Time& stamp, int forwarded) {
  if (on_ && !link_.empty()) Publish(link_pub_, link_, rattle_msgs::SimAck::ANSWER, stamp, forwarded);
}

void DeterministicMode::Publish(const SharedPublisher<rattle_msgs::SimAck>& pub, const std::string& component,
                                std::uint8_t kind, const ros::Time& stamp, int published) {
  rattle_msgs::SimAck msg;  // a local: components answer from several callback threads
  msg.header.stamp = stamp;
  msg.component = component;
  msg.kind = kind;
  msg.published = static_cast<std::uint16_t>(published);
  msg.late_inputs = static_cast<std::uint32_t>(late_inputs_);
  pub.publish(msg);
}

}  // namespace rattle
