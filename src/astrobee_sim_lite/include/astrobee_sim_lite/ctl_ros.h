#pragma once
// Stand-in for FSW's own controller (gnc/ctl): ON by default as on the robot; while enabled and the
// flight mode has the impellers on and control enabled, it holds the pose it had when it became active
// and commands gnc/ctl/command on every gnc/ekf. gnc/ctl/enable (std_srvs/SetBool) switches it. Two
// versions of FSW, by the scenario's fsw.ctl_version: "new" (gnc/ctl/src/ctl_ros.cc: the enable and the
// flight mode are separate flags, a flight mode never re-enables) and "old" (ctl.cc before the split:
// every mob/flight_mode re-enables it). gnc/ctl/stop (std_msgs/Empty, one-way like the action goal it stands
// in for: the gnc/control action's STOP, which FSW's choreographer sends on a STOP) holds from where it is.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_msgs/EkfState.h>
#include <ff_msgs/FamCommand.h>
#include <ff_msgs/FlightMode.h>
#include <geometry_msgs/InertiaStamped.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <std_srvs/SetBool.h>

#include <cstdint>
#include <mutex>
#include <string>

#include "astrobee_sim_lite/hold_controller.h"
#include "rattle_ros/deterministic_mode.h"
#include "rattle_ros/shared_publisher.h"

namespace astrobee_sim_lite {

class CtlRos {
 public:
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void EkfCallback(const ff_msgs::EkfState::ConstPtr& msg);
  bool Answer(const ff_msgs::EkfState& msg, const NavState& now);  // true: commanded
  void FlightModeCallback(const ff_msgs::FlightMode::ConstPtr& msg);
  void InertiaCallback(const geometry_msgs::InertiaStamped::ConstPtr& msg);
  bool Enable(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  void StopCallback(const std_msgs::Empty::ConstPtr& msg);
  void PublishDiagnostics(const ros::TimerEvent&);
  bool Active() const { return enabled_ && flight_enabled_; }

  std::mutex mutex_;
  HoldController hold_;
  rattle::FlightModeSpec gains_;          // from mob/flight_mode
  rattle::InertialParams inertia_;        // from mob/inertia (ISS defaults until heard)
  bool enabled_ = true;                   // gnc/ctl/enable
  double state_latency_ = 0.0;            // gnc/ekf's age when published [s] (the scenario's nav.latency)
  bool flight_enabled_ = false;           // flight mode: speed > 0 and control_enabled
  bool reenable_on_flight_mode_ = false;  // fsw.ctl_version "old"
  std::string mode_name_ = "none";
  std::uint64_t commands_ = 0, rejected_nonfinite_ = 0, enables_ = 0, disables_ = 0, stops_ = 0;
  rattle::SharedPublisher<ff_msgs::FamCommand> pub_command_;
  ros::Publisher pub_diag_;
  rattle::DeterministicMode deterministic_;  // deterministic mode: answers each gnc/ekf
  bool heard_mode_ = false, heard_inertia_ = false;
  ros::Subscriber sub_ekf_, sub_mode_, sub_inertia_;
  ros::ServiceServer srv_enable_;
  ros::Subscriber sub_stop_;
  ros::Timer diag_timer_;
  ff_msgs::FamCommand command_msg_;
};

}  // namespace astrobee_sim_lite
