#pragma once
// Records topics into a bag without dropping messages under load (rattle_record, and the Recorder nodelet
// that records from inside a nodelet manager).
//
// `rosbag record` subscribes with a queue of 100 messages per topic; at real_time_factor 5 a 125 Hz topic
// fills that in 0.16 s of wall time, so on a loaded machine (two runs at once on two cores) it loses
// messages, and a bag replayed through the estimator then no longer reproduces the live estimate. This
// recorder subscribes with a deep queue per topic, writes PATH.active and renames it to PATH when it closes
// (like rosbag record). Messages are written in arrival order: the node handle's callback queue should be
// served by one thread.
//
// A topic is given as "TOPIC" or "TOPIC TYPE". Without a type it is subscribed as bytes (ShapeShifter), which
// suits a recorder in a process of its own. With a type (one of TypedRecordings()), and `typed` set, it is
// subscribed as that type: a recorder inside the publishers' manager then gets the publisher's shared
// pointer (rattle_ros/shared_publisher.h) instead of making roscpp serialise every message for it and
// hand it over through its poll thread, a hop that cost a deterministic run about a third of its loop.
#include <ros/ros.h>
#include <topic_tools/shape_shifter.h>

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "rattle_bringup/bag_writer.h"

namespace rattle_bringup {

class BagRecorder {
 public:
  // Opens PATH.active (std::runtime_error when it cannot) and subscribes to `topics` through `nh`, those
  // with a type as that type when `typed`. std::invalid_argument, naming it, for a type that is not one of
  // TypedRecordings(), or an entry that is not "TOPIC" or "TOPIC TYPE".
  BagRecorder(ros::NodeHandle nh, const std::string& path, const std::vector<std::string>& topics, int queue,
              bool typed = false);
  ~BagRecorder() { Close(); }
  // Unsubscribes, closes the bag and renames it; returns the number of messages written. Idempotent.
  std::size_t Close();
  std::size_t written();
  // The message types a topic can be recorded as ("ff_msgs/EkfState", ...): those the simulator and RATTLE
  // publish as shared pointers (all but diagnostics and heartbeats).
  static std::vector<std::string> TypedRecordings();

 private:
  template <class M>
  void Write(const std::string& topic, const ros::MessageEvent<M const>& event);
  template <class M>
  static ros::Subscriber Subscribe(BagRecorder* recorder, ros::NodeHandle& nh, const std::string& topic,
                                   std::uint32_t queue);
  using Subscriber = ros::Subscriber (*)(BagRecorder*, ros::NodeHandle&, const std::string&, std::uint32_t);
  static const std::vector<std::pair<std::string, Subscriber>>& Recordings();

  std::string path_;
  BagWriter bag_;
  std::mutex mutex_;
  std::vector<ros::Subscriber> subs_;
  std::size_t written_ = 0;
};

}  // namespace rattle_bringup
