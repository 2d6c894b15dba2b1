#include "rattle_planner/local_planner_ros.h"

#include <rattle_msgs/Event.h>
#include <rattle_msgs/InfoWeights.h>

#include <cmath>
#include <cstdio>

#include "rattle_core/fault_table.h"
#include "rattle_core/topics.h"
#include "rattle_planner/clearance_model.h"
#include "rattle_planner/local_reference.h"
#include "rattle_planner/planner_conversions.h"
#include "rattle_ros/events.h"
#include "rattle_ros/ros_params.h"

namespace rattle_planner {

namespace topics = rattle::topics;

namespace {

constexpr char kNodeName[] = "local_planner";
constexpr double kDeterministicTimeLimit = 1e6;  // [s]: no wall-clock limit

}  // namespace

LocalPlannerRos::~LocalPlannerRos() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

bool LocalPlannerRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  pub_diag_ = nh.advertise<diagnostic_msgs::DiagnosticArray>(topics::kDiagnostics, 10);
  diag_timer_ =
      nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { PublishDiagnostics(); });
  deterministic_.Start(nh, kNodeName, false);  // ready once subscribed (end of Initialize)
  inputs_ = rattle::ComponentInputs(deterministic_.on());
  estimate_in_ = inputs_.Add<Estimate>([this](const Estimate& e, double t) { ApplyEstimate(e, t); });
  obstacle_in_ = inputs_.Add<rattle_msgs::EllipsoidArray::ConstPtr>(
      [this](const rattle_msgs::EllipsoidArray::ConstPtr& m, double) { ApplyObstacles(*m); });
  tube_in_ = inputs_.Add<TubeTightening>(
      [this](const TubeTightening& tube, double) {
        tube_ = tube;
        ++tube_updates_;
      },
      rattle::kNextUpdate);
  try {
    settings_ = LoadLocalPlannerNodeSettings(rattle::PrivateParams(pnh), rattle::ParamPrefix(pnh));
    // Deterministic mode: the solver's wall-clock limit would make the plan depend on the machine's load;
    // it stops on max_iterations (the retries' doubled) instead.
    if (deterministic_.on()) settings_.planner.time_limit = kDeterministicTimeLimit;
    planner_ = std::make_unique<LocalPlanner>(settings_.planner);
    results_ = LocalResultPolicy(settings_);
    ReplanPolicySettings mass;
    mass.mass_threshold = settings_.mass_replan_threshold;
    mass.mass_min_interval = settings_.mass_replan_interval;
    mass.stall_timeout = 0.0;
    mass_replan_ = ReplanPolicy(mass);
  } catch (const std::exception& e) {
    config_error_ = e.what();
    *error = config_error_;
    return false;
  }
  obstacles_ = settings_.scenario.obstacles;
  theta_ = settings_.scenario.robot.estimate;
  sigma_ = settings_.scenario.robot.sigma;
  pub_plan_ = nh.advertise<rattle_msgs::Plan>(topics::kLocalPlan, 2, true);
  pub_weights_ = nh.advertise<rattle_msgs::InfoWeights>(topics::kInfoWeights, 2, true);
  pub_events_ = nh.advertise<rattle_msgs::Event>(topics::kEvents, 20);
  sub_ekf_ = nh.subscribe(topics::kGncEkf, 5, &LocalPlannerRos::OnEkf, this, ros::TransportHints().tcpNoDelay());
  sub_param_ = nh.subscribe(topics::kParamEst, 5, &LocalPlannerRos::OnParamEst, this);
  sub_global_ = nh.subscribe(topics::kGlobalPlan, 2, &LocalPlannerRos::OnGlobalPlan, this);
  sub_obstacles_ = nh.subscribe(topics::kObstacles, 5, &LocalPlannerRos::OnObstacles, this);
  if (settings_.follow_tube) sub_tube_ = nh.subscribe(topics::kTube, 2, &LocalPlannerRos::OnTube, this);
  solve_ms_.set_period_ms(1e3 * settings_.replan_period);  // a plan must be ready before the next is due
  next_period_ = settings_.replan_period;
  if (!deterministic_.on())
    timer_ = nh.createTimer(ros::Duration(settings_.replan_period), &LocalPlannerRos::OnTimer, this);
  worker_ = std::thread(&LocalPlannerRos::Worker, this);
  deterministic_.Ready();
  return true;
}

void LocalPlannerRos::OnEkf(const ff_msgs::EkfState::ConstPtr& msg) {
  rattle::State x = StateFromEkf(*msg);
  std::unique_lock<std::mutex> lock(mutex_);
  if (!x.allFinite() || std::abs(x.segment<4>(rattle::kQuat).norm() - 1.0) > 0.1 ||
      (have_state_ && msg->header.stamp < state_stamp_)) {
    ++rejected_states_;
  } else {
    x.segment<4>(rattle::kQuat).normalize();
    state_ = x;
    state_stamp_ = msg->header.stamp;
    have_state_ = true;
  }
  if (!deterministic_.on()) return;
  // Deterministic mode: the inputs due, the plan due, and the answer once it is out.
  const double t = msg->header.stamp.toSec();
  inputs_.OnUpdate(t);
  if (t >= next_period_) {
    while (next_period_ <= t) next_period_ += settings_.replan_period;
    results_.OnPeriod();
    requested_ = true;
    request_reason_ = "replan period";
  }
  deterministic_.set_late_inputs(inputs_.late());
  if ((requested_ && have_state_ && have_global_) || busy_ || gate_.owed()) {
    // The worker answers once the plan is out. Waiting here held one of the manager's threads, and with it
    // every nodelet queue that thread serves (their wall-clock heartbeats stopped: a hand-back).
    gate_.Owe(msg->header.stamp);
    wake_.notify_one();
    return;
  }
  lock.unlock();
  deterministic_.Ack(msg->header.stamp);
}

void LocalPlannerRos::OnParamEst(const rattle_msgs::ParamEstimate::ConstPtr& msg) {
  rattle::Theta theta, sigma;
  for (int i = 0; i < 4; ++i) {
    theta(i) = msg->theta[i];
    sigma(i) = msg->sigma[i];
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!theta.allFinite() || !sigma.allFinite() || (theta.array() <= 0.0).any() || (sigma.array() <= 0.0).any()) {
    ++rejected_estimates_;
    return;
  }
  estimate_in_->Receive(msg->header.stamp.toSec(), Estimate{theta, sigma, msg->model_change != 0});
  if (requested_ && !inputs_.deterministic()) wake_.notify_one();  // (deterministic: the update wakes it)
}

void LocalPlannerRos::ApplyEstimate(const Estimate& e, double t) {
  theta_ = e.theta;
  sigma_ = e.sigma;
  if (e.model_change) model_change_t_ = t;
  RequestForEstimate(e.theta(0), e.model_change, t);
}

void LocalPlannerRos::RequestForEstimate(double mass, bool model_change, double t) {
  if (requested_ || !mass_replan_.has_plan()) return;
  if (!model_change && mass_replan_.OnMass(mass, t) != ReplanTrigger::kMass) return;
  char why[96];
  if (model_change) {
    std::snprintf(why, sizeof(why), "model change");
  } else {
    std::snprintf(why, sizeof(why), "mass estimate changed: %.3f -> %.3f kg", mass_replan_.plan_mass(), mass);
  }
  request_reason_ = why;
  requested_ = true;
  plan_now_ = true;          // from where the robot is: the plan in force was made for the other mass
  mass_replan_.OnFailed(t);  // the interval counts from this request
}

void LocalPlannerRos::OnGlobalPlan(const rattle_msgs::Plan::ConstPtr& msg) {
  GlobalPlan plan;
  std::string reason;
  const bool ok = GlobalPlanFromMsg(*msg, &plan, &reason);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!ok) {
    ++rejected_plans_;
    ROS_WARN_STREAM_THROTTLE(5.0, "rattle_planner/local: global plan rejected: " << reason);
    return;
  }
  global_ = std::move(plan);
  global_stamp_ = msg->header.stamp;
  global_progress_ = 0.0;
  global_id_ = msg->plan_id;
  have_global_ = true;
  // A new global plan replaces the guidance at once (e.g. a replan around a new obstacle); in
  // deterministic mode at the next gnc/ekf (the global planner sends it while answering one).
  requested_ = true;
  request_reason_ = "global plan " + std::to_string(msg->plan_id);
  if (!deterministic_.on()) wake_.notify_one();
}

void LocalPlannerRos::OnObstacles(const rattle_msgs::EllipsoidArray::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  obstacle_in_->Receive(msg->header.stamp.toSec(), msg);
  if (requested_ && !inputs_.deterministic()) wake_.notify_one();  // (deterministic: the update wakes it)
}

void LocalPlannerRos::ApplyObstacles(const rattle_msgs::EllipsoidArray& msg) {
  std::string reason;
  if (!obstacle_input_.Accept(msg, &obstacles_, &reason)) return;
  // A perceived obstacle re-detected where the robot can reach before the next period: plan again now
  // (ClearanceModel's MovedPerceivedNear). Between periods the relief would not hold (iss_replan flew 4.4
  // cm inside an astronaut's margin as its report wandered toward a 12 s old plan).
  if (!have_state_ || previous_states_.empty()) return;
  const double reach =
      settings_.planner.obstacle_margin + applied_tube_.margin + settings_.planner.max_speed * settings_.replan_period;
  // An obstacle that appeared within reach (a crew member): plan again at once, from the current state, not
  // plan_lead ahead on a plan made without it (fresh passage draw 433: a crew member appearing 0.125 m ahead
  // of a robot closing at 3.6 cm/s; flying 3 s more of the old plan first, the braking came too late).
  const int appeared =
      AppearedNear(plan_obstacles_, obstacles_, state_.head<3>(), settings_.scenario.robot.radius, reach);
  if (appeared >= 0) {
    plan_now_ = true;
    if (!requested_) {
      requested_ = true;
      request_reason_ = obstacles_[static_cast<std::size_t>(appeared)].name + " appeared";
    }
    return;
  }
  if (!settings_.replan_on_redetection || requested_) return;
  const int moved = MovedPerceivedNear(plan_obstacles_, obstacles_, state_.head<3>(), settings_.scenario.robot.radius,
                                       reach, ClearanceModel().replan_shift);
  if (moved < 0) return;
  requested_ = true;
  request_reason_ = obstacles_[static_cast<std::size_t>(moved)].name + " re-detected";
}

void LocalPlannerRos::OnTube(const rattle_msgs::Tube::ConstPtr& msg) {
  TubeTightening t;
  t.margin = TubeMargin(msg->z_box_position, msg->z_round_position);
  {
    TubeClearance c;
    c.margin = t.margin;
    c.perceived = PerceivedTubeMargin(msg->z_box_position, msg->z_round_perceived);
    t.perceived_relief = ClearanceModel().PerceivedRelief(c);  // 0 without the perceived part
  }
  t.force = msg->u_nominal[0];
  t.speed = std::sqrt(3.0) * msg->z_max[3];
  t.position = msg->z_max[0];
  std::lock_guard<std::mutex> lock(mutex_);
  // An infeasible tube (the controller holds) or a malformed one leaves the last tightening in force.
  if (!msg->feasible || !std::isfinite(t.margin) || !std::isfinite(t.force) || !std::isfinite(t.speed) ||
      !std::isfinite(t.position) || t.margin < 0.0 || !(t.force > 0.0) || t.speed < 0.0 || t.position < 0.0) {
    ++rejected_tubes_;
    return;
  }
  tube_in_->Receive(msg->header.stamp.toSec(), t);
}

void LocalPlannerRos::OnTimer(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  results_.OnPeriod();
  requested_ = true;
  request_reason_ = "replan period";
  wake_.notify_one();
}

void LocalPlannerRos::Worker() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    busy_ = false;
    const auto has_work = [&] { return requested_ && have_state_ && have_global_; };
    if (!gate_.WaitForWork(
            &lock, &wake_, [&] { return stop_; }, has_work))
      return;
    busy_ = true;
    requested_ = false;
    const std::string why = request_reason_;
    // Every plan (periodic, or for a new global plan) starts plan_lead ahead on the plan being flown:
    // one started "now" arrives a solve time late, and at real_time_factor 5 that is seconds of
    // flight the controller would have to make up at once.
    if (!(tube_ == applied_tube_)) {
      // The planner as configured, tightened by the controller's current tube.
      try {
        planner_ = std::make_unique<LocalPlanner>(TightenByTube(settings_.planner, tube_, settings_.tube_force_share));
        applied_tube_ = tube_;
      } catch (const std::exception& e) {
        ++rejected_tubes_;
        ROS_WARN_STREAM_THROTTLE(5.0, "rattle_planner/local: tube tightening rejected: " << e.what());
        tube_ = applied_tube_;
      }
    }
    const PlanStart start =
        ChoosePlanStart(previous_states_, previous_stamp_.toSec(), settings_.planner.dt, state_stamp_.toSec(), state_,
                        plan_now_ ? 0.0 : settings_.plan_lead, settings_.max_deviation);
    plan_now_ = false;
    const ros::Time stamp(start.t0);
    // The reference starts at most reference_lead ahead of where the plan's start is on the global plan
    // (searched forward from the last plan's: the robot does not go back along it), at most at the clock's
    // time on it.
    const double clock = (stamp - global_stamp_).toSec();
    global_progress_ =
        PlanProgress(global_, start.x0.segment<3>(rattle::kPos), global_progress_, clock, 0.5 * settings_.planner.dt);
    const double t_from = std::max(global_progress_, std::min(clock, global_progress_ + settings_.reference_lead));
    const InfoWeights weights = settings_.info_aware ? CovarWeight(sigma_, settings_.weights) : InfoWeights();
    LocalProblem problem = MakeLocalProblem(planner_->settings(), settings_.scenario, global_, t_from, start.x0, theta_,
                                            sigma_, weights.gamma, obstacles_);
    plan_obstacles_ = obstacles_;
    problem.bounds.min.array() += applied_tube_.position;
    problem.bounds.max.array() -= applied_tube_.position;
    if (problem.final_horizon && !settings_.info_on_final_horizon) {
      // The approach to the goal settles at the goal attitude; excitation there would fight it. (The
      // weights topic still carries COVARWEIGHT's; the plan's gamma field what was used.)
      problem.gamma.setZero();
    }
    // The previous plan's remainder (from the node reached at t0) is the fallback and the warm start's
    // beginning (the planner completes it by tracking the reference).
    const int n = settings_.planner.horizon_nodes;
    if (static_cast<int>(previous_inputs_.size()) == n) {
      problem.initial_inputs = ShiftedInputs(previous_inputs_, start.elapsed_nodes);
      // The previous plan's remainder is no fallback while the model is learned again after a change (a
      // grasp), nor for a plan made before it: its rollout at the estimate still converging looks safe, and
      // flown on a robot 10 kg heavier it carried the robot 6 cm out of the bounds (rattle faults'
      // payload_10kg, seed 7). The fallback is then braking, at the controller's own authority.
      const bool made_before_change = model_change_t_ >= previous_stamp_.toSec() - settings_.plan_lead;
      const double since = model_change_t_ < 0.0 ? -1.0 : start.t0 - model_change_t_;
      const bool relearning = since >= 0.0 && since < settings_.relearn_wait;
      if (!made_before_change && !relearning) problem.previous_inputs = problem.initial_inputs;
    }
    const rattle::Theta sigma = sigma_;
    // A retry (after an unsolved plan) gets the solver's limits doubled per retry.
    std::unique_ptr<LocalPlanner> retry_planner;
    if (results_.period_retries() > 0) {
      retry_planner = std::make_unique<LocalPlanner>(RetrySettings(planner_->settings(), results_.period_retries()));
    }
    const LocalPlanner& solver = retry_planner ? *retry_planner : *planner_;
    const double made_at = state_stamp_.toSec();  // for the mass trigger's interval (t0 is plan_lead ahead)
    lock.unlock();

    const LocalPlanResult result = solver.Plan(problem);
    rattle_msgs::InfoWeights weights_msg;
    InfoWeightsToMsg(weights, settings_.weights, sigma, stamp, &weights_msg);
    pub_weights_.publish(weights_msg);

    lock.lock();
    solve_ms_.Add(1e3 * result.solve_time_s);
    char buf[320];
    // Unsolved: no plan, or the chain fell back to the previous remainder or to braking (flown meanwhile).
    const bool unsolved = !result.ok() || result.status == LocalPlanStatus::kFallbackPrevious ||
                          result.status == LocalPlanStatus::kFallbackBrake;
    std::string retry_note;
    const double since_change = model_change_t_ < 0.0 ? -1.0 : stamp.toSec() - model_change_t_;
    const LocalResultPolicy::Decision decision = results_.OnResult(unsolved, since_change);
    const bool fault_now = decision.fault_now;
    if (decision.holding) {
      char note[128];
      std::snprintf(note, sizeof(note), "; holding while the model is learned again (model change %.0f s ago)",
                    since_change);
      retry_note = note;
    }
    if (decision.retry) {
      requested_ = true;
      request_reason_ =
          "retry " + std::to_string(results_.period_retries()) + " of " + std::to_string(results_.plan_retries());
      retry_note += "; retrying with the solver's limits x" + std::to_string(1 << results_.period_retries());
    }
    if (!result.ok()) {
      ++invalid_;
      std::snprintf(buf, sizeof(buf), "no local plan (%s): %s%s", why.c_str(), result.reason.c_str(),
                    retry_note.c_str());
      last_result_ = buf;
      const std::string fault = fault_now ? FailureStreakReason() : std::string();
      lock.unlock();
      if (fault.empty()) {
        PublishEvent(rattle_msgs::Event::LOCAL_PLAN_MISSED, last_result_);
      } else {
        PublishEvent(rattle_msgs::Event::LOCAL_PLANNING_FAILED, fault);
      }
      lock.lock();
      continue;
    }
    if (result.fallback) {
      ++fallbacks_;
      if (result.time_limited) ++time_limit_fallbacks_;
    } else {
      ++solved_;
    }
    // A solver that keeps failing is FSW's business too: raised after kFailingStreak fallbacks in a row.
    if (results_.OnPublished(result.fallback)) {
      if (heartbeat_) {
        heartbeat_->Raise(rattle::faults::kLocalPlannerFailing,
                          std::to_string(results_.fallback_streak()) + " fallback plans in a row: " + result.reason);
      }
    } else if (!result.fallback && heartbeat_) {
      heartbeat_->Clear(rattle::faults::kLocalPlannerFailing);
    }
    previous_inputs_ = result.inputs;
    previous_states_ = result.states;
    previous_stamp_ = stamp;
    mass_replan_.OnPlanned(problem.theta(0), made_at);
    const std::uint32_t id = ++plan_id_;
    if (result.start_violation > 0.0) ++starts_inside_margin_;
    char inside[96] = "";
    if (result.start_violation > 0.0) {
      std::snprintf(inside, sizeof(inside), "; start %.1f mm inside the obstacle margin or bounds (recovering)",
                    1e3 * result.start_violation);
    }
    std::snprintf(buf, sizeof(buf), "local plan %u (%s): %s, %d iterations, %.0f ms, end %.3f m off%s%s%s%s", id,
                  why.c_str(), LocalPlanStatusName(result.status), result.iterations, 1e3 * result.solve_time_s,
                  result.end_error, inside, result.fallback ? ": " : "", result.fallback ? result.reason.c_str() : "",
                  retry_note.c_str());
    last_result_ = buf;
    const std::string fault = fault_now ? FailureStreakReason() : std::string();
    lock.unlock();

    rattle_msgs::Plan msg;
    LocalPlanToMsg(result, settings_.planner.dt, stamp, id, &msg);
    pub_plan_.publish(msg);  // the fallback (braking, or the previous remainder) is flown in any case
    if (!fault.empty()) {
      PublishEvent(rattle_msgs::Event::LOCAL_PLANNING_FAILED, fault);
    } else if (result.fallback) {
      PublishEvent(rattle_msgs::Event::LOCAL_PLAN_FALLBACK, last_result_);
    }
    lock.lock();
  }
}

std::string LocalPlannerRos::FailureStreakReason() const {
  return "local planning failed " + std::to_string(results_.failure_streak()) + " times in a row (" +
         std::to_string(results_.plan_retries()) + " retries per period): " + last_result_;
}

void LocalPlannerRos::PublishEvent(std::uint8_t event, const std::string& reason) {
  pub_events_.publish(rattle::MakeEvent(ros::Time::now(), kNodeName, event, reason));
}

void LocalPlannerRos::PublishDiagnostics() {
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  if (!config_error_.empty()) {
    array.status.push_back(rattle::ConfigErrorStatus("rattle_planner/local", config_error_));
    pub_diag_.publish(array);
    return;
  }
  diagnostic_msgs::DiagnosticStatus status;
  status.name = "rattle_planner/local";
  status.hardware_id = "rattle";
  std::lock_guard<std::mutex> lock(mutex_);
  status.level = invalid_ > 0 && solved_ == 0 ? diagnostic_msgs::DiagnosticStatus::ERROR
                 : fallbacks_ > 0             ? diagnostic_msgs::DiagnosticStatus::WARN
                                              : diagnostic_msgs::DiagnosticStatus::OK;
  status.message = last_result_.empty() ? (have_global_ ? "planning" : "waiting for a global plan") : last_result_;
  using rattle::KeyValue;
  status.values = {KeyValue("plans", plan_id_),
                   KeyValue("solved", static_cast<double>(solved_)),
                   KeyValue("fallbacks", static_cast<double>(fallbacks_)),
                   KeyValue("time_limit_fallbacks", static_cast<double>(time_limit_fallbacks_)),
                   KeyValue("retries", static_cast<double>(results_.retries())),
                   KeyValue("failure_streak", static_cast<double>(results_.failure_streak())),
                   KeyValue("no_plan", static_cast<double>(invalid_)),
                   KeyValue("starts_inside_margin", static_cast<double>(starts_inside_margin_)),
                   KeyValue("tube_updates", static_cast<double>(tube_updates_)),
                   KeyValue("rejected_tubes", static_cast<double>(rejected_tubes_)),
                   KeyValue("obstacle_margin", planner_ ? planner_->settings().obstacle_margin : 0.0),
                   KeyValue("force_limit", planner_ ? planner_->settings().force_max : 0.0),
                   KeyValue("speed_limit", planner_ ? planner_->settings().max_speed : 0.0),
                   KeyValue("replan_period_s", settings_.replan_period),
                   KeyValue("info_aware", settings_.info_aware ? 1.0 : 0.0),
                   KeyValue("rejected_states", static_cast<double>(rejected_states_)),
                   KeyValue("rejected_estimates", static_cast<double>(rejected_estimates_)),
                   KeyValue("rejected_global_plans", static_cast<double>(rejected_plans_)),
                   KeyValue("rejected_obstacle_sets", static_cast<double>(obstacle_input_.rejected()))};
  rattle::AppendTiming("solve_ms", solve_ms_, &status.values);
  array.status.push_back(status);
  pub_diag_.publish(array);
}

}  // namespace rattle_planner
