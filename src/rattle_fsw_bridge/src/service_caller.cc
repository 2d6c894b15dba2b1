#include "rattle_fsw_bridge/service_caller.h"

#include <rattle_msgs/SetFlightMode.h>
#include <std_srvs/SetBool.h>

#include <chrono>
#include <utility>

#include "rattle_core/topics.h"

namespace rattle_fsw_bridge {

namespace topics = rattle::topics;

struct ServiceCaller::Shared {
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<std::pair<Call, double>> queue;
  bool busy = false;
  bool stop = false;
  bool reporting = false;                        // on_result running (the owner waits for it)
  std::function<void(const Result&)> on_result;  // cleared (under mutex) when the owner goes
  ros::ServiceClient set_mode, ctl_enable;
  std::string flight_mode;
};

ServiceCaller::ServiceCaller(ros::NodeHandle nh, std::string flight_mode, std::function<void(const Result&)> on_result)
    : shared_(std::make_shared<Shared>()) {
  shared_->set_mode = nh.serviceClient<rattle_msgs::SetFlightMode>(topics::kMobSetFlightMode);
  shared_->ctl_enable = nh.serviceClient<std_srvs::SetBool>(topics::kGncCtlEnable);
  shared_->flight_mode = std::move(flight_mode);
  shared_->on_result = std::move(on_result);
  thread_ = std::thread(&ServiceCaller::Run, shared_);
}

ServiceCaller::~ServiceCaller() {
  std::unique_lock<std::mutex> lock(shared_->mutex);
  shared_->on_result = nullptr;
  shared_->cv.wait(lock, [this] { return !shared_->reporting; });
  shared_->cv.wait_for(lock, std::chrono::duration<double>(drain),
                       [this] { return shared_->queue.empty() && !shared_->busy; });
  shared_->stop = true;
  const bool idle = !shared_->busy;
  lock.unlock();
  shared_->cv.notify_all();
  // A call that never returns (its server gone with ROS shutting down) must not hang the unload: the
  // thread holds only the shared state and ends when the call does.
  if (idle) {
    thread_.join();
  } else {
    thread_.detach();
  }
}

bool ServiceCaller::Request(Call call, double t) {
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    if (shared_->busy || !shared_->queue.empty()) return false;
    shared_->queue.emplace_back(call, t);
  }
  shared_->cv.notify_all();
  return true;
}

void ServiceCaller::RequestAlways(Call call, double t) {
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->queue.emplace_back(call, t);
  }
  shared_->cv.notify_all();
}

void ServiceCaller::Run(std::shared_ptr<Shared> s) {
  std::unique_lock<std::mutex> lock(s->mutex);
  for (;;) {
    s->cv.wait(lock, [&] { return s->stop || !s->queue.empty(); });
    if (s->queue.empty()) return;  // stopped and drained
    const auto [call, t] = s->queue.front();
    s->queue.pop_front();
    s->busy = true;
    lock.unlock();
    Result r{call, t, false, ""};
    if (call == Call::kSetFlightMode) {
      rattle_msgs::SetFlightMode srv;
      srv.request.name = s->flight_mode;
      if (s->set_mode.call(srv)) {
        r.ok = srv.response.success;
        r.message = srv.response.message;
      } else {
        r.message = std::string(topics::kMobSetFlightMode) + " not available";
      }
    } else {
      std_srvs::SetBool srv;
      srv.request.data = call == Call::kEnableFswCtl;
      if (s->ctl_enable.call(srv)) {
        r.ok = srv.response.success;
        r.message = srv.response.message;
      } else {
        r.message = std::string(topics::kGncCtlEnable) + " not available";
      }
    }
    lock.lock();
    s->busy = false;
    if (s->on_result) {
      s->reporting = true;
      const auto report = s->on_result;
      lock.unlock();
      report(r);
      lock.lock();
      s->reporting = false;
    }
    s->cv.notify_all();
    if (s->stop && s->queue.empty()) return;
  }
}

}  // namespace rattle_fsw_bridge
