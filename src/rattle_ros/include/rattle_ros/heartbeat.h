#pragma once
// A node's ff_msgs/Heartbeat, as FSW's ff_util::FreeFlyerNodelet sends it (library rattle_ros):
// on `heartbeat` at 1 Hz of wall time (FSW's sys_monitor times heartbeats out after 1.1 s), with the
// node's name, the nodelet manager it runs in, and the faults it currently has. A raised fault is
// published at once, as FSW does, and again with every heartbeat until cleared. The first heartbeat goes
// out 50 ms after Start, not a period later: a deterministic run's hand-over waits for the controller's
// first heartbeat before the simulator starts. Thread-safe.

#include <ff_msgs/Heartbeat.h>
#include <ros/ros.h>

#include <cstdint>
#include <mutex>
#include <string>

namespace rattle {

class Heartbeat {
 public:
  // Advertises FSW's heartbeat topic on nh and starts the timer. `node`: the nodelet's name without
  // namespace (FSW's fault tables are keyed by it).
  void Start(ros::NodeHandle nh, const std::string& node, double rate = 1.0);
  // Adds fault `id` (or updates its message) and publishes now. Messages are cut to 128 characters as FSW does.
  void Raise(std::uint32_t id, const std::string& message);
  // Removes fault `id` if present (publishes now when it was).
  void Clear(std::uint32_t id);
  bool Has(std::uint32_t id) const;

 private:
  void Publish();  // under mutex_

  mutable std::mutex mutex_;
  ff_msgs::Heartbeat msg_;
  ros::Publisher pub_;
  ros::WallTimer first_, timer_;
};

}  // namespace rattle
