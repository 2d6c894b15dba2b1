#include "rattle_control/control_ros.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "rattle_control/control_settings.h"
#include "rattle_core/fault_table.h"
#include "rattle_core/quaternion.h"
#include "rattle_core/topics.h"
#include "rattle_ros/ekf_state.h"
#include "rattle_ros/events.h"
#include "rattle_ros/ros_diagnostics.h"
#include "rattle_ros/ros_params.h"

namespace rattle_control {

namespace topics = rattle::topics;
using rattle::KeyValue;

namespace {

constexpr char kEventSource[] = "control";  // rattle_msgs/Event.source

void ToVector3(const Eigen::Vector3d& v, geometry_msgs::Vector3* msg) {
  msg->x = v.x();
  msg->y = v.y();
  msg->z = v.z();
}

}  // namespace

bool PlanToReference(const rattle_msgs::Plan& msg, Reference* ref, std::string* reason) {
  const std::size_t n = msg.times.size();
  const std::size_t dim = msg.state_dim;
  if (dim != 6 && dim != 13) {
    *reason = "state_dim must be 6 or 13";
    return false;
  }
  if (n == 0 || msg.states.size() != n * dim) {
    *reason = "states must hold times.size() x state_dim values";
    return false;
  }
  Reference r;
  const double t0 = msg.header.stamp.toSec();
  for (std::size_t i = 0; i < n; ++i) {
    const double* s = &msg.states[i * dim];
    const double t = t0 + msg.times[i];
    if (!std::isfinite(t) || (i > 0 && !(t > r.t.back()))) {
      *reason = "times must be finite and strictly increasing";
      return false;
    }
    for (std::size_t j = 0; j < dim; ++j) {
      if (!std::isfinite(s[j])) {
        *reason = "non-finite state";
        return false;
      }
    }
    r.t.push_back(t);
    r.p.emplace_back(s[0], s[1], s[2]);
    r.v.emplace_back(s[3], s[4], s[5]);
    r.q.push_back(dim == 13 ? rattle::QuatNormalized(Eigen::Vector4d(s[6], s[7], s[8], s[9]))
                            : Eigen::Vector4d(0, 0, 0, 1));
  }
  r.brake = msg.brake;
  *ref = r;
  return true;
}

bool ControlRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  pub_diag_ = nh.advertise<diagnostic_msgs::DiagnosticArray>(topics::kDiagnostics, 10);
  diag_timer_ =
      nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { PublishDiagnostics(); });
  ControlNodeSettings settings;
  try {
    settings = LoadControlNodeSettings(rattle::PrivateParams(pnh), rattle::ParamPrefix(pnh));
  } catch (const rattle::SettingsError& e) {
    *error = e.what();
    config_error_ = *error;
    return false;
  }
  const ControllerSettings& s = settings.controller;
  mass_ = settings.prior_mass;
  mass_sigma_ = settings.prior_mass_sigma;
  inertia_ = settings.prior_inertia;
  const double rate = settings.rate;
  const double mrpi_period = settings.mrpi_period;
  controller_ = std::make_unique<TubeController>(s);
  in_control_ = !settings.wait_for_handover;
  state_latency_ = settings.state_latency;
  // The prior's tube before the first tick; later ones on the designer thread.
  mrpi_ms_.set_period_ms(1e3 * mrpi_period);
  const auto t0 = std::chrono::steady_clock::now();
  if (mass_ > 0.0 && controller_->SetMass(mass_, mass_sigma_)) {
    last_mrpi_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    mrpi_ms_.Add(last_mrpi_ms_);
  }
  designer_ = std::thread(&ControlRos::Designer, this);

  deterministic_.Start(nh, "control", false);  // before the subscriptions (their callbacks may run at once)
  inputs_ = rattle::ComponentInputs(deterministic_.on());
  mass_in_ = inputs_.Add<MassInput>([this](const MassInput& in, double) { ApplyMass(in.mass, in.sigma); });
  inertia_in_ =
      inputs_.Add<InertiaInput>([this](const InertiaInput& in, double) { ApplyInertia(in.mass, in.inertia); });
  handover_in_ = inputs_.Add<HandoverInput>(
      [this](const HandoverInput& in, double) { ApplyHandover(in.rattle_in_control, in.reason); }, rattle::kNextUpdate);
  stop_in_ = inputs_.Add<bool>([this](const bool&, double) { controller_->Stop(); }, rattle::kNextUpdate);
  pub_command_ = nh.advertise<ff_msgs::FamCommand>(topics::kGncCtlCommand, 10);
  pub_traj_ = nh.advertise<ff_msgs::ControlState>(topics::kGncCtlTraj, 10);
  pub_tube_ = nh.advertise<rattle_msgs::Tube>(topics::kTube, 1, true);
  pub_tube_state_ = nh.advertise<rattle_msgs::TubeState>(topics::kTubeState, 20);
  pub_events_ = nh.advertise<rattle_msgs::Event>(topics::kEvents, 20);
  sub_ekf_ = nh.subscribe(topics::kGncEkf, 10, &ControlRos::OnEkf, this, ros::TransportHints().tcpNoDelay());
  sub_plan_ = nh.subscribe(topics::kLocalPlan, 2, &ControlRos::OnPlan, this);
  sub_inertia_ = nh.subscribe(topics::kMobInertiaEst, 2, &ControlRos::OnInertia, this);
  sub_param_ = nh.subscribe(topics::kParamEst, 2, &ControlRos::OnParamEst, this);
  if (settings.wait_for_handover) sub_handover_ = nh.subscribe(topics::kFswHandover, 2, &ControlRos::OnHandover, this);
  sub_status_ = nh.subscribe(topics::kStatus, 50, &ControlRos::OnStatus, this);
  command_.header.frame_id = topics::kFrameBody;
  rate_ = rate;
  tick_ms_.set_period_ms(1e3 / rate);
  // The watchdog steps without navigation updates; in deterministic mode the simulator waits for them.
  if (!deterministic_.on()) timer_ = nh.createTimer(ros::Duration(1.0 / rate), &ControlRos::Tick, this);
  PublishTube();
  deterministic_.Ready();
  return true;
}

void ControlRos::OnEkf(const ff_msgs::EkfState::ConstPtr& msg) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (msg->status == ff_msgs::EkfState::STATUS_INVALID) return;
  // A duplicate or an older state than the last one (a reordering link) is not stepped on: it would set
  // the controller back in time (found by rattle faults' duplicate/reorder relay: the controller then
  // stepped twice at one stamp and judged its state stale).
  if (have_state_ && !(msg->header.stamp.toSec() > state_time_)) {
    ++rejected_states_;
    return;  // (answered already, deterministic mode)
  }
  have_state_ = true;
  state_ = rattle::StateFromEkf(*msg);
  state_time_ = msg->header.stamp.toSec();
  // As Astrobee's GNC: the control step runs on each navigation update. gnc/ekf's stamp is when its
  // state was valid, `state_latency` before it was published; the command acts from then on, so it is
  // stamped stamp + state_latency (or now, when this runs later than that). Stamped with the state's
  // time, the wrench the bridge reconstructs started 16 ms early for the estimator (a false model
  // change, 7 % inertia error); stamped with ros::Time::now() alone, the node's clock (updated every
  // 4 ms sim step, with lag) gave 20 % of the commands the same stamp as the one before.
  if (deterministic_.on()) {
    // Deterministic: what arrived from the estimator and the bridge takes effect at the update due, and the
    // command acts from the stamp + latency exactly (this node's clock may lag the simulator's).
    const double t = state_time_;
    inputs_.OnUpdate(t);
    const ros::Time acts = msg->header.stamp + ros::Duration(state_latency_);
    lock.unlock();
    Step(acts);
    lock.lock();
    const int commands = in_control_ ? 1 : 0;
    deterministic_.set_late_inputs(inputs_.late());
    lock.unlock();
    deterministic_.Ack(msg->header.stamp, commands);
    return;
  }
  const ros::Time acts = std::max(ros::Time::now(), msg->header.stamp + ros::Duration(state_latency_));
  lock.unlock();
  Step(acts);
}

void ControlRos::OnPlan(const rattle_msgs::Plan::ConstPtr& msg) {
  Reference ref;
  std::string reason;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!PlanToReference(*msg, &ref, &reason)) {
    ++rejected_plans_;
    ROS_WARN_STREAM_THROTTLE(5.0, "rattle_control: plan rejected: " << reason);
    return;
  }
  ++plans_;
  controller_->SetReference(ref);
}

void ControlRos::OnInertia(const geometry_msgs::InertiaStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const Eigen::Vector3d inertia(msg->inertia.ixx, msg->inertia.iyy, msg->inertia.izz);
  if (!std::isfinite(msg->inertia.m) || !(msg->inertia.m > 0.0) || !rattle::InertiaFeasible(inertia)) return;
  inertia_in_->Receive(msg->header.stamp.toSec(), InertiaInput{msg->inertia.m, inertia});
}

void ControlRos::ApplyInertia(double mass, const Eigen::Vector3d& inertia) {
  mass_ = mass;
  inertia_ = inertia;
  Redesign();
}

void ControlRos::OnParamEst(const rattle_msgs::ParamEstimate::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!std::isfinite(msg->sigma[0]) || msg->sigma[0] < 0.0 || !std::isfinite(msg->theta[0]) || !(msg->theta[0] > 0)) {
    return;
  }
  mass_in_->Receive(msg->header.stamp.toSec(), MassInput{msg->theta[0], msg->sigma[0]});
}

void ControlRos::ApplyMass(double mass, double sigma) {
  mass_ = mass;
  mass_sigma_ = sigma;
  Redesign();
}

void ControlRos::OnHandover(const rattle_msgs::Handover::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  handover_in_->Receive(msg->header.stamp.toSec(), HandoverInput{msg->rattle_in_control != 0, msg->reason});
}

void ControlRos::OnStatus(const rattle_msgs::Status::ConstPtr& msg) {
  if (msg->node != "coordinator" || msg->phase != rattle_msgs::Status::STOPPING) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (controller_->stopping()) return;
  ROS_WARN_STREAM("rattle_control: braking to rest: " << msg->reason);
  stop_in_->Receive(msg->header.stamp.toSec(), true);
}

void ControlRos::ApplyHandover(bool rattle_in_control, const std::string& reason) {
  if (rattle_in_control && !in_control_) {
    ROS_INFO_STREAM("rattle_control: in control of the FAM (" << reason << ")");
  }
  if (!rattle_in_control && in_control_) {
    ROS_WARN_STREAM("rattle_control: control handed back to FSW: " << reason);
    // No longer commanding: not starved any more (the hand-back's reason carries the cause).
    if (starvation_.OnHandedBack() == StarvationMonitor::Change::kClear && heartbeat_) {
      heartbeat_->Clear(rattle::faults::kControlStarved);
    }
  }
  in_control_ = rattle_in_control;
}

ControlRos::~ControlRos() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  design_wake_.notify_all();
  if (designer_.joinable()) designer_.join();
}

void ControlRos::Redesign() {
  if (!controller_->WantsRedesign(mass_, mass_sigma_)) return;
  if (deterministic_.on()) {  // deterministic: the tube in force does not depend on the designer's speed
    Design(mass_, mass_sigma_);
    return;
  }
  design_mass_ = mass_;
  design_sigma_ = mass_sigma_;
  design_pending_ = true;
  design_wake_.notify_one();
}

void ControlRos::Design(double mass, double sigma) {
  const auto t0 = std::chrono::steady_clock::now();
  Tube tube = DesignTube(mass, sigma, controller_->tube_settings());
  Install(mass, sigma, std::move(tube),
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
}

void ControlRos::Install(double mass, double sigma, Tube tube, double ms) {
  controller_->InstallTube(mass, sigma, std::move(tube));
  last_mrpi_ms_ = ms;
  mrpi_ms_.Add(ms);
  PublishTube();
}

void ControlRos::Designer() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    design_wake_.wait(lock, [this] { return stop_ || design_pending_; });
    if (stop_) return;
    design_pending_ = false;
    const double mass = design_mass_, sigma = design_sigma_;
    const TubeSettings settings = controller_->tube_settings();
    lock.unlock();
    const auto t0 = std::chrono::steady_clock::now();
    Tube tube = DesignTube(mass, sigma, settings);  // off the control loop
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    lock.lock();
    if (stop_) return;
    Install(mass, sigma, std::move(tube), ms);
  }
}

void ControlRos::Tick(const ros::TimerEvent& event) {
  // Watchdog: without navigation updates the controller still steps (and reports a stale state).
  double last;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last = last_step_;
  }
  if (event.current_real.toSec() - last > 2.5 / rate_) Step(event.current_real);
}

void ControlRos::Step(const ros::Time& stamp) {
  const auto t0 = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = stamp.toSec();
  last_step_ = now;
  // FSW's controller has the FAM: RATTLE's neither commands nor advances its nominal state.
  if (!in_control_) return;
  const ControlOutput out = controller_->Step(now, state_time_, state_, inertia_);
  ++ticks_;
  inside_ += out.inside_tube ? 1 : 0;
  command_.header.stamp = stamp;
  ToVector3(out.wrench.head<3>(), &command_.wrench.force);
  ToVector3(out.wrench.tail<3>(), &command_.wrench.torque);
  ToVector3(out.wrench.head<3>() / std::max(mass_, 1e-3), &command_.accel);
  ToVector3(out.wrench.tail<3>().cwiseQuotient(inertia_), &command_.alpha);
  ToVector3(out.position_error, &command_.position_error);
  ToVector3(out.attitude_error, &command_.attitude_error);
  command_.attitude_error_mag = static_cast<float>(out.attitude_error.norm());
  IcdCodes(out.mode, &command_.status, &command_.control_mode);
  pub_command_.publish(command_);
  traj_.when = stamp;
  traj_.pose.position.x = out.reference_position.x();
  traj_.pose.position.y = out.reference_position.y();
  traj_.pose.position.z = out.reference_position.z();
  traj_.pose.orientation.x = out.reference_attitude(0);
  traj_.pose.orientation.y = out.reference_attitude(1);
  traj_.pose.orientation.z = out.reference_attitude(2);
  traj_.pose.orientation.w = out.reference_attitude(3);
  ToVector3(out.reference_velocity, &traj_.twist.linear);
  ToVector3(out.nominal_accel, &traj_.accel.linear);
  pub_traj_.publish(traj_);
  tube_state_.header.stamp = stamp;
  for (int axis = 0; axis < 3; ++axis) {
    // The nominal this tick used: the state it was given minus the error it computed.
    tube_state_.nominal_position[axis] = state_(axis) - out.tube_error(axis);
    tube_state_.nominal_velocity[axis] = state_(rattle::kVel + axis) - out.tube_error_velocity(axis);
    tube_state_.error_position[axis] = out.tube_error(axis);
    tube_state_.error_velocity[axis] = out.tube_error_velocity(axis);
  }
  tube_state_.inside = out.inside_tube;
  tube_state_.reinitialised = out.reinitialised;
  tube_state_.excursions = controller_->excursions();
  tube_state_.excursion_ticks = controller_->excursion_ticks();
  pub_tube_state_.publish(tube_state_);
  if (out.reinitialised) {
    // Not silent: each re-initialisation is reported (at most 1 Hz on rattle/events), and counted.
    if (stamp.toSec() >= next_excursion_report_) {
      next_excursion_report_ = stamp.toSec() + 1.0;
      char buf[200];
      std::snprintf(buf, sizeof(buf),
                    "tube excursion: measured error left Z_meas (%llu exits, %llu ticks outside); nominal "
                    "re-initialised at the state (%llu times)",
                    static_cast<unsigned long long>(controller_->excursions()),
                    static_cast<unsigned long long>(controller_->excursion_ticks()),
                    static_cast<unsigned long long>(controller_->reinitialisations()));
      pub_events_.publish(rattle::MakeEvent(stamp, kEventSource, rattle_msgs::Event::TUBE_EXCURSION, buf));
    }
  }
  if (out.mode == ControlMode::kBadState) ++stale_ticks_;
  switch (starvation_.OnTick(out.mode == ControlMode::kBadState, now)) {
    case StarvationMonitor::Change::kRaise:
      if (heartbeat_) {
        heartbeat_->Raise(rattle::faults::kControlStarved, "gnc/ekf stale or invalid while commanding: zero wrench");
      }
      break;
    case StarvationMonitor::Change::kClear:
      if (heartbeat_) heartbeat_->Clear(rattle::faults::kControlStarved);
      break;
    case StarvationMonitor::Change::kNone:
      break;
  }
  if (out.mode != last_mode_) {
    pub_events_.publish(rattle::MakeEvent(stamp, kEventSource, rattle_msgs::Event::CONTROL_MODE, ModeName(out.mode)));
    last_mode_ = out.mode;
  }
  tick_ms_.Add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
}

// Z on rattle/tube: facet pairs at this many evenly spaced directions per axis (an outer approximation
// at Z's support functions; the exact zonotope has a facet pair per generator, thousands).
constexpr int kTubeDirections = 32;

void ControlRos::PublishTube() {
  const Tube& t = controller_->tube();
  rattle_msgs::Tube msg;
  msg.header.stamp = deterministic_.on() ? ros::Time(std::max(0.0, state_time_)) : ros::Time::now();
  msg.header.frame_id = topics::kFrameWorld;
  msg.mass = t.mass;
  msg.sigma_mass = t.mass_sigma;
  for (int axis = 0; axis < 3; ++axis) {
    msg.K[axis * 6 + axis] = t.k(0);
    msg.K[axis * 6 + 3 + axis] = t.k(1);
    msg.w_max[axis] = t.w_max(0);
    msg.w_max[3 + axis] = t.w_max(1);
    msg.z_max[axis] = t.z_max(0);
    msg.z_max[3 + axis] = t.z_max(1);
    msg.u_tightened[axis] = t.u_tightened;
    msg.u_nominal[axis] = t.u_nominal;
    msg.z_measured_max[axis] = t.z_measured_max(0);
    msg.z_measured_max[3 + axis] = t.z_measured_max(1);
  }
  msg.z_box_position = t.z_box_position;
  msg.z_round_position = t.z_round_position;
  msg.z_round_perceived = t.z_round_perceived;
  msg.control_sigma = t.control_sigma;
  msg.z_part_force_error = t.parts.force_error;
  msg.z_part_mass = t.parts.mass;
  msg.z_part_white = t.parts.white;
  msg.z_part_bias = t.parts.bias;
  msg.z_part_latency = t.parts.latency;
  msg.feasible = t.ok;
  msg.robustly_stable = t.robustly_stable;
  if (t.ok) {
    Eigen::Matrix<double, Eigen::Dynamic, 2> h;
    Eigen::VectorXd off;
    t.z.OuterHalfSpaces(kTubeDirections, &h, &off);
    // Per-axis 2-D half-spaces lifted into the 6-D error [p; v] (rows for x, then y, then z).
    for (int axis = 0; axis < 3; ++axis) {
      for (int i = 0; i < h.rows(); ++i) {
        double row[6] = {0, 0, 0, 0, 0, 0};
        row[axis] = h(i, 0);
        row[3 + axis] = h(i, 1);
        msg.z_H.insert(msg.z_H.end(), row, row + 6);
        msg.z_h.push_back(off(i));
      }
    }
  }
  msg.epsilon = 0.005;
  msg.terms = static_cast<std::uint32_t>(t.mrpi.terms);
  msg.compute_time = 1e-3 * last_mrpi_ms_;
  pub_tube_.publish(msg);
}

void ControlRos::PublishDiagnostics() {
  diagnostic_msgs::DiagnosticArray array;
  diagnostic_msgs::DiagnosticStatus status = rattle::ConfigErrorStatus("rattle_control", config_error_);
  if (config_error_.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    status.level = last_mode_ == ControlMode::kTracking ? diagnostic_msgs::DiagnosticStatus::OK
                                                        : diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = ModeName(last_mode_);
    if (!in_control_) {
      status.level = diagnostic_msgs::DiagnosticStatus::OK;
      status.message = "FSW's controller has the FAM (rattle/fsw/handover)";
    }
    status.values = {KeyValue("ticks", ticks_),
                     KeyValue("inside_tube_fraction", ticks_ ? static_cast<double>(inside_) / ticks_ : 1.0),
                     KeyValue("plans", plans_),
                     KeyValue("in_control", in_control_ ? 1.0 : 0.0),
                     KeyValue("bad_state_ticks", stale_ticks_),
                     KeyValue("rejected_plans", rejected_plans_),
                     KeyValue("rejected_states", rejected_states_),
                     KeyValue("mpc_failures", controller_->mpc_failures()),
                     KeyValue("tube_redesigns", controller_->redesigns()),
                     KeyValue("mass", mass_),
                     KeyValue("mass_sigma", mass_sigma_),
                     KeyValue("z_max_position", controller_->tube().z_max(0)),
                     KeyValue("z_measured_max_position", controller_->tube().z_measured_max(0)),
                     KeyValue("bias_confidence", controller_->tube().bias_confidence),
                     KeyValue("u_tightened", controller_->tube().u_tightened),
                     KeyValue("u_nominal", controller_->tube().u_nominal),
                     KeyValue("tube_feasible", controller_->tube().ok ? 1.0 : 0.0),
                     KeyValue("excursions", static_cast<double>(controller_->excursions())),
                     KeyValue("excursion_ticks", static_cast<double>(controller_->excursion_ticks())),
                     KeyValue("reinitialisations", static_cast<double>(controller_->reinitialisations())),
                     KeyValue("mrpi_last_ms", last_mrpi_ms_)};
    rattle::AppendTiming("tick_ms", tick_ms_, &status.values);
    rattle::AppendTiming("mrpi_ms", mrpi_ms_, &status.values);
  }
  array.status.push_back(status);
  pub_diag_.publish(array);
}

}  // namespace rattle_control
