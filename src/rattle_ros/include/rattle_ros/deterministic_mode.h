#pragma once
// A component's side of deterministic mode (library rattle_ros). The launch files set the parameter
// `sim_deterministic` in the robot's namespace; then the component answers every navigation update on
// sim/ack (rattle_msgs/SimAck) once it has done everything it does for it, decides only on navigation
// updates (their stamps are its clock, not ros::Time::now()), and takes other components' inputs through
// ComponentInputs. The simulator waits for every answer before it steps on (astrobee_sim_lite's
// ~deterministic_components), so a run is the same on any machine, at any load and any speed.

#include <rattle_msgs/SimAck.h>
#include <ros/ros.h>

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>

#include "rattle_ros/shared_publisher.h"

namespace rattle {

// [s wall] The end of a deterministic run (the coordinator's DONE or FAULT, the simulator's stop_time): the
// simulator stands at its last update and ROS is shut down this long after, once the other components'
// answers to that update have reached a recorder, so every run's bag ends with the same messages.
constexpr double kDeterministicFinalDrain = 1.0;
// The drain of this run: `sim_deterministic_drain` in nh's namespace (the launch sets 0.25 s when every
// component and the recorder share one manager, where messages are delivered as they are published and the
// recorder empties its queue every 5 ms), else kDeterministicFinalDrain; never negative.
double FinalDrain(const ros::NodeHandle& nh);

class DeterministicMode {
 public:
  // Reads `sim_deterministic` from nh's namespace; when set, advertises sim/ack/<component> (latched; and
  // sim/ack/<link> when this component is also the chain link `link`) and, unless `ready_now` is false,
  // answers "ready" (SimAck::READY). The simulator starts once every component is ready: a component whose
  // start depends on latched inputs (the flight mode, ...) calls Ready() once it has them. A topic per
  // component: a late subscriber gets every component's latest answer, and a component that waits for
  // one other (the hand-over for FSW's controller) reads only that one's.
  void Start(ros::NodeHandle nh, const std::string& component, bool ready_now = true, const std::string& link = "");
  void Ready();
  bool on() const { return on_; }
  // This component has done all it does for the navigation update stamped `stamp`, having published
  // `commands` gnc/ctl/command messages for it. No-op unless on.
  void Ack(const ros::Time& stamp, int commands = 0);
  // As the link of the simulator's ~deterministic_chain named in Start: this component has done all it does
  // for the message stamped `stamp` that the link before it published, having published `forwarded`
  // messages for the next link. No-op unless on.
  void AnswerLink(const ros::Time& stamp, int forwarded = 0);
  // The inputs from other components so far that arrived after the update they were due at (the sum of
  // ComponentInputs::late()): sent with every answer.
  void set_late_inputs(std::uint64_t late) { late_inputs_ = late; }

 private:
  bool on_ = false;
  bool ready_ = false;
  std::string component_, link_;
  std::uint64_t late_inputs_ = 0;
  SharedPublisher<rattle_msgs::SimAck> pub_, link_pub_;
  void Publish(const SharedPublisher<rattle_msgs::SimAck>& pub, const std::string& component, std::uint8_t kind,
               const ros::Time& stamp, int published);
};

// The worker thread of a component that solves away from its callbacks (the planners: waiting in the
// gnc/ekf callback held one of the nodelet manager's threads, and every queue it serves, for the seconds a
// plan can take). Paced, the worker runs as soon as there is work. In deterministic mode a navigation update
// with work due is answered by the worker once the work is out: the update Owes its answer, which releases
// the worker, and the worker answers whenever no work is left. Used under the component's mutex.
class WorkerGate {
 public:
  explicit WorkerGate(DeterministicMode* mode) : mode_(mode) {}

  // The navigation update stamped `stamp` is the worker's to answer (the caller then notifies the worker).
  void Owe(const ros::Time& stamp) {
    stamp_ = stamp;
    owed_ = true;
    released_ = true;
  }
  bool owed() const { return owed_; }

  // The worker's wait on `wake`, `lock` held: true once there is work (`has_work()`; in deterministic mode
  // only once an update released it), false once `stop()`. An owed answer goes out whenever no work is left,
  // `lock` released meanwhile.
  template <typename Stop, typename HasWork>
  bool WaitForWork(std::unique_lock<std::mutex>* lock, std::condition_variable* wake, Stop stop, HasWork has_work) {
    while (true) {
      const auto settle = [&] { return owed_ && !has_work(); };
      if (settle()) {
        released_ = false;
        owed_ = false;
        const ros::Time stamp = stamp_;
        lock->unlock();
        mode_->Ack(stamp);
        lock->lock();
        continue;
      }
      wake->wait(*lock, [&] { return stop() || settle() || (has_work() && (released_ || !mode_->on())); });
      if (stop()) return false;  // (stopping: an update still owed goes unanswered; ROS is shutting down)
      if (settle()) continue;
      return true;
    }
  }

 private:
  DeterministicMode* mode_;
  bool owed_ = false;
  bool released_ = false;
  ros::Time stamp_;
};

}  // namespace rattle
