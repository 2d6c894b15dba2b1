#include "rattle_bringup/bag_recorder.h"

#include <ff_hw_msgs/PmcCommand.h>
#include <ff_hw_msgs/PmcState.h>
#include <ff_hw_msgs/PmcTelemetry.h>
#include <ff_msgs/ControlState.h>
#include <ff_msgs/EkfState.h>
#include <ff_msgs/FamCommand.h>
#include <ff_msgs/FlightMode.h>
#include <geometry_msgs/InertiaStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <rattle_msgs/ComEstimate.h>
#include <rattle_msgs/EllipsoidArray.h>
#include <rattle_msgs/Event.h>
#include <rattle_msgs/Handover.h>
#include <rattle_msgs/InfoWeights.h>
#include <rattle_msgs/ParamEstimate.h>
#include <rattle_msgs/Plan.h>
#include <rattle_msgs/Status.h>
#include <rattle_msgs/ThrustCalibration.h>
#include <rattle_msgs/Tube.h>
#include <rattle_msgs/TubeState.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rattle_bringup {

namespace {

// "TOPIC" or "TOPIC TYPE".
std::pair<std::string, std::string> TopicAndType(const std::string& entry) {
  std::istringstream in(entry);
  std::string topic, type, extra;
  in >> topic >> type >> extra;
  if (topic.empty() || !extra.empty()) {
    throw std::invalid_argument("~topics: \"" + entry + "\" is not \"TOPIC\" or \"TOPIC TYPE\"");
  }
  return {topic, type};
}

// A connection header for a message that came without one.
template <class M>
std::map<std::string, std::string> ConnectionFields(const M&) {
  return {{"type", ros::message_traits::datatype<M>()},
          {"md5sum", ros::message_traits::md5sum<M>()},
          {"message_definition", ros::message_traits::definition<M>()}};
}

std::map<std::string, std::string> ConnectionFields(const topic_tools::ShapeShifter& msg) {
  return {{"type", msg.getDataType()}, {"md5sum", msg.getMD5Sum()}, {"message_definition", msg.getMessageDefinition()}};
}

}  // namespace

template <class M>
ros::Subscriber BagRecorder::Subscribe(BagRecorder* recorder, ros::NodeHandle& nh, const std::string& topic,
                                       std::uint32_t queue) {
  return nh.subscribe<M>(
      topic, queue, [recorder, topic](const ros::MessageEvent<M const>& event) { recorder->Write(topic, event); },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
}

const std::vector<std::pair<std::string, BagRecorder::Subscriber>>& BagRecorder::Recordings() {
  static const std::vector<std::pair<std::string, Subscriber>> recordings = {
      {ros::message_traits::datatype<rosgraph_msgs::Clock>(), &Subscribe<rosgraph_msgs::Clock>},
      {ros::message_traits::datatype<ff_msgs::EkfState>(), &Subscribe<ff_msgs::EkfState>},
      {ros::message_traits::datatype<ff_msgs::FamCommand>(), &Subscribe<ff_msgs::FamCommand>},
      {ros::message_traits::datatype<ff_msgs::ControlState>(), &Subscribe<ff_msgs::ControlState>},
      {ros::message_traits::datatype<ff_hw_msgs::PmcCommand>(), &Subscribe<ff_hw_msgs::PmcCommand>},
      {ros::message_traits::datatype<ff_hw_msgs::PmcTelemetry>(), &Subscribe<ff_hw_msgs::PmcTelemetry>},
      {ros::message_traits::datatype<geometry_msgs::PoseStamped>(), &Subscribe<geometry_msgs::PoseStamped>},
      {ros::message_traits::datatype<geometry_msgs::TwistStamped>(), &Subscribe<geometry_msgs::TwistStamped>},
      {ros::message_traits::datatype<geometry_msgs::WrenchStamped>(), &Subscribe<geometry_msgs::WrenchStamped>},
      {ros::message_traits::datatype<geometry_msgs::InertiaStamped>(), &Subscribe<geometry_msgs::InertiaStamped>},
      {ros::message_traits::datatype<sensor_msgs::Imu>(), &Subscribe<sensor_msgs::Imu>},
      {ros::message_traits::datatype<rattle_msgs::ParamEstimate>(), &Subscribe<rattle_msgs::ParamEstimate>},
      {ros::message_traits::datatype<rattle_msgs::ComEstimate>(), &Subscribe<rattle_msgs::ComEstimate>},
      {ros::message_traits::datatype<rattle_msgs::ThrustCalibration>(), &Subscribe<rattle_msgs::ThrustCalibration>},
      {ros::message_traits::datatype<rattle_msgs::TubeState>(), &Subscribe<rattle_msgs::TubeState>},
      {ros::message_traits::datatype<ff_hw_msgs::PmcState>(), &Subscribe<ff_hw_msgs::PmcState>},
      {ros::message_traits::datatype<ff_msgs::FlightMode>(), &Subscribe<ff_msgs::FlightMode>},
      {ros::message_traits::datatype<rattle_msgs::EllipsoidArray>(), &Subscribe<rattle_msgs::EllipsoidArray>},
      {ros::message_traits::datatype<rattle_msgs::Plan>(), &Subscribe<rattle_msgs::Plan>},
      {ros::message_traits::datatype<rattle_msgs::InfoWeights>(), &Subscribe<rattle_msgs::InfoWeights>},
      {ros::message_traits::datatype<rattle_msgs::Tube>(), &Subscribe<rattle_msgs::Tube>},
      {ros::message_traits::datatype<rattle_msgs::Status>(), &Subscribe<rattle_msgs::Status>},
      {ros::message_traits::datatype<rattle_msgs::Event>(), &Subscribe<rattle_msgs::Event>},
      {ros::message_traits::datatype<rattle_msgs::Handover>(), &Subscribe<rattle_msgs::Handover>},
      {ros::message_traits::datatype<visualization_msgs::MarkerArray>(), &Subscribe<visualization_msgs::MarkerArray>},
  };
  return recordings;
}

std::vector<std::string> BagRecorder::TypedRecordings() {
  std::vector<std::string> types;
  for (const auto& r : Recordings()) types.push_back(r.first);
  return types;
}

BagRecorder::BagRecorder(ros::NodeHandle nh, const std::string& path, const std::vector<std::string>& topics, int queue,
                         bool typed)
    : path_(path) {
  // Every entry checked before the bag is opened: a bad list leaves no file behind.
  std::vector<std::pair<std::string, Subscriber>> plan;
  for (const std::string& entry : topics) {
    const auto topic_type = TopicAndType(entry);
    Subscriber subscribe = &Subscribe<topic_tools::ShapeShifter>;
    if (!topic_type.second.empty()) {
      const auto& recordings = Recordings();
      const auto it = std::find_if(recordings.begin(), recordings.end(),
                                   [&](const auto& r) { return r.first == topic_type.second; });
      if (it == recordings.end()) {
        std::string known;
        for (const auto& r : recordings) known += (known.empty() ? "" : ", ") + r.first;
        throw std::invalid_argument("~topics: " + topic_type.first + " cannot be recorded as " + topic_type.second +
                                    " (types: " + known + "; or give no type)");
      }
      if (typed) subscribe = it->second;
    }
    plan.emplace_back(nh.resolveName(topic_type.first), subscribe);
  }
  bag_.Open(path_ + ".active");
  for (const auto& p : plan) subs_.push_back(p.second(this, nh, p.first, static_cast<std::uint32_t>(queue)));
}

std::size_t BagRecorder::Close() {
  std::vector<ros::Subscriber> subs;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    subs.swap(subs_);
  }
  subs.clear();  // outside the lock: a callback in flight may be waiting for it
  std::lock_guard<std::mutex> lock(mutex_);
  if (!bag_.is_open()) return written_;
  try {
    bag_.Close();
  } catch (const std::runtime_error& e) {
    ROS_ERROR("rattle_record: %s", e.what());  // the bag stays PATH.active: not a complete recording
    return written_;
  }
  std::rename((path_ + ".active").c_str(), path_.c_str());
  return written_;
}

std::size_t BagRecorder::written() {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

template <class M>
void BagRecorder::Write(const std::string& topic, const ros::MessageEvent<M const>& event) {
  // Bag time as rosbag record's: the clock on receipt (sim time once /clock runs; messages before the first
  // clock tick get the smallest time a bag can hold).
  const ros::Time t = std::max(event.getReceiptTime(), ros::TIME_MIN);
  const M& msg = *event.getConstMessage();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!bag_.is_open()) return;
  try {
    const std::uint32_t n = ros::serialization::serializationLength(msg);
    ros::serialization::OStream out(bag_.Reserve(n), n);
    ros::serialization::serialize(out, msg);
    const auto header = event.getConnectionHeaderPtr();
    bag_.Write(topic, t, header ? *header : ConnectionFields(msg));
    ++written_;
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "rattle_record: %s: message on %s not written: %s", path_.c_str(), topic.c_str(), e.what());
  }
}

}  // namespace rattle_bringup
