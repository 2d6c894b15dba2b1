#include "rattle_bringup/bag_recorder.h"

#include <algorithm>
#include <cstdio>

namespace rattle_bringup {

BagRecorder::BagRecorder(ros::NodeHandle nh, const std::string& path, const std::vector<std::string>& topics,
                         int queue)
    : path_(path) {
  bag_.open(path_ + ".active", rosbag::bagmode::Write);
  for (const std::string& topic : topics) {
    const std::string resolved = nh.resolveName(topic);
    subs_.push_back(nh.subscribe<topic_tools::ShapeShifter>(
        resolved, static_cast<uint32_t>(queue),
        [this, resolved](const ros::MessageEvent<topic_tools::ShapeShifter const>& event) { Write(resolved, event); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }
}

std::size_t BagRecorder::Close() {
  std::vector<ros::Subscriber> subs;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    subs.swap(subs_);
  }
  subs.clear();  // outside the lock: a callback in flight may be waiting for it
  std::lock_guard<std::mutex> lock(mutex_);
  if (!bag_.isOpen()) return written_;
  bag_.close();
  std::rename((path_ + ".active").c_str(), path_.c_str());
  return written_;
}

std::size_t BagRecorder::written() {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

void BagRecorder::Write(const std::string& topic, const ros::MessageEvent<topic_tools::ShapeShifter const>& event) {
  // Bag time as rosbag record's: the clock on receipt (sim time once /clock runs; messages before the first
  // clock tick get the smallest time a bag can hold).
  const ros::Time t = std::max(event.getReceiptTime(), ros::TIME_MIN);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!bag_.isOpen()) return;
  try {
    bag_.write(topic, t, event.getConstMessage(), event.getConnectionHeaderPtr());
    ++written_;
  } catch (const rosbag::BagException& e) {
    ROS_ERROR_THROTTLE(5.0, "rattle_record: %s: message on %s not written: %s", path_.c_str(), topic.c_str(), e.what());
  }
}

}  // namespace rattle_bringup
