#include "rattle_fsw_bridge/handover_ros.h"

#include <algorithm>
#include <chrono>

#include "rattle_core/fault_table.h"
#include "rattle_core/topics.h"
#include "rattle_fsw_bridge/conversions.h"
#include "rattle_ros/ros_diagnostics.h"
#include "rattle_ros/ros_params.h"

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
    table.Add("fsw_controller", &fsw_controller_);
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
  // Deterministic mode: ready once FSW's latched flight mode and inertia and RATTLE's controller's first
  // heartbeat are in (sent on a wall-clock timer: the hand-over would otherwise start when it happened to
  // arrive). Before the subscriptions: their callbacks may run before Initialize returns.
  deterministic_.Start(nh, "handover", false);
  inputs_ = rattle::ComponentInputs(deterministic_.on());
  // The coordinator's DONE / FAULT; deterministic: at the gnc/ekf after the one the coordinator answered with it.
  finished_ = inputs_.Add<Finished>(
      [this](const Finished& f, double) {
        handover_->OnRattleFinished(Now(), f.fault, f.reason);
        PublishIfChanged();
      },
      rattle::kNextUpdate);
  if (deterministic_.on()) {  // first: subscribed before it can be ready
    sub_ekf_ = nh.subscribe(topics::kGncEkf, 100, &HandoverRos::OnEkf, this, ros::TransportHints().tcpNoDelay());
    sub_ack_ = nh.subscribe(std::string(topics::kSimAck) + "/" + fsw_controller_, 100, &HandoverRos::OnSimAck, this,
                            ros::TransportHints().tcpNoDelay());
  }
  sub_mode_ = nh.subscribe(topics::kMobFlightMode, 5, &HandoverRos::OnFlightMode, this);
  sub_inertia_ = nh.subscribe(topics::kMobInertia, 5, &HandoverRos::OnInertia, this);
  sub_pmc_ = nh.subscribe(topics::kHwPmcState, 5, &HandoverRos::OnPmcState, this);
  sub_telemetry_ = nh.subscribe(topics::kHwPmcTelemetry, 5, &HandoverRos::OnPmcTelemetry, this);
  sub_pmc_command_ = nh.subscribe(topics::kHwPmcCommand, 5, &HandoverRos::OnPmcCommand, this);
  sub_mob_state_ = nh.subscribe(topics::kMobState, 5, &HandoverRos::OnMobilityState, this);
  sub_heartbeat_ = nh.subscribe(topics::kHeartbeat, 50, &HandoverRos::OnHeartbeat, this);
  sub_command_ =
      nh.subscribe(topics::kGncCtlCommand, 20, &HandoverRos::OnCommand, this, ros::TransportHints().tcpNoDelay());
  sub_status_ = nh.subscribe(topics::kStatus, 20, &HandoverRos::OnStatus, this);
  if (!deterministic_.on()) timer_ = nh.createTimer(ros::Duration(1.0 / rate), &HandoverRos::OnTimer, this);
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

void HandoverRos::MarkHeard(Heard input) {
  heard_ |= input;
  if (heard_ == kAll) deterministic_.Ready();
}

void HandoverRos::OnFlightMode(const ff_msgs::FlightMode::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  handover_->OnFlightMode(Now(), msg->speed, msg->name);
  PublishIfChanged();
  MarkHeard(kFlightMode);
}

void HandoverRos::OnInertia(const geometry_msgs::InertiaStamped::ConstPtr&) {
  std::lock_guard<std::mutex> lock(mutex_);
  handover_->OnInertia(Now());
  MarkHeard(kInertia);
}

void HandoverRos::OnPmcState(const ff_hw_msgs::PmcState::ConstPtr& msg) {
  const bool ready = !msg->states.empty() && std::all_of(msg->states.begin(), msg->states.end(), [](std::int32_t s) {
    return s == ff_hw_msgs::PmcState::READY;
  });
  const bool ramping = std::any_of(msg->states.begin(), msg->states.end(), [](std::int32_t s) {
    return s == ff_hw_msgs::PmcState::RAMPING_UP || s == ff_hw_msgs::PmcState::RAMPING_DOWN;
  });
  std::lock_guard<std::mutex> lock(mutex_);
  handover_->OnPmcStates(Now(), ready, ramping);
  PublishIfChanged();
}

void HandoverRos::OnPmcTelemetry(const ff_hw_msgs::PmcTelemetry::ConstPtr& msg) {
  std::array<std::uint8_t, rattle::fam::kModules> counts;
  std::string reason;
  if (!ImpellerCountsFromMsg(*msg, &counts, &reason)) return;  // the inverse FAM reports malformed telemetry
  std::lock_guard<std::mutex> lock(mutex_);
  // On the telemetry's own stamp: the same tick whichever of it and gnc/ekf arrives first.
  handover_->OnPmcSpeeds(msg->header.stamp.toSec(), rattle::fam::ImpellerTelemetryToSpeed(counts[0]),
                         rattle::fam::ImpellerTelemetryToSpeed(counts[1]));
  PublishIfChanged();
}

void HandoverRos::OnPmcCommand(const ff_hw_msgs::PmcCommand::ConstPtr& msg) {
  NozzleCommand command;
  std::string reason;
  if (!NozzleCommandFromMsg(*msg, &command, &reason)) return;
  const double speed = rattle::fam::ImpellerCommandToSpeed(std::min(command.motor_speed[0], command.motor_speed[1]));
  std::lock_guard<std::mutex> lock(mutex_);
  handover_->OnPmcCommandSpeed(msg->header.stamp.toSec(), speed);
}

void HandoverRos::OnMobilityState(const topic_tools::ShapeShifter::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  mob_state_bytes_.resize(msg->size());
  ros::serialization::OStream stream(mob_state_bytes_.data(), static_cast<std::uint32_t>(mob_state_bytes_.size()));
  msg->write(stream);
  int state = 0;
  if (!MotionStateFromBytes(mob_state_bytes_.data(), mob_state_bytes_.size(), &state)) {
    ++bad_mob_states_;
    return;
  }
  handover_->OnMobilityState(Now(), state);
  PublishIfChanged();
}

void HandoverRos::OnHeartbeat(const ff_msgs::Heartbeat::ConstPtr& msg) {
  if (msg->node == settings_.rattle_planner) {
    std::lock_guard<std::mutex> lock(mutex_);
    handover_->OnPlannerHeartbeat(
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count());
    return;
  }
  if (msg->node != settings_.rattle_controller) return;
  std::lock_guard<std::mutex> lock(mutex_);
  rattle_manager_ = msg->nodelet_manager;
  handover_->OnControllerHeartbeat(Now(), !msg->faults.empty(),
                                   msg->faults.empty() ? std::string() : msg->faults.front().msg);
  PublishIfChanged();
  MarkHeard(kControllerHeartbeat);
}

void HandoverRos::OnCommand(const ros::MessageEvent<ff_msgs::FamCommand const>& event) {
  std::lock_guard<std::mutex> lock(mutex_);
  // FSW's own controller publishes on the same topic (and its older version re-enables itself): only
  // RATTLE's controller's commands feed the watchdog.
  if (!rattle_manager_.empty() && event.getPublisherName() != rattle_manager_) {
    ++foreign_commands_;
    return;
  }
  handover_->OnRattleCommand(Now());
}

void HandoverRos::OnStatus(const rattle_msgs::Status::ConstPtr& msg) {
  if (msg->node != coordinator_) return;
  if (msg->phase != rattle_msgs::Status::DONE && msg->phase != rattle_msgs::Status::FAULT) return;
  std::lock_guard<std::mutex> lock(mutex_);
  finished_->Receive(msg->header.stamp.toSec(), Finished{msg->phase == rattle_msgs::Status::FAULT, msg->reason});
}

double HandoverRos::Now() const { return deterministic_.on() ? tick_.toSec() : ros::Time::now().toSec(); }

void HandoverRos::OnTimer(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  Step(ros::Time::now().toSec());
}

void HandoverRos::OnEkf(const ff_msgs::EkfState::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (have_tick_ && msg->header.stamp <= tick_) return;  // a duplicate or reordered update: answered already
  have_tick_ = true;
  tick_ = msg->header.stamp;
  const double t = tick_.toSec();
  inputs_.OnUpdate(t);
  deterministic_.set_late_inputs(inputs_.late());
  if (Step(t)) {
    ack_owed_ = true;  // answered with the call's result (OnCallResult)
    return;
  }
  deterministic_.Ack(tick_);
}

bool HandoverRos::Step(double t) {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  const HandoverAction action = handover_->Update(t, wall);
  PublishIfChanged();
  switch (action) {
    case HandoverAction::kNone:
      return false;
    case HandoverAction::kSetFlightMode:
      return Call(ServiceCaller::Call::kSetFlightMode, t);
    case HandoverAction::kDisableFswCtl:
      return Call(ServiceCaller::Call::kDisableFswCtl, t);
    case HandoverAction::kEnableFswCtl:
      return Call(ServiceCaller::Call::kEnableFswCtl, t);
  }
  return false;
}

bool HandoverRos::Call(ServiceCaller::Call call, double t) {
  if (!deterministic_.on() || ctl_answered_ >= t - 1e-9 || call_pending_) return caller_->Request(call, t);
  // FSW's controller may still be computing its command for t: a flight mode or enable arriving first
  // would change that command. The call goes out with its answer (OnSimAck).
  call_pending_ = true;
  pending_call_ = call;
  pending_t_ = t;
  return true;
}

void HandoverRos::OnSimAck(const rattle_msgs::SimAck::ConstPtr& msg) {
  if (msg->kind == rattle_msgs::SimAck::READY) return;
  std::lock_guard<std::mutex> lock(mutex_);
  ctl_answered_ = std::max(ctl_answered_, msg->header.stamp.toSec());
  if (!call_pending_ || ctl_answered_ < pending_t_ - 1e-9) return;
  call_pending_ = false;
  if (caller_->Request(pending_call_, pending_t_)) return;
  if (ack_owed_) {  // not queued (one in flight: not in deterministic mode): answered now, as without a call
    ack_owed_ = false;
    deterministic_.Ack(tick_);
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
  if (ack_owed_) {
    ack_owed_ = false;
    deterministic_.Ack(tick_);
  }
}

void HandoverRos::PublishIfChanged() {
  if (!handover_->TakeChanged()) return;
  rattle_msgs::Handover msg;
  msg.header.stamp = ros::Time(Now());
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
    st.level = handover_->handed_back_on_fault() ? diagnostic_msgs::DiagnosticStatus::WARN
                                                 : diagnostic_msgs::DiagnosticStatus::OK;
    st.message = std::string(HandoverPhaseName(handover_->phase())) + ": " + handover_->reason();
    st.values = {KeyValue("phase", static_cast<double>(handover_->phase())),
                 KeyValue("rattle_in_control", handover_->rattle_in_control() ? 1.0 : 0.0),
                 KeyValue("handbacks", handover_->handbacks()),
                 KeyValue("redisables", handover_->redisables()),
                 KeyValue("handback_time", handover_->handback_time()),
                 KeyValue("last_command_time", handover_->last_command_time()),
                 KeyValue("foreign_commands", foreign_commands_),
                 KeyValue("bad_mob_states", bad_mob_states_)};
  }
  array.header.stamp = ros::Time::now();
  array.status.push_back(st);
  pub_diag_.publish(array);
}

}  // namespace rattle_fsw_bridge
