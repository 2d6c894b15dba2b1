#pragma once
// ROS layer of the inverse FAM: hw/pmc/command, mob/flight_mode and mob/inertia in; the wrench the
// nozzles applied (about the told centre of mass, body frame, stamped with the PMC command) out on
// rattle/applied_wrench for RATTLE's estimator; hw/pmc/telemetry (the measured impeller speeds) keeps
// the modelled impeller speed honest (inverse_fam.h). Commands heard before mob/inertia give no wrench: they
// are counted and raised as INVERSE_FAM_STARVED in the heartbeat.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_hw_msgs/PmcCommand.h>
#include <ff_hw_msgs/PmcTelemetry.h>
#include <ff_msgs/FlightMode.h>
#include <geometry_msgs/InertiaStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/ros.h>

#include <array>
#include <cstdint>
#include <mutex>
#include <string>

#include "rattle_core/lagged_input.h"
#include "rattle_fsw_bridge/inverse_fam.h"
#include "rattle_ros/deterministic_mode.h"
#include "rattle_ros/heartbeat.h"
#include "rattle_ros/shared_publisher.h"

namespace rattle_fsw_bridge {

class InverseFamRos {
 public:
  void AttachHeartbeat(rattle::Heartbeat* heartbeat) { heartbeat_ = heartbeat; }
  // Subscribes and advertises; ~diagnostics_period. False naming a bad parameter.
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void OnPmcCommand(const ff_hw_msgs::PmcCommand::ConstPtr& msg);
  void OnPmcTelemetry(const ff_hw_msgs::PmcTelemetry::ConstPtr& msg);
  void OnFlightMode(const ff_msgs::FlightMode::ConstPtr& msg);
  void OnInertia(const geometry_msgs::InertiaStamped::ConstPtr& msg);
  void PublishDiagnostics(const ros::WallTimerEvent&);
  bool Reconstruct(const ff_hw_msgs::PmcCommand& msg);  // publishes the wrench; false when there is none
  void ObserveTelemetry(const std::array<std::uint8_t, rattle::fam::kModules>& counts, double t);

  std::mutex mutex_;
  InverseFam fam_;  // FSW's impeller ramp unless ~impeller_ramp_rate
  rattle::Heartbeat* heartbeat_ = nullptr;
  std::string config_error_;
  std::string trims_source_ = "none";  // where the nozzle trims came from
  std::uint64_t commands_ = 0, published_ = 0, without_inertia_ = 0, malformed_ = 0, speed_mismatch_ = 0, ramping_ = 0,
                bad_flight_modes_ = 0, bad_inertia_ = 0, telemetry_ = 0, speed_corrections_ = 0;
  double max_speed_correction_ = 0.0;  // [rad/s]
  std::string last_malformed_;
  rattle::SharedPublisher<geometry_msgs::WrenchStamped> pub_wrench_;
  ros::Publisher pub_diag_;
  ros::Subscriber sub_pmc_, sub_telemetry_, sub_mode_, sub_inertia_;
  ros::WallTimer diag_timer_;
  geometry_msgs::WrenchStamped wrench_msg_;
  // Deterministic mode: a link of the simulator's ~deterministic_chain (answers each nozzle command once its
  // wrench is out).
  rattle::DeterministicMode deterministic_;
  // The impeller telemetry, taken at the first command a lag after its stamp in every mode (it comes from the
  // PMCs, the commands from the FAM: which arrives first depends on the machine's timing), as the replay does.
  struct Telemetry {
    std::array<std::uint8_t, rattle::fam::kModules> counts;
    double t;
  };
  rattle::LaggedInput<Telemetry> telemetry_inputs_;
};

}  // namespace rattle_fsw_bridge
