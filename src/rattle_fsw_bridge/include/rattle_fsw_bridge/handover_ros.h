#pragma once
// ROS layer of the hand-over (rattle_fsw_bridge/handover.h): mob/flight_mode, mob/inertia, hw/pmc/state,
// hw/pmc/telemetry, hw/pmc/command, mob/state (FSW's choreographer, read as bytes: its MD5 differs between
// FSW's versions), heartbeat (RATTLE's controller's and coordinator's), gnc/ctl/command (RATTLE's only:
// the publisher must be the manager RATTLE's controller heartbeats from) and the coordinator's
// rattle/status in; service calls to mob/set_flight_mode (rattle_msgs/SetFlightMode: the simulator's
// choreographer stand-in; on the robot set ~set_flight_mode false and the operator sets it) and
// gnc/ctl/enable (std_srvs/SetBool, FSW's controller); rattle/fsw/handover (latched, on every change) and
// /diagnostics out. The state machine steps on a 50 Hz ROS-time timer, so the command watchdog runs in
// the bridge, not in the nodes that might die. On unload it hands back to FSW's controller.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_hw_msgs/PmcCommand.h>
#include <ff_hw_msgs/PmcState.h>
#include <ff_hw_msgs/PmcTelemetry.h>
#include <ff_msgs/EkfState.h>
#include <ff_msgs/FamCommand.h>
#include <ff_msgs/FlightMode.h>
#include <ff_msgs/Heartbeat.h>
#include <geometry_msgs/InertiaStamped.h>
#include <rattle_msgs/Handover.h>
#include <rattle_msgs/SimAck.h>
#include <rattle_msgs/Status.h>
#include <ros/ros.h>
#include <topic_tools/shape_shifter.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "rattle_core/component_inputs.h"
#include "rattle_fsw_bridge/handover.h"
#include "rattle_fsw_bridge/service_caller.h"
#include "rattle_ros/deterministic_mode.h"
#include "rattle_ros/heartbeat.h"
#include "rattle_ros/shared_publisher.h"

namespace rattle_fsw_bridge {

class HandoverRos {
 public:
  ~HandoverRos();
  void AttachHeartbeat(rattle::Heartbeat* heartbeat) { heartbeat_ = heartbeat; }
  // Reads the HandoverSettings keys (and ~coordinator, the node name whose rattle/status ends a run).
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void OnFlightMode(const ff_msgs::FlightMode::ConstPtr& msg);
  void OnInertia(const geometry_msgs::InertiaStamped::ConstPtr& msg);
  void OnPmcState(const ff_hw_msgs::PmcState::ConstPtr& msg);
  void OnHeartbeat(const ff_msgs::Heartbeat::ConstPtr& msg);
  void OnPmcTelemetry(const ff_hw_msgs::PmcTelemetry::ConstPtr& msg);
  void OnPmcCommand(const ff_hw_msgs::PmcCommand::ConstPtr& msg);
  void OnMobilityState(const topic_tools::ShapeShifter::ConstPtr& msg);
  void OnCommand(const ros::MessageEvent<ff_msgs::FamCommand const>& event);
  void OnStatus(const rattle_msgs::Status::ConstPtr& msg);
  void OnTimer(const ros::TimerEvent&);
  // Deterministic mode: the handover steps on each gnc/ekf (its stamp is the clock) and answers it once
  // no service call it made for it is still in flight.
  void OnEkf(const ff_msgs::EkfState::ConstPtr& msg);
  bool Step(double t);  // under mutex_; true when a service call was started
  double Now() const;   // under mutex_: the last gnc/ekf stamp (deterministic mode) or ros::Time::now()
  void OnCallResult(const ServiceCaller::Result& r);  // on the caller's thread
  void PublishIfChanged();                            // under mutex_
  void PublishDiagnostics(const ros::WallTimerEvent&);

  std::mutex mutex_;
  std::unique_ptr<Handover> handover_;
  HandoverSettings settings_;
  std::string coordinator_ = "coordinator";
  std::string fsw_controller_ = "ctl";  // FSW's controller's name on sim/ack (deterministic mode)
  rattle::Heartbeat* heartbeat_ = nullptr;
  std::string config_error_;
  ros::NodeHandle nh_;
  rattle::SharedPublisher<rattle_msgs::Handover> pub_handover_;
  ros::Publisher pub_diag_;
  ros::Subscriber sub_mode_, sub_inertia_, sub_pmc_, sub_heartbeat_, sub_command_, sub_status_;
  ros::Subscriber sub_telemetry_, sub_pmc_command_, sub_mob_state_;
  std::string rattle_manager_;          // the manager RATTLE's controller heartbeats from
  std::uint64_t foreign_commands_ = 0;  // gnc/ctl/command from anyone else (FSW's controller)
  std::uint64_t bad_mob_states_ = 0;
  std::vector<std::uint8_t> mob_state_bytes_;
  ros::Timer timer_;
  ros::WallTimer diag_timer_;
  rattle::DeterministicMode deterministic_;
  ros::Subscriber sub_ekf_;
  ros::Time tick_;  // deterministic mode: the gnc/ekf being answered
  bool have_tick_ = false;
  bool ack_owed_ = false;  // ... answered when the service call in flight returns
  // Deterministic mode: a call decided at update t goes out once FSW's controller has answered t, so that
  // its command for t never depends on whether the call reached it first (sim/ack/ctl).
  void OnSimAck(const rattle_msgs::SimAck::ConstPtr& msg);
  bool Call(ServiceCaller::Call call, double t);
  ros::Subscriber sub_ack_;
  double ctl_answered_ = -1e300;  // the latest gnc/ekf stamp FSW's controller answered
  bool call_pending_ = false;
  ServiceCaller::Call pending_call_ = ServiceCaller::Call::kSetFlightMode;
  double pending_t_ = 0.0;
  // The inputs heard once each, as bits: in deterministic mode the node is ready when it has all three.
  enum Heard : unsigned { kFlightMode = 1u, kInertia = 2u, kControllerHeartbeat = 4u, kAll = 7u };
  void MarkHeard(Heard input);  // under mutex_
  unsigned heard_ = 0;
  struct Finished {
    bool fault;
    std::string reason;
  };
  rattle::ComponentInputs inputs_;                                  // on arrival, or at their stamps (deterministic)
  rattle::ComponentInputs::Channel<Finished>* finished_ = nullptr;  // the coordinator's DONE / FAULT
  std::unique_ptr<ServiceCaller> caller_;  // last: destroyed first (its results use the members above)
};

}  // namespace rattle_fsw_bridge
