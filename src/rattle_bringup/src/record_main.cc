// rattle_record: records topics into a bag without dropping messages under load (bag_recorder.h), in a
// process of its own; ~queue (default 50000) messages per topic.
//   rosrun rattle_bringup rattle_record _bag:=/abs/run.bag _topics:="[/clock, gnc/ekf, ...]"
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "rattle_bringup/bag_recorder.h"
#include "rattle_core/settings_table.h"
#include "rattle_ros/ros_diagnostics.h"
#include "rattle_ros/ros_params.h"

namespace {

std::atomic<bool> g_stop{false};
void OnSigint(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  // Our own SIGINT handler: on Ctrl-C / roslaunch's shutdown the messages already sent to us (still in the
  // sockets and the callback queue) are written before the bag closes, so a bag ends where the run did.
  ros::init(argc, argv, "rattle_record", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, OnSigint);
  ros::NodeHandle pnh("~");
  std::string path;
  std::vector<std::string> topics;
  int queue = 50000;
  try {
    rattle::SettingsTable table(rattle::ParamPrefix(pnh));
    table.Add("bag", &path);
    table.Add("topics", &topics);
    table.Add("queue", &queue, rattle::Range::AtLeast(1));
    table.Load(rattle::PrivateParams(pnh));
  } catch (const rattle::SettingsError& e) {
    // Like every RATTLE node: the error on diagnostics, once a second, until shut down.
    ROS_FATAL("rattle_record: configuration error: %s", e.what());
    ros::NodeHandle nh;
    ros::Publisher pub = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 1);
    diagnostic_msgs::DiagnosticArray array;
    array.status.push_back(rattle::ConfigErrorStatus("rattle_bringup/record", e.what()));
    const ros::WallTimer timer = nh.createWallTimer(ros::WallDuration(1.0), [&](const ros::WallTimerEvent&) {
      array.header.stamp = ros::Time::now();
      pub.publish(array);
    });
    ros::spin();
    return 2;
  }
  if (path.empty() || topics.empty()) {
    ROS_FATAL("rattle_record: ~bag (a file path) and ~topics (a non-empty list) are required");
    return 2;
  }
  try {
    rattle_bringup::BagRecorder recorder(ros::NodeHandle(), path, topics, queue);
    ros::AsyncSpinner spinner(1);  // one thread: messages are written in arrival order
    spinner.start();
    ROS_INFO("rattle_record: recording %zu topics into %s", topics.size(), path.c_str());
    while (ros::ok() && !g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    // Drain: until nothing has arrived for 0.3 s (at most 5 s).
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    std::size_t seen = recorder.written();
    auto quiet_since = std::chrono::steady_clock::now();
    while (ros::ok() && std::chrono::steady_clock::now() < give_up &&
           std::chrono::steady_clock::now() - quiet_since < std::chrono::milliseconds(300)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      const std::size_t now_written = recorder.written();
      if (now_written != seen) {
        seen = now_written;
        quiet_since = std::chrono::steady_clock::now();
      }
    }
    spinner.stop();
    const std::size_t n = recorder.Close();
    std::printf("rattle_record: wrote %zu messages to %s\n", n, path.c_str());
    ros::shutdown();
  } catch (const std::runtime_error& e) {  // the bag cannot be created
    ROS_FATAL("rattle_record: %s: %s", path.c_str(), e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // a bad ~topics entry
    ROS_FATAL("rattle_record: %s", e.what());
    return 2;
  }
  return 0;
}
