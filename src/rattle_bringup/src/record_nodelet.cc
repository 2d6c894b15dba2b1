// rattle_bringup/Recorder: bag_recorder.h as a nodelet, for a run whose nodelets all share one manager
// (rattle run --deterministic, rattle campaign): the messages reach it intraprocess, without the TCP sends
// and context switches a recorder process costs every publisher (a quarter of such a run's wall time).
// Same parameters as rattle_record (~bag, ~topics, ~queue); the bag is closed when the nodelet is unloaded
// or its manager exits. In deterministic mode (sim_deterministic in ~robot_ns) it tells the simulator it is
// ready once subscribed (the simulator's ~deterministic_ready_only), so the first messages are recorded.
// Its subscriptions have a callback queue of their own, which one thread empties every 5 ms of wall time:
// served by the manager's threads, each of the ~15 messages of a navigation update woke two of them (the
// manager's dispatcher, then a worker), which cost a deterministic run a fifth of its loop.
#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <string>
#include <thread>
#include <vector>

#include "rattle_bringup/bag_recorder.h"
#include "rattle_core/settings_table.h"
#include "rattle_ros/deterministic_mode.h"
#include "rattle_ros/ros_params.h"

namespace rattle_bringup {

class RecorderNodelet : public nodelet::Nodelet {
 public:
  ~RecorderNodelet() override {
    stop_ = true;
    if (watcher_.joinable()) watcher_.join();
    Close();
  }

 private:
  void onInit() override {
    ros::NodeHandle pnh = getPrivateNodeHandle();
    std::vector<std::string> topics;
    int queue = 50000;
    std::string robot_ns = "/";  // where sim_deterministic is (the robot's namespace, absolute)
    try {
      rattle::SettingsTable table(rattle::ParamPrefix(pnh));
      table.Add("bag", &path_);
      table.Add("topics", &topics);
      table.Add("queue", &queue, rattle::Range::AtLeast(1));
      table.Add("robot_ns", &robot_ns);
      table.Load(rattle::PrivateParams(pnh));
      if (path_.empty() || topics.empty()) {
        throw rattle::SettingsError("bag", "~bag (a file path) and ~topics (a non-empty list) are required");
      }
      ros::NodeHandle nh(getNodeHandle());
      nh.setCallbackQueue(&queue_);
      recorder_ = std::make_unique<BagRecorder>(nh, path_, topics, queue, /*typed=*/true);
    } catch (const std::exception& e) {
      // No bag means no run: the manager goes down and the launch fails visibly.
      NODELET_FATAL_STREAM("rattle_bringup/Recorder: " << e.what());
      ros::requestShutdown();
      return;
    }
    deterministic_.Start(ros::NodeHandle(robot_ns), "record");  // subscribed: ready
    // The bag is closed as soon as ROS shuts down, not when the manager gets round to unloading this
    // nodelet (after the others: a nodelet slow to go would leave no bag).
    watcher_ = std::thread([this] {
      while (!stop_ && ros::ok()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        queue_.callAvailable(ros::WallDuration(0));
      }
      queue_.callAvailable(ros::WallDuration(0));
      if (!stop_) Close();
    });
    NODELET_INFO_STREAM("rattle_bringup/Recorder: recording " << topics.size() << " topics into " << path_);
  }

  void Close() {
    std::lock_guard<std::mutex> lock(close_mutex_);
    if (!recorder_ || closed_) return;
    closed_ = true;
    const std::size_t n = recorder_->Close();
    std::printf("rattle_bringup/Recorder: wrote %zu messages to %s\n", n, path_.c_str());
  }

  std::string path_;
  ros::CallbackQueue queue_;  // declared before recorder_: it outlives the subscriptions that feed it
  std::unique_ptr<BagRecorder> recorder_;
  std::atomic<bool> stop_{false};
  std::mutex close_mutex_;
  bool closed_ = false;
  std::thread watcher_;
  rattle::DeterministicMode deterministic_;
};

}  // namespace rattle_bringup

PLUGINLIB_EXPORT_CLASS(rattle_bringup::RecorderNodelet, nodelet::Nodelet)
