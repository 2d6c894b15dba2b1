#include "rattle_planner/coordinator_ros.h"

#include <cmath>

#include "rattle_core/fault_table.h"
#include "rattle_core/topics.h"
#include "rattle_planner/node_settings.h"
#include "rattle_planner/planner_conversions.h"
#include "rattle_ros/ros_diagnostics.h"
#include "rattle_ros/ros_params.h"

namespace rattle_planner {

namespace topics = rattle::topics;

namespace {

constexpr char kNodeName[] = "coordinator";

}  // namespace

bool CoordinatorRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  nh_ = nh;
  pub_diag_ = nh.advertise<diagnostic_msgs::DiagnosticArray>(topics::kDiagnostics, 10);
  diag_timer_ =
      nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { PublishDiagnostics(); });
  deterministic_.Start(nh, kNodeName, false);  // before the subscriptions (their callbacks may run at once)
  inputs_ = rattle::ComponentInputs(deterministic_.on());
  handover_in_ = inputs_.Add<HandoverInput>(
      [this](const HandoverInput& in, double) { ApplyHandover(in.rattle_in_control, in.reason); }, rattle::kNextUpdate);
  try {
    const CoordinatorNodeSettings s = LoadCoordinatorNodeSettings(rattle::PrivateParams(pnh), rattle::ParamPrefix(pnh));
    coordinator_ = std::make_unique<Coordinator>(s.coordinator);
    shutdown_when_finished_ = s.shutdown_when_finished;
    shutdown_delay_ = s.shutdown_delay;
    in_control_ = !s.wait_for_handover;
    if (s.wait_for_handover) sub_handover_ = nh.subscribe(topics::kFswHandover, 5, &CoordinatorRos::OnHandover, this);
  } catch (const std::exception& e) {
    config_error_ = e.what();
    *error = config_error_;
    return false;
  }
  pub_status_ = nh.advertise<rattle_msgs::Status>(topics::kStatus, 20, true);
  sub_ekf_ = nh.subscribe(topics::kGncEkf, 5, &CoordinatorRos::OnEkf, this);
  sub_global_ = nh.subscribe(topics::kGlobalPlan, 5, &CoordinatorRos::OnGlobalPlan, this);
  sub_local_ = nh.subscribe(topics::kLocalPlan, 5, &CoordinatorRos::OnLocalPlan, this);
  sub_events_ = nh.subscribe(topics::kEvents, 50, &CoordinatorRos::OnEvent, this);
  if (!deterministic_.on()) timer_ = nh.createTimer(ros::Duration(1.0), &CoordinatorRos::OnTimer, this);
  std::lock_guard<std::mutex> lock(mutex_);
  Publish(true);
  deterministic_.Ready();
  return true;
}

void CoordinatorRos::OnEkf(const ff_msgs::EkfState::ConstPtr& msg) {
  const rattle::State x = StateFromEkf(*msg);
  const double t = msg->header.stamp.toSec();
  std::unique_lock<std::mutex> lock(mutex_);
  if (deterministic_.on()) {
    tick_ = std::max(tick_, t);
    inputs_.OnUpdate(t);
  }
  bool changed = in_control_ && coordinator_->phase() == Phase::kIdle && x.allFinite() && coordinator_->Start(t);
  // The global planner starts on the same hand-over and may have published its plan before this start.
  if (changed && plan_before_start_) changed = coordinator_->OnGlobalPlan(Now()) || changed;
  changed = coordinator_->OnState(t, x) || changed;
  Publish(changed);
  if (!deterministic_.on()) return;
  if (t >= next_check_) {
    while (next_check_ <= t) next_check_ += 1.0;
    // The end of the run: this update is not answered, so the simulator stands at it until the shutdown
    // reaches it, and every run ends at the same update (answered, it would step on while ROS shuts down).
    if (Tick(t)) return;
  }
  deterministic_.set_late_inputs(inputs_.late());
  lock.unlock();
  deterministic_.Ack(msg->header.stamp);
}

double CoordinatorRos::Now() const { return deterministic_.on() ? tick_ : ros::Time::now().toSec(); }

void CoordinatorRos::OnHandover(const rattle_msgs::Handover::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  handover_in_->Receive(msg->header.stamp.toSec(), HandoverInput{msg->rattle_in_control != 0, msg->reason});
}

void CoordinatorRos::ApplyHandover(bool rattle_in_control, const std::string& reason) {
  const bool was = in_control_;
  in_control_ = rattle_in_control;
  if (was && !in_control_) Publish(coordinator_->OnHandedBack(Now(), reason));
}

void CoordinatorRos::OnGlobalPlan(const rattle_msgs::Plan::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (msg->plan_id == last_global_id_) return;
  last_global_id_ = msg->plan_id;
  if (coordinator_->phase() == Phase::kIdle) plan_before_start_ = true;
  Publish(coordinator_->OnGlobalPlan(Now()));
}

void CoordinatorRos::OnLocalPlan(const rattle_msgs::Plan::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  Publish(coordinator_->OnLocalPlan(Now(), msg->fallback, msg->reason));
}

void CoordinatorRos::OnEvent(const rattle_msgs::Event::ConstPtr& msg) {
  using rattle_msgs::Event;
  std::lock_guard<std::mutex> lock(mutex_);
  const double t = Now();
  switch (msg->event) {
    case Event::GLOBAL_PLANNING_STARTED:  // the first search too: acted on only while tracking a plan
      Publish(coordinator_->OnGlobalPlanningStarted(t, msg->reason));
      break;
    case Event::GLOBAL_PLAN_READY:
      Publish(coordinator_->OnGlobalPlanningDone(t));
      break;
    case Event::GLOBAL_PLAN_KEPT:
    case Event::GLOBAL_PLAN_WAITING:  // holding (no plan fits the tube yet): the current plan stays
      Publish(coordinator_->OnGlobalPlanKept(t, msg->reason));
      break;
    case Event::GLOBAL_PLANNING_FAILED:
      Publish(coordinator_->OnGlobalPlanningFailed(t, msg->reason));
      break;
    case Event::LOCAL_PLANNING_FAILED:
      Publish(coordinator_->OnLocalPlanningFailed(t, msg->reason));
      break;
    default:  // the others are reports (recorded), not the coordinator's inputs
      break;
  }
}

void CoordinatorRos::OnTimer(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  Tick(ros::Time::now().toSec());
}

bool CoordinatorRos::Tick(double t) {
  Publish(coordinator_->OnTick(t));
  const bool finished = coordinator_->phase() == Phase::kDone || coordinator_->phase() == Phase::kFault;
  if (finished && finished_t_ < 0.0) finished_t_ = t;
  if (finished && shutdown_when_finished_ && t - finished_t_ >= shutdown_delay_) {
    if (shutdown_requested_) return true;
    shutdown_requested_ = true;
    ROS_INFO_STREAM("rattle coordinator: " << PhaseName(coordinator_->phase()) << ", shutting down");
    if (!deterministic_.on()) {
      ros::requestShutdown();
      return true;
    }
    // Deterministic mode: the simulator stands at this update (not answered); the others' answers to it
    // reach the recorder before the shutdown does, so every run's bag ends with the same messages.
    shutdown_timer_ = nh_.createWallTimer(
        ros::WallDuration(rattle::FinalDrain(nh_)), [](const ros::WallTimerEvent&) { ros::requestShutdown(); }, true);
    return true;
  }
  return false;
}

void CoordinatorRos::Publish(bool changed) {
  if (!changed) return;
  rattle_msgs::Status st;
  st.header.stamp = ros::Time(Now());  // deterministic mode: the bridge acts on it kDeterministicInputLag later
  st.phase = static_cast<std::uint8_t>(coordinator_->phase());
  st.node = kNodeName;
  st.reason = coordinator_->reason();
  st.global_replans = coordinator_->global_replans();
  st.faults = coordinator_->faults();
  pub_status_.publish(st);
  // The end's figures (time to the goal, ...) go out at once, so that every recording of the run has them,
  // not only those in which the 1 Hz wall-clock timer happened to fire between the end and the shutdown.
  if (coordinator_->phase() == Phase::kDone || coordinator_->phase() == Phase::kFault) PublishOwnDiagnostics();
  if (coordinator_->phase() == Phase::kFault) {
    ROS_ERROR_STREAM("rattle coordinator: FAULT: " << st.reason);
    if (heartbeat_) heartbeat_->Raise(rattle::faults::kCoordinatorFault, st.reason);
  } else {
    ROS_INFO_STREAM("rattle coordinator: " << PhaseName(coordinator_->phase()) << ": " << st.reason);
  }
}

void CoordinatorRos::PublishDiagnostics() {
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  if (!config_error_.empty()) {
    array.status.push_back(rattle::ConfigErrorStatus("rattle_planner/coordinator", config_error_));
    pub_diag_.publish(array);
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  PublishOwnDiagnostics();
}

void CoordinatorRos::PublishOwnDiagnostics() {
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  diagnostic_msgs::DiagnosticStatus status;
  status.name = "rattle_planner/coordinator";
  status.hardware_id = "rattle";
  status.level = coordinator_->phase() == Phase::kFault ? diagnostic_msgs::DiagnosticStatus::ERROR
                                                        : diagnostic_msgs::DiagnosticStatus::OK;
  status.message = std::string(PhaseName(coordinator_->phase())) + ": " + coordinator_->reason();
  using rattle::KeyValue;
  status.values = {KeyValue("phase", static_cast<double>(coordinator_->phase())),
                   KeyValue("global_replans", coordinator_->global_replans()),
                   KeyValue("faults", coordinator_->faults()),
                   KeyValue("local_fallbacks", coordinator_->local_fallbacks()),
                   KeyValue("time_to_goal_s", coordinator_->time_to_goal())};
  array.status.push_back(status);
  pub_diag_.publish(array);
}

}  // namespace rattle_planner
