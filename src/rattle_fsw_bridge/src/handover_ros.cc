#include "rattle_fsw_bridge/handover_ros.h"

#include <algorithm>
#include <chrono>

#include "rattle_core/fault_table.h"
#include "rattle_core/ros_diagnostics.h"
#include "rattle_core/ros_params.h"
#include "rattle_core/topics.h"

namespace rattle_fsw_bridge {

namespace topics = rattle::topics;
using rattle::KeyValue;

bool HandoverRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  nh_ = nh;
  pub_diag_ = nh.advertise<diagnostic_msgs::DiagnosticArray>(topics::kDiagnostics, 10, true);
  double rate = 50.0;
  bool shutdown_on_error = false;
  try {
    rattle::SettingsTable table(rattle::ParamPrefix(pnh));
    DescribeHandoverSettings(&settings_, &table);
    table.Add("coordinator", &coordinator_);
    table.Add("rate", &rate, rattle::Range::Positive());
    table.Add("shutdown_on_error", &shutdown_on_error);
    table.Load(rattle::PrivateParams(pnh));
    table.ValidateWith([this] { settings_.Validate(); });
    handover_ = std::make_unique<Handover>(settings_);
  } catch (const rattle::SettingsError& e) {
    *error = config_error_ = e.what();
    PublishDiagnostics(ros::WallTimerEvent());
    return false;
  }
  pub_handover_ = nh.advertise<rattle_msgs::Handover>(topics::kFswHandover, 1, true);
  caller_ = std::make_unique<ServiceCaller>(nh, settings_.flight_mode,
                                            [this](const ServiceCaller::Result& r) { OnCallResult(r); });
  sub_mode_ = nh.subscribe(topics::kMobFlightMode, 5, &HandoverRos::OnFlightMode, this);
  sub_inertia_ = nh.subscribe(topics::kMobInertia, 5, &HandoverRos::OnInertia, this);
  sub_pmc_ = nh.subscribe(topics::kHwPmcState, 5, &HandoverRos::OnPmcState, this);
  sub_heartbeat_ = nh.subscribe(topics::kHeartbeat, 50, &HandoverRos::OnHeartbeat, this);
  sub_command_ =
      nh.subscribe(topics::kGncCtlCommand, 20, &HandoverRos::OnCommand, this, ros::TransportHints().tcpNoDelay());
  sub_status_ = nh.subscribe(topics::kStatus, 20, &HandoverRos::OnStatus, this);
  timer_ = nh.createTimer(ros::Duration(1.0 / rate), &HandoverRos::OnTimer, this);
  diag_timer_ = nh.createWallTimer(ros::WallDuration(1.0), &HandoverRos::PublishDiagnostics, this);
  std::lock_guard<std::mutex> lock(mutex_);
  PublishIfChanged();
  return true;
}

HandoverRos::~HandoverRos() {
  if (!handover_ || !caller_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!handover_->rattle_in_control()) return;
    handover_->OnShutdown(ros::Time::now().toSec());
    PublishIfChanged();
  }
  // Best effort (the caller waits up to a second): once ROS itself is shutting down the call may no
  // longer reach FSW's controller.
  caller_->RequestAlways(ServiceCaller::Call::kEnableFswCtl, ros::Time::now().toSec());
}

void HandoverRos::OnFlightMode(const ff_msgs::FlightMode::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  handover_->OnFlightMode(ros::Time::now().toSec(), msg->speed, msg->name);
  PublishIfChanged();
}

void HandoverRos::OnInertia(const geometry_msgs::InertiaStamped::ConstPtr&) {
  std::lock_guard<std::mutex> lock(mutex_);
  handover_->OnInertia(ros::Time::now().toSec());
}

void HandoverRos::OnPmcState(const ff_hw_msgs::PmcState::ConstPtr& msg) {
  const bool ready = !msg->states.empty() && std::all_of(msg->states.begin(), msg->states.end(), [](std::int32_t s) {
    return s == ff_hw_msgs::PmcState::READY;
  });
  std::lock_guard<std::mutex> lock(mutex_);
  handover_->OnPmcStates(ros::Time::now().toSec(), ready);
}

void HandoverRos::OnHeartbeat(const ff_msgs::Heartbeat::ConstPtr& msg) {
  if (msg->node == settings_.rattle_planner) {
    std::lock_guard<std::mutex> lock(mutex_);
    handover_->OnPlannerHeartbeat(std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count());
    return;
  }
  if (msg->node != settings_.rattle_controller) return;
  std::lock_guard<std::mutex> lock(mutex_);
  handover_->OnControllerHeartbeat(ros::Time::now().toSec(), !msg->faults.empty(),
                                   msg->faults.empty() ? std::string() : msg->faults.front().msg);
  PublishIfChanged();
}

void HandoverRos::OnCommand(const ff_msgs::FamCommand::ConstPtr&) {
  std::lock_guard<std::mutex> lock(mutex_);
  handover_->OnRattleCommand(ros::Time::now().toSec());
}

void HandoverRos::OnStatus(const rattle_msgs::Status::ConstPtr& msg) {
  if (msg->node != coordinator_) return;
  if (msg->phase != rattle_msgs::Status::DONE && msg->phase != rattle_msgs::Status::FAULT) return;
  std::lock_guard<std::mutex> lock(mutex_);
  handover_->OnRattleFinished(ros::Time::now().toSec(), msg->phase == rattle_msgs::Status::FAULT, msg->reason);
  PublishIfChanged();
}

void HandoverRos::OnTimer(const ros::TimerEvent&) {
  const double t = ros::Time::now().toSec();
  std::lock_guard<std::mutex> lock(mutex_);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  const HandoverAction action = handover_->Update(t, wall);
  PublishIfChanged();
  switch (action) {
    case HandoverAction::kNone: return;
    case HandoverAction::kSetFlightMode: caller_->Request(ServiceCaller::Call::kSetFlightMode, t); return;
    case HandoverAction::kDisableFswCtl: caller_->Request(ServiceCaller::Call::kDisableFswCtl, t); return;
    case HandoverAction::kEnableFswCtl: caller_->Request(ServiceCaller::Call::kEnableFswCtl, t); return;
  }
}

void HandoverRos::OnCallResult(const ServiceCaller::Result& r) {
  const bool fsw_ctl = r.call != ServiceCaller::Call::kSetFlightMode;
  if (fsw_ctl && !r.ok && r.message != "Requested current state.") {
    ROS_WARN_STREAM_THROTTLE(5.0, "rattle_fsw_bridge: gnc/ctl/enable "
                                      << (r.call == ServiceCaller::Call::kEnableFswCtl ? "true" : "false")
                                      << " failed: " << r.message);
  }
  if (r.call == ServiceCaller::Call::kEnableFswCtl) {
    ROS_INFO_STREAM("rattle_fsw_bridge: gnc/ctl/enable true (asked at " << r.t << " s): " << r.message);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (fsw_ctl) {
    handover_->OnFswCtlRequest(r.t, r.call == ServiceCaller::Call::kEnableFswCtl, r.ok, r.message);
  } else {
    handover_->OnFlightModeRequest(r.t, r.ok, r.message);
  }
  PublishIfChanged();
}

void HandoverRos::PublishIfChanged() {
  if (!handover_->TakeChanged()) return;
  rattle_msgs::Handover msg;
  msg.header.stamp = ros::Time::now();
  msg.phase = static_cast<std::uint8_t>(handover_->phase());
  msg.rattle_in_control = handover_->rattle_in_control();
  msg.reason = handover_->reason();
  msg.handbacks = handover_->handbacks();
  msg.redisables = handover_->redisables();
  pub_handover_.publish(msg);
  ROS_INFO_STREAM("rattle_fsw_bridge: " << HandoverPhaseName(handover_->phase()) << ": " << handover_->reason());
  if (heartbeat_ && handover_->handed_back_on_fault()) {
    heartbeat_->Raise(rattle::faults::kHandedBack, handover_->reason());
  }
}

void HandoverRos::PublishDiagnostics(const ros::WallTimerEvent&) {
  diagnostic_msgs::DiagnosticArray array;
  diagnostic_msgs::DiagnosticStatus st = rattle::ConfigErrorStatus("rattle_handover", config_error_);
  if (config_error_.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    st.level = handover_->handed_back_on_fault()
                   ? diagnostic_msgs::DiagnosticStatus::WARN
                   : diagnostic_msgs::DiagnosticStatus::OK;
    st.message = std::string(HandoverPhaseName(handover_->phase())) + ": " + handover_->reason();
    st.values = {KeyValue("phase", static_cast<double>(handover_->phase())),
                 KeyValue("rattle_in_control", handover_->rattle_in_control() ? 1.0 : 0.0),
                 KeyValue("handbacks", handover_->handbacks()), KeyValue("redisables", handover_->redisables()),
                 KeyValue("handback_time", handover_->handback_time()),
                 KeyValue("last_command_time", handover_->last_command_time())};
  }
  array.header.stamp = ros::Time::now();
  array.status.push_back(st);
  pub_diag_.publish(array);
}

}  // namespace rattle_fsw_bridge
