#pragma once
// ROS layer of the coordinator: feeds the state machine from gnc/ekf, rattle/global_plan,
// rattle/local_plan and the planners' rattle/events, checks time limits on a 1 Hz sim-time
// timer, and publishes its phase on rattle/status (node "coordinator", latched, on every change)
// and diagnostics.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_msgs/EkfState.h>
#include <rattle_msgs/Event.h>
#include <rattle_msgs/Handover.h>
#include <rattle_msgs/Plan.h>
#include <rattle_msgs/Status.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>
#include <string>

#include "rattle_core/component_inputs.h"
#include "rattle_planner/coordinator.h"
#include "rattle_ros/deterministic_mode.h"
#include "rattle_ros/heartbeat.h"
#include "rattle_ros/shared_publisher.h"

namespace rattle_planner {

class CoordinatorRos {
 public:
  void AttachHeartbeat(rattle::Heartbeat* heartbeat) { heartbeat_ = heartbeat; }
  // ~scenario (required) gives the goal and the duration limit; ~position_tolerance,
  // ~attitude_tolerance, ~speed_tolerance, ~rate_tolerance, ~duration_limit, ~state_timeout,
  // ~local_plan_timeout override; ~shutdown_when_finished (default false) shuts ROS down
  // ~shutdown_delay sim seconds after DONE or FAULT (headless runs: `rattle run`). False with the
  // problem named (also on diagnostics) when bad.
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void OnEkf(const ff_msgs::EkfState::ConstPtr& msg);
  void OnGlobalPlan(const rattle_msgs::Plan::ConstPtr& msg);
  void OnLocalPlan(const rattle_msgs::Plan::ConstPtr& msg);
  void OnEvent(const rattle_msgs::Event::ConstPtr& msg);
  void OnHandover(const rattle_msgs::Handover::ConstPtr& msg);
  void OnTimer(const ros::TimerEvent&);
  // The 1 Hz checks (timer, or deterministic mode's gnc/ekf); under mutex_. True once it asked ROS to shut down.
  bool Tick(double t);
  bool shutdown_requested_ = false;
  ros::WallTimer shutdown_timer_;
  ros::NodeHandle nh_;
  void ApplyHandover(bool rattle_in_control, const std::string& reason);  // under mutex_
  double Now() const;          // under mutex_: the gnc/ekf answered (deterministic mode) or ros::Time::now()
  void Publish(bool changed);  // caller holds mutex_
  void PublishDiagnostics();
  void PublishOwnDiagnostics();  // under mutex_ (no configuration error)

  std::unique_ptr<Coordinator> coordinator_;
  std::mutex mutex_;
  std::string config_error_;
  std::uint32_t last_global_id_ = 0;
  bool shutdown_when_finished_ = false;
  double shutdown_delay_ = 3.0;
  double finished_t_ = -1.0;                // sim time of DONE / FAULT
  bool in_control_ = false;                 // rattle/fsw/handover (true without ~wait_for_handover)
  bool plan_before_start_ = false;          // a global plan arrived while IDLE (it counts once started)
  rattle::Heartbeat* heartbeat_ = nullptr;  // the nodelet host's (FSW fault reporting)
  rattle::SharedPublisher<rattle_msgs::Status> pub_status_;
  ros::Publisher pub_diag_;
  ros::Subscriber sub_ekf_, sub_global_, sub_local_, sub_events_, sub_handover_;
  ros::Timer timer_;
  ros::WallTimer diag_timer_;
  // Deterministic mode: the gnc/ekf stamps are the clock, the 1 Hz checks run on them, and the hand-over
  // takes effect at the update after the one it was sent on.
  rattle::DeterministicMode deterministic_;
  double tick_ = 0.0;
  double next_check_ = 1.0;
  struct HandoverInput {
    bool rattle_in_control;
    std::string reason;
  };
  rattle::ComponentInputs inputs_;  // on arrival, or at their stamps in deterministic mode (Initialize)
  rattle::ComponentInputs::Channel<HandoverInput>* handover_in_ = nullptr;
};

}  // namespace rattle_planner
