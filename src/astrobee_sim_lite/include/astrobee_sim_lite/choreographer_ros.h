#pragma once
// Stand-in for the parts of FSW's choreographer below RATTLE: the latched flight mode on
// mob/flight_mode (initially the scenario's fsw.initial_flight_mode, "off" as on the ISS) and the latched
// inertia on mob/inertia (the scenario's fsw.inertia: Astrobee's configured mass, inertia and non-zero
// centre of mass, not the truth). mob/set_inertia (ff_msgs/SetInertia) replaces the inertia;
// mob/set_flight_mode (rattle_msgs/SetFlightMode) switches mode, standing in for the executive's
// setOperatingLimits. mob/state (ff_msgs/MotionState, latched) is IDLE; mob/stop (std_srvs/Trigger)
// plays a STOP motion goal as FSW's choreographer does it (mobility/choreographer/src/
// choreographer_nodelet.cc: publish the flight mode again, send its controller a STOP, enter STOPPING;
// STOPPED here after stop_settle seconds, where FSW waits for the controller's result).

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_msgs/FlightMode.h>
#include <ff_msgs/MotionState.h>
#include <ff_msgs/SetInertia.h>
#include <geometry_msgs/InertiaStamped.h>
#include <rattle_msgs/SetFlightMode.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <std_srvs/Trigger.h>

#include <string>

#include "rattle_core/flight_modes.h"
#include "rattle_core/rigid_body_model.h"
#include "rattle_ros/shared_publisher.h"

namespace astrobee_sim_lite {

// FlightMode message for a mode of the table (stamp untouched).
void FlightModeToMsg(const rattle::FlightModeSpec& mode, ff_msgs::FlightMode* msg);
// InertiaStamped for inertial parameters (principal axes; stamp untouched).
void InertiaToMsg(const rattle::InertialParams& p, geometry_msgs::InertiaStamped* msg);

class ChoreographerRos {
 public:
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  bool SetFlightMode(rattle_msgs::SetFlightMode::Request& req, rattle_msgs::SetFlightMode::Response& res);
  bool SetInertia(ff_msgs::SetInertia::Request& req, ff_msgs::SetInertia::Response& res);
  void PublishMode(const rattle::FlightModeSpec& mode);
  bool Stop(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void PublishState(std::int8_t state, const std::string& event);

  rattle::SharedPublisher<ff_msgs::FlightMode> pub_mode_;
  rattle::SharedPublisher<geometry_msgs::InertiaStamped> pub_inertia_;
  ros::Publisher pub_diag_;
  ros::ServiceServer srv_mode_, srv_inertia_, srv_stop_;
  ros::Publisher pub_state_;
  ros::Publisher pub_ctl_stop_;
  ros::Timer stopped_timer_;
  ros::NodeHandle nh_;
  double stop_settle_ = 2.0;  // STOPPING -> STOPPED after this [s]
  std::string mode_name_;     // the flight mode published last
  geometry_msgs::InertiaStamped inertia_msg_;
};

}  // namespace astrobee_sim_lite
