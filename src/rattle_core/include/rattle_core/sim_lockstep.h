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
  // Answers "ready", and again every half second of wall time until sim time has started: in one process
  // the components share sim/ack's latched message, so a simulator that subscribes late would see only
  // the last component's.
  void Ready();
  bool on() const { return on_; }
  // This component has done all it does for the navigation update stamped `stamp`, having published
  // `commands` gnc/ctl/command messages for it. No-op unless on.
  void Ack(const ros::Time& stamp, int commands = 0);
  // As a link of the simulator's ~deterministic_chain named `link`: this component has done all it does
  // for the message stamped `stamp` that the link before it published, having published `forwarded`
  // messages for the next link. No-op unless on.
  void AnswerLink(const std::string& link, const ros::Time& stamp, int forwarded = 0);
  // The inputs from other components so far that arrived after the update they were due at (the sum of
  // LaggedInput::late()): sent with every answer.
  void set_late_inputs(std::uint64_t late) { late_inputs_ = late; }

 private:
  bool on_ = false;
  bool ready_ = false;
  ros::NodeHandle nh_;
  ros::WallTimer ready_timer_;
  std::string component_;
  std::uint64_t late_inputs_ = 0;
  ros::Publisher pub_;
  void Publish(const std::string& component, const ros::Time& stamp, int commands);
};

}  // namespace rattle
