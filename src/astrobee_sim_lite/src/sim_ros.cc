#include "astrobee_sim_lite/sim_ros.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "astrobee_sim_lite/conversions.h"
#include "rattle_core/flight_modes.h"
#include "rattle_core/settings_table.h"
#include "rattle_core/topics.h"
#include "rattle_ros/deterministic_mode.h"
#include "rattle_ros/ros_diagnostics.h"
#include "rattle_ros/ros_params.h"

namespace astrobee_sim_lite {

namespace topics = rattle::topics;
using rattle::KeyValue;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kMaxPacingLag = 0.5;  // [s wall] behind schedule before the schedule is rebased
// Outgoing queue per subscriber link: at real_time_factor 10 a 62.5 Hz topic carries 625 msgs/s, and a
// subscriber that stalls briefly (a recorder on a loaded machine) must not lose any.
constexpr uint32_t kPublisherQueue = 2000;

bool AllFinite(const ff_msgs::EkfState& m) {
  const double v[] = {m.pose.position.x,
                      m.pose.position.y,
                      m.pose.position.z,
                      m.pose.orientation.x,
                      m.pose.orientation.y,
                      m.pose.orientation.z,
                      m.pose.orientation.w,
                      m.velocity.x,
                      m.velocity.y,
                      m.velocity.z,
                      m.omega.x,
                      m.omega.y,
                      m.omega.z,
                      m.accel.x,
                      m.accel.y,
                      m.accel.z};
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

}  // namespace

SimRos::~SimRos() { Stop(); }

bool SimRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  pub_diag_ = nh.advertise<diagnostic_msgs::DiagnosticArray>(topics::kDiagnostics, 10);
  try {
    rattle::SettingsTable table(rattle::ParamPrefix(pnh));
    table.Add("scenario", &settings_.scenario_path);
    table.Add("real_time_factor", &settings_.real_time_factor, rattle::Range::NonNegative());
    table.Add("seed", &settings_.seed);
    table.Add("stop_time", &settings_.stop_time, rattle::Range::NonNegative());
    table.Add("shutdown_at_stop", &settings_.shutdown_at_stop);
    table.Add("shutdown_on_error", &settings_.shutdown_on_error);
    table.Add("publish_tf", &settings_.publish_tf);
    table.Add("diagnostics_period", &settings_.diagnostics_period, rattle::Range::Positive());
    table.Add("start_delay", &settings_.start_delay, rattle::Range::NonNegative());
    table.Add("wait_for_subscribers", &settings_.wait_for_subscribers, rattle::Range::NonNegative());
    table.Add("wait_for_truth_subscribers", &settings_.wait_for_truth_subscribers, rattle::Range::NonNegative());
    table.Add("lockstep", &settings_.lockstep);
    table.Add("lockstep_timeout", &settings_.lockstep_timeout, rattle::Range::Positive());
    table.Add("lockstep_window", &settings_.lockstep_window, rattle::Range::Positive());
    table.Add("deterministic", &settings_.deterministic);
    table.Add("deterministic_components", &settings_.deterministic_components);
    table.Add("deterministic_chain", &settings_.deterministic_chain);
    table.Add("deterministic_ready_only", &settings_.deterministic_ready_only);
    table.Add("deterministic_timeout", &settings_.deterministic_timeout, rattle::Range::Positive());
    table.Add("unpaced", &settings_.unpaced);
    table.Load(rattle::PrivateParams(pnh));
    final_drain_ = rattle::FinalDrain(nh);
    if (settings_.scenario_path.empty()) {
      throw rattle::SettingsError(table.Path("scenario"), "is required (path of the scenario YAML file)");
    }
    if (settings_.unpaced && !settings_.deterministic) {
      throw rattle::SettingsError(table.Path("unpaced"),
                                  "needs deterministic: true (unpaced, only the components' answers pace the sim)");
    }
  } catch (const rattle::SettingsError& e) {
    *error = e.what();
    PublishConfigError(*error);
    return false;
  }

  rattle::Scenario scenario;
  try {
    scenario = rattle::LoadScenarioFile(settings_.scenario_path);
  } catch (const rattle::ScenarioError& e) {
    *error = settings_.scenario_path + ": " + e.what();
    PublishConfigError(*error);
    return false;
  }
  if (settings_.seed >= 0) scenario.seed = settings_.seed;
  real_time_factor_ = settings_.real_time_factor > 0.0 ? settings_.real_time_factor : scenario.real_time_factor;
  steps_per_publish_ = static_cast<int>(std::lround(scenario.sim.rate / scenario.sim.publish_rate));
  sim_ = std::make_unique<Simulator>(scenario);
  gazebo_rpm_telemetry_ = scenario.fsw.pmc_telemetry == "gazebo_rpm";

  pub_ekf_ = nh.advertise<ff_msgs::EkfState>(topics::kGncEkf, kPublisherQueue);
  pub_pose_ = nh.advertise<geometry_msgs::PoseStamped>(topics::kLocTruthPose, kPublisherQueue);
  pub_twist_ = nh.advertise<geometry_msgs::TwistStamped>(topics::kLocTruthTwist, kPublisherQueue);
  pub_imu_ = nh.advertise<sensor_msgs::Imu>(topics::kHwImu, kPublisherQueue);
  pub_wrench_ = nh.advertise<geometry_msgs::WrenchStamped>(topics::kSimAppliedWrench, kPublisherQueue);
  pub_obstacles_ = nh.advertise<rattle_msgs::EllipsoidArray>(topics::kObstacles, 1, true);
  pub_truth_obstacles_ = nh.advertise<rattle_msgs::EllipsoidArray>(topics::kLocTruthObstacles, 1, true);
  pub_clock_ = nh.advertise<rosgraph_msgs::Clock>(topics::kClock, kPublisherQueue);
  if (sim_->fam_actuator()) {
    // Astrobee's path: FSW's FAM (or the Fam stand-in) turns gnc/ctl/command into nozzle commands.
    sub_command_ =
        nh.subscribe(topics::kHwPmcCommand, 10, &SimRos::PmcCommandCallback, this, ros::TransportHints().tcpNoDelay());
    // Not latched, published on change, as FSW's current pmc_actuator nodelet (hardware/pmc_actuator/src/
    // pmc_actuator_nodelet/pmc_actuator_nodelet.cc: its comment says latched, its advertise does not) and
    // FSW's Gazebo PMC plugin: a node that starts on a robot already at speed hears no state.
    pub_pmc_state_ = nh.advertise<ff_hw_msgs::PmcState>(topics::kHwPmcState, 5, false);
    pub_pmc_telemetry_ = nh.advertise<ff_hw_msgs::PmcTelemetry>(topics::kHwPmcTelemetry, kPublisherQueue);
    pmc_state_msg_.header.frame_id = topics::kFrameBody;
    pmc_state_msg_.states.assign(2, -1);  // none published yet: the first tick publishes
    if (rattle::FindFlightMode(scenario.fsw.initial_flight_mode)->speed > 0) {
      // A robot already hovering: its PMCs' READY went out long before t = 0, and nothing changes now.
      for (int m = 0; m < 2; ++m) pmc_state_msg_.states[m] = static_cast<std::int32_t>(sim_->pmc().state(m));
    }
    pmc_telemetry_msg_.header.frame_id = topics::kFrameBody;
  } else {
    sub_command_ =
        nh.subscribe(topics::kGncCtlCommand, 10, &SimRos::CommandCallback, this, ros::TransportHints().tcpNoDelay());
  }
  if (settings_.publish_tf) tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  if (settings_.deterministic) {
    for (const std::string& c : settings_.deterministic_components) answers_[c] = Answer();
    for (const std::string& c : settings_.deterministic_chain) chain_.push_back(LinkAnswer{c, StampCount()});
    for (const std::string& c : settings_.deterministic_ready_only) answers_[c].ready_only = true;
    // One latched topic per component (sim/ack/<name>): a simulator subscribing late gets every latest answer.
    const auto listen = [&](const std::string& name) {
      sub_acks_.push_back(nh.subscribe(std::string(rattle::topics::kSimAck) + "/" + name, 100, &SimRos::AckCallback,
                                       this, ros::TransportHints().tcpNoDelay()));
    };
    for (const auto& a : answers_) listen(a.first);
    for (const LinkAnswer& l : chain_) listen(l.name);
  }

  ekf_msg_.header.frame_id = topics::kFrameWorld;
  ekf_msg_.child_frame_id = topics::kFrameBody;
  pose_msg_.header.frame_id = topics::kFrameWorld;
  twist_msg_.header.frame_id = topics::kFrameWorld;
  imu_msg_.header.frame_id = topics::kFrameBody;
  wrench_msg_.header.frame_id = topics::kFrameBody;
  tf_msgs_.resize(2);
  tf_msgs_[0].header.frame_id = topics::kFrameWorld;
  tf_msgs_[0].child_frame_id = topics::kFrameBody;
  tf_msgs_[1].header.frame_id = topics::kFrameWorld;
  tf_msgs_[1].child_frame_id = topics::kFrameBodyEst;

  ROS_INFO_STREAM("astrobee_sim_lite: scenario '"
                  << scenario.name << "' from " << settings_.scenario_path << ", actuator "
                  << rattle::ActuatorName(scenario.actuator) << ", rate " << scenario.sim.rate << " Hz, publish "
                  << scenario.sim.publish_rate << " Hz, real_time_factor " << real_time_factor_);
  return true;
}

void SimRos::Start() {
  if (!sim_ || running_.exchange(true)) return;
  PublishObstacles();
  thread_ = std::thread(&SimRos::Loop, this);
}

void SimRos::Stop() {
  running_ = false;
  command_arrived_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SimRos::CommandCallback(const ff_msgs::FamCommand::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    sim_->SetCommand(WrenchFromMsg(*msg));
  }
  CommandReceived(msg->header.stamp.toSec());
}

void SimRos::PmcCommandCallback(const ff_hw_msgs::PmcCommand::ConstPtr& msg) {
  PmcCommand command;
  if (!PmcCommandFromMsg(*msg, &command)) {
    ++malformed_pmc_commands_;  // reported on diagnostics; the PMCs keep the last good command
    return;
  }
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    sim_->SetPmcCommand(command);
  }
  CommandReceived(msg->header.stamp.toSec());
}

void SimRos::CommandReceived(double stamp) {
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    commands_.Add(stamp, 0);
  }
  command_arrived_.notify_all();
}

void SimRos::AckCallback(const rattle_msgs::SimAck::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    late_inputs_[msg->component] = msg->late_inputs;
    const double stamp = msg->header.stamp.toSec();
    auto link =
        std::find_if(chain_.begin(), chain_.end(), [&](const LinkAnswer& l) { return l.name == msg->component; });
    if (link != chain_.end()) {
      link->answered.Add(stamp, static_cast<int>(msg->published));
      command_arrived_.notify_all();
      return;
    }
    auto it = answers_.find(msg->component);
    if (it == answers_.end()) {
      ++unknown_answers_;
      return;
    }
    if (msg->kind == rattle_msgs::SimAck::READY) {  // before any gnc/ekf
      if (it->second.stamp < -1.0) it->second = Answer{-0.5, 0, it->second.ready_only};
    } else if (msg->header.stamp.toSec() > it->second.stamp) {
      it->second = Answer{msg->header.stamp.toSec(), msg->published, it->second.ready_only};
    }
  }
  command_arrived_.notify_all();
}

bool SimRos::AllReady() {
  std::lock_guard<std::mutex> lock(sim_mutex_);
  for (const auto& a : answers_) {
    if (a.second.stamp < -1.0) return false;
  }
  return true;
}

bool SimRos::AwaitAnswers(double nav_stamp, std::unique_lock<std::mutex>* lock) {
  const Clock::time_point start = Clock::now();
  const Clock::time_point deadline = start + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(settings_.deterministic_timeout));
  // In slices, so that a shutdown (ROS's or the nodelet's) ends the wait at once.
  const auto wait = [&](const std::function<bool()>& done) {
    while (!done()) {
      if (!running_ || !ros::ok()) return true;
      if (Clock::now() >= deadline) return false;
      command_arrived_.wait_for(*lock, std::chrono::milliseconds(50));
    }
    return true;
  };
  bool commanded = false;
  const bool answered = wait([&] {
    commanded = false;
    for (const auto& a : answers_) {
      if (a.second.ready_only) continue;
      if (a.second.stamp < nav_stamp - 1e-9) return false;
      commanded = commanded || a.second.published > 0;
    }
    return true;
  });
  // A command acts from the gnc/ekf stamp + nav.latency: the FAM's nozzles for it are stamped so.
  const double acts = nav_stamp + sim_->scenario().nav.latency;
  const bool nozzles = !answered || !commanded || wait([&] { return commands_.stamp >= acts - 1e-9; });
  // Then the chain: each link answers every message the one before it published for these nozzles.
  bool chained = true;
  if (answered && commanded && nozzles) {
    int expected = commands_.stamp < acts + 1e-9 ? commands_.count : 0;
    for (auto link = chain_.begin(); link != chain_.end() && expected > 0; ++link) {
      const StampCount& a = link->answered;
      chained = wait([&] { return a.stamp > acts + 1e-9 || (a.stamp > acts - 1e-9 && a.count >= expected); });
      if (!chained) {  // its deadline passed: the link is gone, the run goes on without it (said and counted)
        ROS_ERROR_STREAM("astrobee_sim_lite: deterministic mode: "
                         << link->name << " has not answered the commands for " << acts << " for "
                         << settings_.deterministic_timeout << " s; stepping on without it");
        chain_.erase(link);
        break;
      }
      expected = std::abs(a.stamp - acts) < 1e-9 ? a.forwarded : 0;
    }
  }
  answer_wait_s_ += std::chrono::duration<double>(Clock::now() - start).count();
  if (!answered && running_ && ros::ok()) {
    // A component that does not answer for deterministic_timeout is gone (unloaded, crashed): the run goes
    // on without it (no longer deterministic: counted, and said).
    for (auto it = answers_.begin(); it != answers_.end();) {
      if (!it->second.ready_only && it->second.stamp < nav_stamp - 1e-9) {
        ROS_ERROR_STREAM("astrobee_sim_lite: deterministic mode: "
                         << it->first << " has not answered gnc/ekf " << nav_stamp << " for "
                         << settings_.deterministic_timeout << " s; stepping on without it");
        it = answers_.erase(it);
      } else {
        ++it;
      }
    }
  }
  return answered && nozzles && chained;
}

std::uint64_t SimRos::LateInputs() {
  std::lock_guard<std::mutex> lock(sim_mutex_);
  std::uint64_t n = 0;
  for (const auto& c : late_inputs_) n += c.second;
  return n;
}

void SimRos::Loop() {
  const Clock::time_point delay_end =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(settings_.start_delay));
  const Clock::time_point subscriber_deadline = delay_end + std::chrono::seconds(60);
  const auto waiting = [&] {
    const Clock::time_point now = Clock::now();
    if (now < delay_end) return true;
    const int n = settings_.wait_for_subscribers, m = settings_.wait_for_truth_subscribers;
    const bool connected =
        static_cast<int>(pub_ekf_.getNumSubscribers()) >= n && static_cast<int>(pub_wrench_.getNumSubscribers()) >= m;
    if (!connected && now >= subscriber_deadline) {
      ROS_WARN_STREAM("astrobee_sim_lite: starting without " << n << " subscribers on gnc/ekf and " << m
                                                             << " on sim/applied_wrench");
      return false;
    }
    if (connected && settings_.deterministic && !AllReady()) {
      if (now >= subscriber_deadline) {
        ROS_WARN_STREAM("astrobee_sim_lite: starting without every deterministic component's answer");
        return false;
      }
      return true;
    }
    return !connected;
  };
  while (running_ && ros::ok() && waiting()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const Clock::time_point wall_start = Clock::now();
  Clock::time_point schedule_origin = wall_start;
  double sim_origin = 0.0;
  double next_diagnostics = settings_.diagnostics_period;
  std::uint64_t step = 0;
  while (running_ && ros::ok()) {
    bool obstacles_changed = false;
    Input applied_before, applied_after;
    double t = 0.0;
    {
      std::lock_guard<std::mutex> lock(sim_mutex_);
      applied_before = sim_->applied_wrench();
      obstacles_changed = sim_->Step();
      applied_after = sim_->applied_wrench();
      t = sim_->time();
    }
    ++step;
    // Deterministic mode: /clock at the navigation rate only. No component decides on ros::Time::now() then
    // (gnc/ekf stamps are their clock), and each /clock goes to every process: a third of the messages.
    const bool tick = step % steps_per_publish_ == 0;
    if (tick || !settings_.deterministic) {
      clock_msg_.clock = ros::Time(t);
      // Deterministic mode: this process's clock is set here, before anything is published for t. Through
      // its own /clock subscription (roscpp's internal thread) it changed whenever that thread ran, and a
      // message published for t could be stamped on receipt with the time before t (seen with SCHED_BATCH,
      // where a woken thread waits its turn). Other processes keep their /clock.
      if (settings_.deterministic) ros::Time::setNow(clock_msg_.clock);
      pub_clock_.publish(clock_msg_);
    }
    if (obstacles_changed) PublishObstacles();
    if (tick) {
      const double nav_stamp = PublishTick();
      if (settings_.deterministic && nav_stamp >= 0.0) {
        // Every component answers each navigation update, the controllers with their command: sim time
        // stands still until they have (deterministic mode).
        std::unique_lock<std::mutex> lock(sim_mutex_);
        const Clock::time_point wait_start = Clock::now();
        if (!AwaitAnswers(nav_stamp, &lock)) ++deterministic_timeouts_;
        schedule_origin += Clock::now() - wait_start;
        // Shutting down (the coordinator's end of the run): no step past the last answered update, so a
        // bag ends at the same update whatever the teardown's timing.
        if (!running_ || !ros::ok()) break;
      } else if (settings_.lockstep && nav_stamp >= 0.0) {
        // The controller answers each navigation update; stepping on without its answer would let
        // sim time run ahead of a loaded machine. Wait (bounded) for the command stamped when it acts,
        // >= the gnc/ekf stamp + nav.latency = now (the answer to the previous update is stamped
        // exactly the next update's stamp: waiting for >= the stamp alone never waited with latency on,
        // and RATTLE's commands went stale under load). A dropped gnc/ekf has no answer to wait for.
        std::unique_lock<std::mutex> lock(sim_mutex_);
        const bool commanding = commands_.stamp >= nav_stamp - settings_.lockstep_window;
        const double answer = nav_stamp + sim_->scenario().nav.latency;
        const Clock::time_point wait_start = Clock::now();
        const bool answered =
            !commanding ||
            command_arrived_.wait_for(lock, std::chrono::duration<double>(settings_.lockstep_timeout),
                                      [this, answer] { return commands_.stamp >= answer - 1e-9 || !running_; });
        if (!answered) ++lockstep_timeouts_;
        // Waiting pauses the schedule: the sim must not catch the wait up later in a burst faster than
        // real_time_factor (after a stalled controller that burst ran sim time 12x faster than the wall,
        // so the bridge's service calls took seconds of sim time).
        schedule_origin += Clock::now() - wait_start;
      }
    } else if (applied_after != applied_before) {
      // Zero-order hold: a new applied wrench is announced at the step where it takes effect.
      wrench_msg_.header.stamp = ros::Time(t - sim_->dt());
      WrenchToMsg(applied_after, &wrench_msg_.wrench);
      pub_wrench_.publish(wrench_msg_);
    }
    if (t >= next_diagnostics) {
      const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
      achieved_rtf_ = wall > 0.0 ? t / wall : 0.0;
      PublishDiagnostics(false);
      next_diagnostics += settings_.diagnostics_period;
    }
    if (settings_.stop_time > 0.0 && t >= settings_.stop_time) {
      PublishDiagnostics(true);
      ROS_INFO_STREAM("astrobee_sim_lite: stop_time " << settings_.stop_time << " s reached");
      running_ = false;
      if (settings_.shutdown_at_stop) {
        // Deterministic mode: the answers to the last update (and this report) reach a recorder in this
        // manager before the shutdown drops what is still queued, so the bag ends the same in every run.
        if (settings_.deterministic) {
          std::this_thread::sleep_for(std::chrono::duration<double>(final_drain_));
        }
        ros::requestShutdown();
      }
      break;
    }

    if (settings_.unpaced) continue;
    // Pace against the wall clock: sim time t is due at origin + (t - sim_origin) / rtf.
    const Clock::time_point due =
        schedule_origin + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>((t - sim_origin) / real_time_factor_));
    const Clock::time_point now = Clock::now();
    if (due > now) {
      std::this_thread::sleep_until(due);
    } else if (std::chrono::duration<double>(now - due).count() > kMaxPacingLag) {
      ++pacing_overruns_;
      schedule_origin = now;
      sim_origin = t;
    }
  }
}

double SimRos::PublishTick() {
  NavMeasurement nav;
  ImuSample imu;
  State x;
  Input applied;
  double t;
  bool nav_due;
  Eigen::Vector4d nav_sigma;
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    nav_due = sim_->MeasureNav(&nav);
    nav_sigma = sim_->NavSigma();
    imu = sim_->MeasureImu();
    x = sim_->state();
    applied = sim_->applied_wrench();
    t = sim_->time();
  }
  const ros::Time stamp(t);
  const rattle::Scenario& scenario = sim_->scenario();

  double nav_stamp = -1.0;
  if (nav_due) {
    NavToEkfMsg(nav, nav_sigma, &ekf_msg_);
    ekf_msg_.header.stamp = ros::Time(nav.t);
    if (AllFinite(ekf_msg_)) {
      pub_ekf_.publish(ekf_msg_);
      nav_stamp = nav.t;
    } else {
      ++nan_outputs_suppressed_;
    }
  }
  StateToPoseMsg(x, &pose_msg_.pose);
  pose_msg_.header.stamp = stamp;
  pub_pose_.publish(pose_msg_);
  StateToTwistMsg(x, &twist_msg_.twist);
  twist_msg_.header.stamp = stamp;
  pub_twist_.publish(twist_msg_);
  ImuToMsg(imu, scenario.noise.imu, &imu_msg_);
  imu_msg_.header.stamp = stamp;
  pub_imu_.publish(imu_msg_);
  // Heartbeat of the zero-order hold: the wrench applied over the step that ends now.
  WrenchToMsg(applied, &wrench_msg_.wrench);
  wrench_msg_.header.stamp = ros::Time(t - sim_->dt());
  pub_wrench_.publish(wrench_msg_);

  if (tf_) {
    tf_msgs_[0].header.stamp = stamp;
    PoseToTransformMsg(pose_msg_.pose, &tf_msgs_[0].transform);
    tf_msgs_[1].header.stamp = stamp;
    PoseToTransformMsg(ekf_msg_.pose, &tf_msgs_[1].transform);
    tf_->sendTransform(tf_msgs_);
  }
  if (sim_->fam_actuator()) PublishPmc(t);
  return nav_stamp;
}

void SimRos::PublishPmc(double t) {
  bool state_changed = false;
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    const PmcActuator& pmc = sim_->pmc();
    for (int m = 0; m < 2; ++m) {
      const std::int32_t st = static_cast<std::int32_t>(pmc.state(m));
      state_changed = state_changed || st != pmc_state_msg_.states[m];
      pmc_state_msg_.states[m] = st;
    }
    PmcToTelemetryMsg(pmc, gazebo_rpm_telemetry_, &pmc_telemetry_msg_);
  }
  pmc_telemetry_msg_.header.stamp = ros::Time(t);
  pub_pmc_telemetry_.publish(pmc_telemetry_msg_);
  if (state_changed) {
    pmc_state_msg_.header.stamp = ros::Time(t);
    pub_pmc_state_.publish(pmc_state_msg_);
  }
}

void SimRos::PublishObstacles() {
  // What the robot knows (perceived obstacles in its navigation frame), and the truth beside it.
  rattle_msgs::EllipsoidArray msg, truth;
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    EllipsoidsToMsg(sim_->ReportedObstacles(), &msg);
    EllipsoidsToMsg(sim_->obstacles(), &truth);
    msg.revision = truth.revision = sim_->obstacle_revision();
    msg.header.stamp = truth.header.stamp = ros::Time(sim_->time());
  }
  msg.header.frame_id = truth.header.frame_id = topics::kFrameWorld;
  pub_obstacles_.publish(msg);
  pub_truth_obstacles_.publish(truth);
}

void SimRos::PublishDiagnostics(bool final_report) {
  diagnostic_msgs::DiagnosticArray array;
  diagnostic_msgs::DiagnosticStatus status;
  status.name = "astrobee_sim_lite";
  status.hardware_id = "sim";
  SimCounters c;
  rattle::InertialParams p;
  double t;
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    c = sim_->counters();
    p = sim_->params();
    t = sim_->time();
  }
  array.header.stamp = ros::Time(t);
  if (c.state_faults > 0 || nan_outputs_suppressed_ > 0) {
    status.level = diagnostic_msgs::DiagnosticStatus::ERROR;
    status.message = "non-finite state encountered";
  } else if (c.rejected_nonfinite > 0) {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = "non-finite commands rejected";
  } else if (c.wrong_actuator > 0 || malformed_pmc_commands_ > 0) {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    status.message =
        c.wrong_actuator > 0 ? "commands for the other actuator ignored" : "malformed hw/pmc/command ignored";
  } else {
    status.level = diagnostic_msgs::DiagnosticStatus::OK;
    status.message = final_report ? "finished" : "running";
  }
  status.values = {KeyValue("sim_time", t),
                   KeyValue("steps", c.steps),
                   KeyValue("commands", c.commands),
                   KeyValue("rejected_nonfinite", c.rejected_nonfinite),
                   KeyValue("saturated", c.saturated),
                   KeyValue("watchdog_trips", c.watchdog_trips),
                   KeyValue("events_applied", c.events_applied),
                   KeyValue("state_faults", c.state_faults),
                   KeyValue("wrong_actuator_commands", c.wrong_actuator),
                   KeyValue("malformed_pmc_commands", malformed_pmc_commands_.load()),
                   KeyValue("nav_dropped", c.nav_dropped),
                   KeyValue("nan_outputs_suppressed", nan_outputs_suppressed_),
                   KeyValue("pacing_overruns", pacing_overruns_),
                   KeyValue("lockstep_timeouts", lockstep_timeouts_),
                   KeyValue("deterministic", settings_.deterministic ? 1.0 : 0.0),
                   KeyValue("deterministic_timeouts", deterministic_timeouts_),
                   KeyValue("deterministic_late_inputs", LateInputs()),
                   KeyValue("unknown_answers", unknown_answers_),
                   KeyValue("answer_wait_s", answer_wait_s_),
                   KeyValue("real_time_factor_target", real_time_factor_),
                   KeyValue("real_time_factor_achieved", achieved_rtf_),
                   KeyValue("true_mass", p.mass),
                   KeyValue("true_ixx", p.inertia.x()),
                   KeyValue("true_iyy", p.inertia.y()),
                   KeyValue("true_izz", p.inertia.z()),
                   KeyValue("finished", final_report ? 1.0 : 0.0)};
  array.status.push_back(status);
  pub_diag_.publish(array);
}

void SimRos::PublishConfigError(const std::string& error) {
  if (config_error_.empty()) {
    // Keep reporting, so monitors that connect later still see why the simulator is not running.
    config_error_ = error;
    error_timer_ = ros::NodeHandle().createWallTimer(
        ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { PublishConfigError(config_error_); });
  }
  diagnostic_msgs::DiagnosticArray array;
  array.status.push_back(rattle::ConfigErrorStatus("astrobee_sim_lite", error));
  pub_diag_.publish(array);
}

}  // namespace astrobee_sim_lite
