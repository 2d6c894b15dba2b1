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
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <topic_tools/shape_shifter.h>

#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

namespace rattle_bringup {

class BagRecorder {
 public:
  // Opens PATH.active (rosbag::BagException when it cannot) and subscribes to `topics` through `nh`.
  BagRecorder(ros::NodeHandle nh, const std::string& path, const std::vector<std::string>& topics, int queue);
  ~BagRecorder() { Close(); }
  // Unsubscribes, closes the bag and renames it; returns the number of messages written. Idempotent.
  std::size_t Close();
  std::size_t written();

 private:
  void Write(const std::string& topic, const ros::MessageEvent<topic_tools::ShapeShifter const>& event);

  std::string path_;
  rosbag::Bag bag_;
  std::mutex mutex_;
  std::vector<ros::Subscriber> subs_;
  std::size_t written_ = 0;
};

}  // namespace rattle_bringup
