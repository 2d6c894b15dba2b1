#pragma once
// A component's side of deterministic mode (library rattle_core_ros). The launch files set the parameter
// `sim_deterministic` in the robot's namespace; then the component answers every navigation update on
// sim/ack (rattle_msgs/SimAck) once it has done everything it does for it, decides only on navigation
// updates (their stamps are its clock, not ros::Time::now()), and takes other components' inputs through
// LaggedInput. The simulator waits for every answer before it steps on (astrobee_sim_lite's
// ~deterministic_components), so a run is the same on any machine, at any load and any speed.

#include <ros/ros.h>

#include <cstdint>
#include <string>

namespace rattle {

class SimLockstep {
 public:
  // Reads `sim_deterministic` from nh's namespace; when set, advertises sim/ack (latched) and, unless
  // `ready_now` is false, answers "ready" (SimAck::READY). The simulator starts once every component is ready: a
  // component whose start depends on latched inputs (the flight mode, ...) calls Ready() once it has them.
  void Start(ros::NodeHandle nh, const std::string& component, bool ready_now = true);
  void Ready();  // answers "ready" (once)
  bool on() const { return on_; }
  // This component has done all it does for the navigation update stamped `stamp`, having published
  // `commands` gnc/ctl/command messages for it. No-op unless on.
  void Ack(const ros::Time& stamp, int commands = 0);

 private:
  bool on_ = false;
  bool ready_ = false;
  std::string component_;
  ros::Publisher pub_;
};

}  // namespace rattle
