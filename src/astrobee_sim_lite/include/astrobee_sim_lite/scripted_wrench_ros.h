#pragma once
// Publishes a scripted body-wrench profile on gnc/ctl/command at 62.5 Hz (sim time), standing in
// for the controller until one runs. Segments come from ~segments: a list of
// [t_start, t_end, Fx, Fy, Fz, tx, ty, tz] (s, N, N m, body frame).

#include <ff_msgs/FamCommand.h>
#include <ros/ros.h>

#include <string>

#include "astrobee_sim_lite/wrench_profile.h"

namespace astrobee_sim_lite {

class ScriptedWrenchRos {
 public:
  // Reads ~segments and ~rate; returns false with a message naming the bad parameter.
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void Tick(const ros::TimerEvent& event);

  WrenchProfile profile_;
  ros::Publisher pub_;
  ros::Timer timer_;
  ff_msgs::FamCommand msg_;
};

}  // namespace astrobee_sim_lite
