#pragma once
// Stand-in for FSW's FAM nodelet (gnc/fam): gnc/ctl/command + mob/flight_mode (speed gain) +
// mob/inertia (centre of mass) -> hw/pmc/command. Like FSW's, it commands nothing until it has heard
// mob/inertia. Saturated commands and their shortfall are reported on diagnostics.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_hw_msgs/PmcCommand.h>
#include <ff_msgs/FamCommand.h>
#include <ff_msgs/FlightMode.h>
#include <geometry_msgs/InertiaStamped.h>
#include <ros/ros.h>

#include <cstdint>
#include <mutex>
#include <string>

#include "rattle_core/fam_model.h"
#include "rattle_ros/shared_publisher.h"

namespace astrobee_sim_lite {

class FamRos {
 public:
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void CommandCallback(const ff_msgs::FamCommand::ConstPtr& msg);
  void FlightModeCallback(const ff_msgs::FlightMode::ConstPtr& msg);
  void InertiaCallback(const geometry_msgs::InertiaStamped::ConstPtr& msg);
  void PublishDiagnostics(const ros::TimerEvent&);

  std::mutex mutex_;
  rattle::fam::FamAllocator fam_;
  int speed_gain_ = 0;
  bool inertia_received_ = false;
  std::uint64_t commands_ = 0, waiting_for_inertia_ = 0, rejected_nonfinite_ = 0, bad_speed_ = 0, saturated_ = 0;
  double last_shortfall_ = 0.0;  // |commanded - achievable| of the last saturated command [N, N m]
  rattle::SharedPublisher<ff_hw_msgs::PmcCommand> pub_pmc_;
  ros::Publisher pub_diag_;
  ros::Subscriber sub_command_, sub_mode_, sub_inertia_;
  ros::Timer diag_timer_;
  ff_hw_msgs::PmcCommand pmc_msg_;
};

}  // namespace astrobee_sim_lite
