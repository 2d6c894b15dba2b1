#pragma once
// The hand-over's service calls (mob/set_flight_mode, gnc/ctl/enable) on a thread of their own. A ROS 1
// service call blocks, and a nodelet that blocks in a callback can starve the server it is calling when
// both run in one nodelet manager (the manager hands a nodelet's queue to one worker thread, which may be
// the blocked one): seen as a hang of gnc/ctl/enable with FSW's controller stand-in in the simulator's
// manager. The thread owns only shared state, so the owner can be destroyed while a call is in flight.

#include <ros/ros.h>

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace rattle_fsw_bridge {

class ServiceCaller {
 public:
  enum class Call { kSetFlightMode, kEnableFswCtl, kDisableFswCtl };
  struct Result {
    Call call;
    double t = 0.0;       // ROS time the call was asked for
    bool ok = false;      // the service answered success
    std::string message;  // its message, or why there was no answer
  };

  // `flight_mode` is what kSetFlightMode asks for; `on_result` runs on the caller thread.
  ServiceCaller(ros::NodeHandle nh, std::string flight_mode, std::function<void(const Result&)> on_result);
  // Stops reporting results; waits up to `drain` seconds for calls still queued (a final enable, say).
  ~ServiceCaller();

  // Queues a call unless one is queued or in flight (the hand-over retries on its own schedule).
  // Returns whether it was queued.
  bool Request(Call call, double t);
  // Queues a call after any others, even when busy (the final hand-back).
  void RequestAlways(Call call, double t);

  double drain = 1.0;  // [s wall]

 private:
  struct Shared;
  static void Run(std::shared_ptr<Shared> shared);
  std::shared_ptr<Shared> shared_;
  std::thread thread_;
};

}  // namespace rattle_fsw_bridge
