#pragma once
// ROS layer of the tube MPC: gnc/ekf, rattle/local_plan, mob/inertia_est, rattle/param_est and the FSW
// bridge's rattle/fsw/handover in; while RATTLE is in control, gnc/ctl/command (ff_msgs/FamCommand,
// fields as FSW's GNC ICD) and gnc/ctl/traj (ff_msgs/ControlState, the reference tracked, as FSW's
// controller publishes it) on every gnc/ekf update (62.5 Hz, as Astrobee's GNC runs), with a timer as
// watchdog when updates stop; rattle/tube on every redesign, diagnostics and rattle/events (mode changes,
// tube excursions); the coordinator's STOPPING on rattle/status brakes to rest. A stale state while
// commanding is raised as CONTROL_STARVED in the heartbeat.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_msgs/ControlState.h>
#include <ff_msgs/EkfState.h>
#include <ff_msgs/FamCommand.h>
#include <geometry_msgs/InertiaStamped.h>
#include <rattle_msgs/Event.h>
#include <rattle_msgs/Handover.h>
#include <rattle_msgs/ParamEstimate.h>
#include <rattle_msgs/Plan.h>
#include <rattle_msgs/Status.h>
#include <rattle_msgs/Tube.h>
#include <rattle_msgs/TubeState.h>
#include <rattle_ros/ros_diagnostics.h>
#include <ros/ros.h>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "rattle_control/controller.h"
#include "rattle_control/starvation.h"
#include "rattle_core/component_inputs.h"
#include "rattle_ros/deterministic_mode.h"
#include "rattle_ros/heartbeat.h"
#include "rattle_ros/shared_publisher.h"

namespace rattle_control {

class ControlRos {
 public:
  ~ControlRos();
  void AttachHeartbeat(rattle::Heartbeat* heartbeat) { heartbeat_ = heartbeat; }
  // Reads ~scenario and overrides, subscribes, advertises, starts the control timer. False with a
  // message naming the bad parameter on a configuration error (also on diagnostics).
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void OnEkf(const ff_msgs::EkfState::ConstPtr& msg);
  void OnPlan(const rattle_msgs::Plan::ConstPtr& msg);
  void OnInertia(const geometry_msgs::InertiaStamped::ConstPtr& msg);
  void OnParamEst(const rattle_msgs::ParamEstimate::ConstPtr& msg);
  void OnHandover(const rattle_msgs::Handover::ConstPtr& msg);
  void OnStatus(const rattle_msgs::Status::ConstPtr& msg);  // the coordinator's STOPPING: brake to rest
  void Tick(const ros::TimerEvent& event);
  void Step(const ros::Time& stamp);
  void PublishTube();
  void PublishDiagnostics();
  // Asks the designer thread for a tube for mass_, mass_sigma_ if they moved enough; under mutex_. The
  // mRPI takes 5-300 ms: designed on the control thread it held the control loop (a 0.36 s gap in
  // gnc/ctl/command after a mass jump, and the bridge handed back).
  void Redesign();
  void Designer();                         // the designer thread: designs, then installs and publishes under mutex_
  void Design(double mass, double sigma);  // designs, installs and publishes: the designer's work (under mutex_)
  void Install(double mass, double sigma, Tube tube, double ms);  // a tube designed in `ms`: in force, published
  // The inputs' effects (under mutex_): on arrival, or in deterministic mode at the gnc/ekf due.
  void ApplyMass(double mass, double sigma);
  void ApplyInertia(double mass, const Eigen::Vector3d& inertia);
  void ApplyHandover(bool rattle_in_control, const std::string& reason);

  std::unique_ptr<TubeController> controller_;
  std::mutex mutex_;
  rattle::State state_ = rattle::State::Zero();
  double state_time_ = -1e300;
  Eigen::Vector3d inertia_ = Eigen::Vector3d::Zero();  // set from the settings at start-up
  double mass_ = 0.0, mass_sigma_ = 0.0;
  double rate_ = 62.5;
  double last_step_ = -1e300;
  ControlMode last_mode_ = ControlMode::kNoTube;
  std::uint64_t ticks_ = 0, inside_ = 0, plans_ = 0, rejected_plans_ = 0;
  rattle::TimingRing<4096> tick_ms_;  // control step; period 1 / ~rate
  rattle::TimingRing<512> mrpi_ms_;   // tube redesign (mRPI); period ~mrpi_period (the estimate period)
  double last_mrpi_ms_ = 0.0;
  double next_excursion_report_ = -1e300;  // [s ROS time]
  double state_latency_ = 0.0;             // gnc/ekf's age when published [s] (ControlNodeSettings::state_latency)
  rattle_msgs::TubeState tube_state_;
  std::string config_error_;
  rattle::Heartbeat* heartbeat_ = nullptr;
  bool in_control_ = false;            // rattle/fsw/handover (always true without ~wait_for_handover)
  std::uint64_t stale_ticks_ = 0;      // ticks commanded on a stale state (CONTROL_STARVED)
  std::uint64_t rejected_states_ = 0;  // gnc/ekf not newer than the last one (duplicates, reordering)
  StarvationMonitor starvation_;       // CONTROL_STARVED
  bool have_state_ = false;
  // The designer thread's request (under mutex_).
  std::thread designer_;
  std::condition_variable design_wake_;
  bool design_pending_ = false, stop_ = false;
  double design_mass_ = 0.0, design_sigma_ = 0.0;

  rattle::SharedPublisher<ff_msgs::FamCommand> pub_command_;
  rattle::SharedPublisher<ff_msgs::ControlState> pub_traj_;
  rattle::SharedPublisher<rattle_msgs::TubeState> pub_tube_state_;
  rattle::SharedPublisher<rattle_msgs::Tube> pub_tube_;
  rattle::SharedPublisher<rattle_msgs::Event> pub_events_;
  ros::Publisher pub_diag_;
  ros::Subscriber sub_ekf_, sub_plan_, sub_inertia_, sub_param_, sub_handover_, sub_status_;
  ros::Timer timer_;
  ros::WallTimer diag_timer_;
  // Deterministic mode: answers each gnc/ekf with its command; the estimator's and the bridge's inputs
  // take effect after their stamps (inputs_), and tubes are designed on the control thread.
  rattle::DeterministicMode deterministic_;
  struct MassInput {
    double mass, sigma;
  };
  struct InertiaInput {
    double mass;
    Eigen::Vector3d inertia;
  };
  struct HandoverInput {
    bool rattle_in_control;
    std::string reason;
  };
  rattle::ComponentInputs inputs_;  // on arrival, or at their stamps in deterministic mode (Initialize)
  rattle::ComponentInputs::Channel<MassInput>* mass_in_ = nullptr;
  rattle::ComponentInputs::Channel<InertiaInput>* inertia_in_ = nullptr;
  rattle::ComponentInputs::Channel<HandoverInput>* handover_in_ = nullptr;
  rattle::ComponentInputs::Channel<bool>* stop_in_ = nullptr;  // the coordinator's STOPPING
  ff_msgs::FamCommand command_;
  ff_msgs::ControlState traj_;
};

// Plan message -> reference (false with a reason when malformed or non-finite).
bool PlanToReference(const rattle_msgs::Plan& msg, Reference* ref, std::string* reason);

}  // namespace rattle_control
