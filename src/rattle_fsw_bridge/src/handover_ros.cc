#include "rattle_fsw_bridge/handover_ros.h"

#include <rattle_msgs/SetFlightMode.h>
#include <std_srvs/SetBool.h>

#include <algorithm>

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
  double rate = 20.0;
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
  set_mode_client_ = nh.serviceClient<rattle_msgs::SetFlightMode>(topics::kMobSetFlightMode);
  ctl_enable_client_ = nh.serviceClient<std_srvs::SetBool>(topics::kGncCtlEnable);
  sub_mode_ = nh.subscribe(topics::kMobFlightMode, 5, &HandoverRos::OnFlightMode, this);
  sub_inertia_ = nh.subscribe(topics::kMobInertia, 5, &HandoverRos::OnInertia, this);
  sub_pmc_ = nh.subscribe(topics::kHwPmcState, 5, &HandoverRos::OnPmcState, this);
  sub_heartbeat_ = nh.subscribe(topics::kHeartbeat, 50, &HandoverRos::OnHeartbeat, this);
  sub_command_ = nh.subscribe(topics::kGncCtlCommand, 20, &HandoverRos::OnCommand, this, ros::TransportHints().tcpNoDelay());
  sub_status_ = nh.subscribe(topics::kStatus, 20, &HandoverRos::OnStatus, this);
  timer_ = nh.createTimer(ros::Duration(1.0 / rate), &HandoverRos::OnTimer, this);
  diag_timer_ = nh.createWallTimer(ros::WallDuration(1.0), &HandoverRos::PublishDiagnostics, this);
  std::lock_guard<std::mutex> lock(mutex_);
  PublishIfChanged();
  return true;
}

HandoverRos::~HandoverRos() {
  if (!handover_) return;
  bool hand_back = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    hand_back = handover_->rattle_in_control();
    if (hand_back) {
      handover_->OnShutdown(ros::Time::now().toSec());
      PublishIfChanged();
    }
  }
  // Best effort: once ROS itself is shutting down the call may no longer reach FSW's controller.
  if (hand_back && ros::ok()) Perform(HandoverAction::kEnableFswCtl, ros::Time::now().toSec());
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
  HandoverAction action;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    action = handover_->Update(t);
    PublishIfChanged();
  }
  if (action != HandoverAction::kNone) Perform(action, t);
}

void HandoverRos::Perform(HandoverAction action, double t) {
  // Service calls outside mutex_: a slow FSW must not stall the watchdog's bookkeeping.
  bool ok = false;
  std::string message;
  if (action == HandoverAction::kSetFlightMode) {
    rattle_msgs::SetFlightMode srv;
    srv.request.name = settings_.flight_mode;
    if (set_mode_client_.call(srv)) {
      ok = srv.response.success;
      message = srv.response.message;
    } else {
      message = std::string(topics::kMobSetFlightMode) + " not available";
    }
    std::lock_guard<std::mutex> lock(mutex_);
    handover_->OnFlightModeRequest(t, ok, message);
    PublishIfChanged();
    return;
  }
  const bool enable = action == HandoverAction::kEnableFswCtl;
  std_srvs::SetBool srv;
  srv.request.data = enable;
  if (ctl_enable_client_.call(srv)) {
    ok = srv.response.success;
    message = srv.response.message;
  } else {
    message = std::string(topics::kGncCtlEnable) + " not available";
  }
  if (!ok && message != "Requested current state.") {
    ROS_WARN_STREAM_THROTTLE(5.0, "rattle_fsw_bridge: gnc/ctl/enable " << (enable ? "true" : "false")
                                                                      << " failed: " << message);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  handover_->OnFswCtlRequest(t, enable, ok, message);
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
