#include "rattle_planner/global_planner_ros.h"

#include <rattle_msgs/Plan.h>
#include <rattle_msgs/Status.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "rattle_core/fault_table.h"
#include "rattle_core/topics.h"
#include "rattle_planner/planner_conversions.h"
#include "rattle_ros/events.h"
#include "rattle_ros/ros_params.h"

namespace rattle_planner {

namespace topics = rattle::topics;

namespace {

constexpr char kNodeName[] = "global_planner";

std::string Describe(const GlobalPlanResult& r, std::uint32_t id, ReplanTrigger trigger, const std::string& detail,
                     int attempts) {
  char buf[320];
  char tries[48] = "";
  if (attempts > 1) std::snprintf(tries, sizeof(tries), " after %d attempts", attempts);
  if (r.ok()) {
    std::snprintf(buf, sizeof(buf), "plan %u (%s%s%s): %zu waypoints, %.0f s, %.2f m, %d iterations, %.1f ms%s", id,
                  ReplanTriggerName(trigger), detail.empty() ? "" : ": ", detail.c_str(), r.plan.waypoints.size(),
                  r.plan.Duration(), r.plan.PathLength(), r.iterations, 1e3 * r.solve_time_s, tries);
    if (r.shortcuts > 0) {
      const std::size_t n = std::strlen(buf);
      std::snprintf(buf + n, sizeof(buf) - n, " (%d shortcuts; %.0f s as found)", r.shortcuts, r.found_duration);
    }
    if (!r.escaping.empty()) {
      std::string names;
      for (const auto& n : r.escaping) names += (names.empty() ? "" : ", ") + n;
      return std::string(buf) + "; getting away from " + names + " first (the start was inside its margin)";
    }
  } else {
    std::snprintf(buf, sizeof(buf), "planning failed (%s%s%s)%s: %s: %s", ReplanTriggerName(trigger),
                  detail.empty() ? "" : ": ", detail.c_str(), tries, GlobalPlanStatusName(r.status), r.reason.c_str());
  }
  return buf;
}

}  // namespace

GlobalPlannerRos::~GlobalPlannerRos() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  done_.notify_all();
  if (worker_.joinable()) worker_.join();
}

bool GlobalPlannerRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  pub_diag_ = nh.advertise<diagnostic_msgs::DiagnosticArray>(topics::kDiagnostics, 10);
  diag_timer_ =
      nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { PublishDiagnostics(); });
  deterministic_.Start(nh, "global_planner", false);  // ready once subscribed (end of Initialize)
  inputs_ = rattle::ComponentInputs(deterministic_.on());
  handover_in_ =
      inputs_.Add<bool>([this](const bool& in_control, double) { ApplyHandover(in_control); }, rattle::kNextUpdate);
  mass_in_ = inputs_.Add<double>([this](const double& m, double) { ApplyMass(m); });
  obstacle_in_ = inputs_.Add<rattle_msgs::EllipsoidArray::ConstPtr>(
      [this](const rattle_msgs::EllipsoidArray::ConstPtr& m, double) { ApplyObstacles(*m); });
  tube_in_ =
      inputs_.Add<TubeClearance>([this](const TubeClearance& tube, double) { ApplyTube(tube); }, rattle::kNextUpdate);
  try {
    settings_ = LoadGlobalPlannerNodeSettings(rattle::PrivateParams(pnh), rattle::ParamPrefix(pnh));
    // Deterministic mode: a plan must not depend on the machine's load; max_iterations bounds it instead.
    if (deterministic_.on()) settings_.planner.time_limit = 1e6;
    planner_ = std::make_unique<GlobalPlanner>(settings_.planner);
  } catch (const std::exception& e) {
    config_error_ = e.what();
    *error = config_error_;
    return false;
  }
  solve_ms_.set_period_ms(1e3 * settings_.planner.time_limit);  // the planner's own deadline
  checker_ = std::make_unique<CollisionChecker>(settings_.planner.robot_semi_axes, settings_.planner.collision_margin);
  clearance_.local_margin = settings_.local_obstacle_margin;
  clearance_.slack = settings_.clearance_slack;
  obstacles_ = settings_.scenario.obstacles;  // until rattle/obstacles says otherwise
  checker_->SetObstacles(obstacles_);
  mass_ = settings_.scenario.robot.estimate(0);
  policy_ = ReplanPolicy(settings_.replan);
  next_seed_ = static_cast<unsigned int>(settings_.seed);

  pub_plan_ = nh.advertise<rattle_msgs::Plan>(topics::kGlobalPlan, 2, true);
  pub_markers_ = nh.advertise<visualization_msgs::MarkerArray>(topics::kGlobalPlanMarkers, 2, true);
  pub_events_ = nh.advertise<rattle_msgs::Event>(topics::kEvents, 20);
  sub_ekf_ = nh.subscribe(topics::kGncEkf, 5, &GlobalPlannerRos::OnEkf, this, ros::TransportHints().tcpNoDelay());
  sub_inertia_ = nh.subscribe(topics::kMobInertiaEst, 5, &GlobalPlannerRos::OnInertia, this);
  in_control_ = !settings_.wait_for_handover;
  if (settings_.wait_for_handover) {
    sub_handover_ = nh.subscribe(topics::kFswHandover, 5, &GlobalPlannerRos::OnHandover, this);
  }
  sub_obstacles_ = nh.subscribe(topics::kObstacles, 5, &GlobalPlannerRos::OnObstacles, this);
  if (settings_.follow_tube) sub_tube_ = nh.subscribe(topics::kTube, 5, &GlobalPlannerRos::OnTube, this);
  srv_replan_ = nh.advertiseService(topics::kReplanService, &GlobalPlannerRos::OnReplan, this);
  worker_ = std::thread(&GlobalPlannerRos::Worker, this);
  deterministic_.Ready();
  return true;
}

void GlobalPlannerRos::OnEkf(const ff_msgs::EkfState::ConstPtr& msg) {
  const Vector6d x = StateFromEkf(*msg).head<6>();
  std::unique_lock<std::mutex> lock(mutex_);
  if (!x.allFinite() || (have_state_ && msg->header.stamp < state_stamp_)) {
    ++rejected_states_;
    lock.unlock();
    deterministic_.Ack(msg->header.stamp);
    return;
  }
  state_ = x;
  state_stamp_ = msg->header.stamp;
  have_state_ = true;
  if (deterministic_.on()) {
    const double t = state_stamp_.toSec();
    inputs_.OnUpdate(t);
    deterministic_.set_late_inputs(inputs_.late());
  }
  MaybeRequestInitial();
  const double goal_distance = (x.head<3>() - settings_.scenario.goal.position).norm();
  if (in_control_ && !planning_ && pending_ == ReplanTrigger::kNone &&
      policy_.OnGoalDistance(goal_distance, state_stamp_.toSec()) == ReplanTrigger::kStall) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), "%.3f m from the goal, no closer by %.2f m for %.0f s", goal_distance,
                  settings_.replan.stall_progress, settings_.replan.stall_timeout);
    Request(ReplanTrigger::kStall, buf);
  }
  // A route refused for the tube is tried once more when the wait is over (then refused for good).
  if (waiting_for_tube_ && !planning_ && pending_ == ReplanTrigger::kNone &&
      state_stamp_.toSec() - refused_since_ >= settings_.tube_wait) {
    waiting_for_tube_ = false;
    Request(ReplanTrigger::kTube, "waited for the tube to shrink");
  } else if (waiting_for_tube_ && in_control_ && !planning_ && pending_ == ReplanTrigger::kNone &&
             settings_.tube_retry_period > 0.0 && state_stamp_.toSec() - answered_at_ >= settings_.tube_retry_period) {
    Request(ReplanTrigger::kTube, "the route sought again while waiting for the tube (an RRT can miss a passage)");
  }
  if (deterministic_.on()) {
    if (pending_ != ReplanTrigger::kNone || planning_ || gate_.owed()) {
      // The worker answers once the plan is out. Waiting here held one of the manager's threads for the
      // seconds a refused route's ladder takes, and every nodelet queue that thread serves: the
      // coordinator's wall-clock heartbeat stopped for 3 s and the hand-over handed back (iss_replan).
      gate_.Owe(msg->header.stamp);
      wake_.notify_one();
      return;
    }
    lock.unlock();
    deterministic_.Ack(msg->header.stamp);
    return;
  }
  if (pending_ != ReplanTrigger::kNone) wake_.notify_one();
}

void GlobalPlannerRos::MaybeRequestInitial() {
  if (initial_requested_ || !have_state_ || !in_control_ || !settings_.plan_on_start || plan_id_ != 0) return;
  initial_requested_ = true;
  Request(ReplanTrigger::kInitial, "");
}

void GlobalPlannerRos::OnHandover(const rattle_msgs::Handover::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  handover_in_->Receive(msg->header.stamp.toSec(), msg->rattle_in_control != 0);
}

void GlobalPlannerRos::ApplyHandover(bool rattle_in_control) {
  in_control_ = rattle_in_control;
  MaybeRequestInitial();
  if (pending_ != ReplanTrigger::kNone && !deterministic_.on()) wake_.notify_one();
}

void GlobalPlannerRos::OnInertia(const geometry_msgs::InertiaStamped::ConstPtr& msg) {
  const double m = msg->inertia.m;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!std::isfinite(m) || m <= 0.0) {
    ++rejected_masses_;
    return;
  }
  mass_in_->Receive(msg->header.stamp.toSec(), m);
}

void GlobalPlannerRos::ApplyMass(double m) {
  mass_ = m;
  // While a plan is being computed the policy still compares with the previous plan's mass: wait.
  if (!planning_ && pending_ == ReplanTrigger::kNone &&
      policy_.OnMass(m, state_stamp_.toSec()) == ReplanTrigger::kMass) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "%.3f kg -> %.3f kg", policy_.plan_mass(), m);
    Request(ReplanTrigger::kMass, buf);
  }
}

void GlobalPlannerRos::OnTube(const rattle_msgs::Tube::ConstPtr& msg) {
  TubeClearance tube;
  tube.margin = TubeMargin(msg->z_box_position, msg->z_round_position);
  tube.position = msg->z_max[0];
  // Once the mass is known the mass term is gone: the rest of Z's position bound, along any normal.
  tube.floor = std::sqrt(3.0) * msg->z_part_force_error +
               std::sqrt(msg->z_part_white * msg->z_part_white + msg->z_part_bias * msg->z_part_bias) +
               msg->z_part_latency;
  tube.perceived = PerceivedTubeMargin(msg->z_box_position, msg->z_round_perceived);
  std::lock_guard<std::mutex> lock(mutex_);
  // An infeasible tube (the controller holds) or a malformed one leaves the last clearance in force.
  if (!msg->feasible || !std::isfinite(tube.margin) || !std::isfinite(tube.position) || !std::isfinite(tube.floor) ||
      tube.margin < 0.0 || tube.position < 0.0 || tube.floor < 0.0) {
    return;
  }
  tube_in_->Receive(msg->header.stamp.toSec(), tube);
}

double GlobalPlannerRos::CurrentMargin() const {
  return have_tube_ ? clearance_.GlobalMargin(tube_) : settings_.planner.collision_margin;
}

void GlobalPlannerRos::ApplyTube(const TubeClearance& tube) {
  const double before = CurrentMargin();
  tube_ = tube;
  have_tube_ = true;
  const double margin = CurrentMargin();
  if (std::fabs(margin - before) > 1e-4) {
    checker_ = std::make_unique<CollisionChecker>(settings_.planner.robot_semi_axes, margin);
    checker_->SetObstacles(obstacles_);
    KeepPlanEscape();
  }
  // The plan in force is checked against each re-detection of a perceived obstacle (it moves with the
  // navigation bias, ~5 mm every 0.3 s at the 2 cm default) with the local planner's clearance, not the new
  // plans' slack beyond it: at the slack's edge every re-detection blocked the plan (52 replans in iss_replan).
  checker_->SetPerceivedMargin(clearance_.LocalPerceivedMargin(tube_));
  if (planning_ || pending_ != ReplanTrigger::kNone) return;
  char buf[160];
  if (refused_since_ >= 0.0 && margin < refused_margin_ - 0.002) {
    std::snprintf(buf, sizeof(buf), "the tube shrank: clearance %.3f m (the route was refused at %.3f m)", margin,
                  refused_margin_);
    Request(ReplanTrigger::kTube, buf);
    return;
  }
  // The tube grew (a grasp, a drifting estimate): the plan must still keep the new clearance. Not again
  // for a clearance already refused (each rattle/tube after a refusal asked again: a replan every 50 ms).
  std::string hit;
  const bool refused = refused_since_ >= 0.0 && margin <= refused_margin_ + 0.005;
  if (policy_.has_plan() && !refused && margin > plan_margin_ + 0.005 &&
      !PlanFree(plan_, PlanTimeFrom(plan_, (state_stamp_ - plan_stamp_).toSec(), state_.head<3>()), *checker_, &hit)) {
    std::snprintf(buf, sizeof(buf), "clearance %.3f m -> %.3f m: ", plan_margin_, margin);
    Request(ReplanTrigger::kTube, buf + hit);
  }
}

namespace {

// Whether the robot at the goal touches nothing (it may still be inside the margin).
bool GoalClear(const GlobalProblem& problem, const Eigen::Vector3d& robot_semi_axes) {
  CollisionChecker probe(robot_semi_axes, 0.0);
  probe.SetObstacles(problem.obstacles);
  return probe.Clearance(problem.goal) > 0.0;
}

// The same obstacles as `before` (names, sizes, kinds, map obstacles where they were), perceived ones moved
// by at most `tolerance` each.
bool OnlyPerceivedMoved(const std::vector<rattle::Ellipsoid>& before, const std::vector<rattle::Ellipsoid>& now,
                        double tolerance) {
  if (before.size() != now.size()) return false;
  for (std::size_t i = 0; i < now.size(); ++i) {
    const rattle::Ellipsoid& a = before[i];
    const rattle::Ellipsoid& b = now[i];
    if (a.name != b.name || a.perceived != b.perceived || a.semi_axes != b.semi_axes) return false;
    if ((a.center - b.center).norm() > (a.perceived ? tolerance : 0.0)) return false;
  }
  return true;
}

}  // namespace

void GlobalPlannerRos::OnObstacles(const rattle_msgs::EllipsoidArray::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  obstacle_in_->Receive(msg->header.stamp.toSec(), msg);
}

void GlobalPlannerRos::ApplyObstacles(const rattle_msgs::EllipsoidArray& msg) {
  std::string reason;  // set only when the set is rejected (not when its revision is in force already)
  if (!obstacle_input_.Accept(msg, &obstacles_, &reason)) {
    if (!reason.empty()) ROS_WARN_STREAM_THROTTLE(5.0, "rattle_planner: obstacle set rejected: " << reason);
    return;
  }
  checker_->SetObstacles(obstacles_);
  if (!policy_.has_plan()) return;
  // Re-detections that only moved perceived obstacles, each by less than the local planner's clearance
  // from them (one that moved further is checked in full): the plan keeps half that clearance from them
  // (ClearanceModel::KeptPlanPerceivedMargin). At the whole, every report that wandered toward a route
  // passing one at its margin blocked the plan (27 replans in iss_replan; 4 with a 3 cm dead band).
  const bool drift =
      have_tube_ && OnlyPerceivedMoved(plan_obstacles_, obstacles_, clearance_.LocalPerceivedMargin(tube_));
  if (drift) checker_->SetPerceivedMargin(clearance_.KeptPlanPerceivedMargin(tube_));
  // An escape plan keeps its escape margins through re-detections (SetObstacles cleared them): a crew
  // member appearing beside the robot is re-detected every few tenths of a second, and checked with the
  // full margin the escape was blocked at once, the replans from ever deeper inside the margin failed, and
  // the mission ended in a FAULT and a straight braking into the crew member (fresh passage draw 326).
  KeepPlanEscape();
  std::string hit;
  const double from_t = PlanTimeFrom(plan_, (state_stamp_ - plan_stamp_).toSec(), state_.head<3>());
  const bool free = PlanFree(plan_, from_t, *checker_, &hit);
  if (drift) checker_->SetPerceivedMargin(clearance_.LocalPerceivedMargin(tube_));
  if (policy_.OnObstacles(true, free) == ReplanTrigger::kObstacles) Request(ReplanTrigger::kObstacles, hit);
}

void GlobalPlannerRos::KeepPlanEscape() {
  if (plan_escape_.start_margin.empty() || std::fabs(checker_->margin() - plan_margin_) > kSameEscapeMargin) {
    checker_->SetEscape(Escape());
    return;
  }
  const double tolerance = have_tube_ ? clearance_.LocalPerceivedMargin(tube_) : 0.0;
  checker_->SetEscape(CarryEscape(plan_escape_, plan_obstacles_, obstacles_, tolerance));
}

bool GlobalPlannerRos::OnReplan(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!have_state_) {
    res.success = false;
    res.message = "no state yet (waiting for gnc/ekf)";
    return true;
  }
  Request(ReplanTrigger::kRequest, "service");
  const std::uint64_t mine = request_seq_;
  const bool finished = done_.wait_for(lock, std::chrono::duration<double>(settings_.planner.time_limit + 2.0),
                                       [&] { return stop_ || completed_seq_ >= mine; });
  res.success = finished && last_ok_;
  res.message = finished ? last_result_ : "planner did not answer in time";
  return true;
}

void GlobalPlannerRos::Request(ReplanTrigger trigger, const std::string& detail) {
  switch (trigger) {
    case ReplanTrigger::kObstacles:
      ++triggers_obstacles_;
      break;
    case ReplanTrigger::kMass:
      ++triggers_mass_;
      break;
    case ReplanTrigger::kRequest:
      ++triggers_request_;
      break;
    case ReplanTrigger::kStall:
      ++triggers_stall_;
      break;
    case ReplanTrigger::kTube:
      ++triggers_tube_;
      break;
    default:
      break;
  }
  // Requests arriving while one is pending are served together, from the latest state.
  if (pending_ == ReplanTrigger::kNone || trigger == ReplanTrigger::kObstacles) {
    pending_ = trigger;
    pending_detail_ = detail;
  }
  ++request_seq_;
  wake_.notify_one();
}

void GlobalPlannerRos::Worker() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    // A retried escape waits for a state newer than the one it failed from.
    const auto has_work = [&] {
      return pending_ != ReplanTrigger::kNone && have_state_ && state_stamp_ > retry_after_;
    };
    if (!gate_.WaitForWork(
            &lock, &wake_, [&] { return stop_; }, has_work))
      return;
    const ReplanTrigger trigger = pending_;
    const std::string detail = pending_detail_;
    pending_ = ReplanTrigger::kNone;
    const std::uint64_t serving = request_seq_;
    GlobalProblem problem;
    problem.start = state_;
    // The speed limit binds the plan, not the estimate (noise or an excitation manoeuvre can put the
    // state at or above it); the local planner starts from the true state anyway.
    const double speed = problem.start.tail<3>().norm();
    const double cap = kStartSpeedFraction * settings_.planner.max_speed;
    if (speed > cap) problem.start.tail<3>() *= cap / speed;
    problem.goal = settings_.scenario.goal.position;
    problem.bounds = settings_.scenario.bounds;
    problem.margin = CurrentMargin();
    problem.perceived_margin = have_tube_ ? clearance_.PerceivedMargin(tube_) : -1.0;
    if (have_tube_) {
      problem.bounds = clearance_.GlobalBounds(problem.bounds, tube_, problem.start.head<3>(), problem.goal);
    }
    const TubeClearance tube = tube_;
    const bool have_tube = have_tube_;
    problem.obstacles = obstacles_;
    problem.mass = mass_;
    problem.seed = next_seed_++;
    const ros::Time stamp = state_stamp_;
    const std::uint32_t revision = obstacle_input_.revision();
    const bool initial = plan_id_ == 0;
    planning_ = true;
    lock.unlock();

    const std::string why = std::string(ReplanTriggerName(trigger)) + (detail.empty() ? "" : ": " + detail);
    PublishEvent(rattle_msgs::Event::GLOBAL_PLANNING_STARTED, why);
    // A plan that timed out is retried here, for every trigger, before any fault: meanwhile the robot
    // flies the current plan (or FSW's controller holds it before the first). A mass replan that failed
    // once kept the plan made for 10.5 kg for 10 s more after a 10 kg grasp (rattle faults' payload_10kg).
    const auto on_retry = [&](int attempt, const GlobalPlanResult& failed) {
      {
        std::lock_guard<std::mutex> guard(mutex_);
        ++attempts_;
        ++retries_;
        solve_ms_.Add(1e3 * failed.solve_time_s);
      }
      char buf[320];
      std::snprintf(buf, sizeof(buf), "attempt %d failed (%s: %s); retry %d of %d (%s)", attempt,
                    GlobalPlanStatusName(failed.status), failed.reason.c_str(), attempt, settings_.retry.retries,
                    why.c_str());
      PublishEvent(rattle_msgs::Event::GLOBAL_PLANNING_STARTED, buf);
      ROS_WARN_STREAM("rattle_planner: " << buf);
    };
    int made = 0;
    const GlobalPlanResult result =
        PlanWithRetries(*planner_, problem, settings_.retry, settings_.publish_tree, on_retry, &made);
    // No route with the clearance the tube needs: is there one with less (the tube is what closes it)?
    // Margins from the tube's down to none, largest first; the first that plans bounds the route's room.
    // First the clearance once the mass is known (the tube's floor): a route there means waiting for the
    // tube to shrink can open it (before, the ladder's coarse steps could fall between the floor and the
    // route's room, and a flyable passage was refused). Then down to none, for the message.
    PassageRoom room;
    room.not_flyable = problem.margin;
    // A start inside some obstacle's margin (one appeared beside the robot) is no evidence of a narrow passage:
    // the escape from it is what failed (a crew member appearing 0.1 m from a robot flying at it, fresh
    // corridor draw 327: refused at the full margin, planned 0.2 s later from the next state).
    // A goal inside the margin but clear of contact is the same question: the ladder says how much room it
    // leaves (fresh cluttered_node draw 369: the goal 0.099 m from an obstacle, the tube needing 0.110 m, was
    // a "goal in collision", not a refusal naming the room).
    // (Checked before any search, so whether the start escapes does not matter: fresh passage draw 384, a
    // crew member appearing 0.102 m from the goal, the robot near it.)
    const bool escape_failed = result.status == GlobalPlanStatus::kTimeout && !result.escaping.empty();
    const bool narrow =
        (result.status == GlobalPlanStatus::kTimeout && !escape_failed) ||
        (result.status == GlobalPlanStatus::kGoalInCollision && GoalClear(problem, settings_.planner.robot_semi_axes));
    if (!result.ok() && have_tube && narrow) {
      const double none = clearance_.local_margin + clearance_.slack;
      const double floor = std::min(clearance_.FloorMargin(tube), problem.margin);
      auto plans = [&](double margin, unsigned int salt) {
        GlobalProblem relaxed = problem;
        relaxed.margin = margin;
        relaxed.perceived_margin = problem.perceived_margin < 0.0 ? -1.0 : std::min(margin, problem.perceived_margin);
        relaxed.bounds = settings_.scenario.bounds;
        // Twice the first attempt's budget each: in deterministic mode the world waits for the planner,
        // and the retries and a ladder at 4x (~370k RRT iterations at ~0.5 ms) stalled it for a minute.
        relaxed.budget_scale = 2.0;
        relaxed.seed = problem.seed + 7777u * salt;
        return planner_->Plan(relaxed).ok();
      };
      room = FindPassageRoom(problem.margin, floor, none, plans);
    }

    lock.lock();
    planning_ = false;
    // The retry period while waiting for the tube runs from every answer, a refusal or not (from refusals only,
    // an answer failing otherwise left it expired: a replan on every gnc/ekf until the wait was over).
    answered_at_ = state_stamp_.toSec();
    ++attempts_;
    solve_ms_.Add(1e3 * result.solve_time_s);
    bool publish = false;
    std::string refusal;
    bool wait_for_tube = false;
    if (room.flyable >= 0.0) {
      refusal = DescribeNarrowPassage(room.flyable, room.not_flyable, problem.margin, clearance_, tube);
      const double t_now = stamp.toSec();
      if (refused_since_ < 0.0) refused_since_ = t_now;
      refused_margin_ = problem.margin;
      ++tube_refusals_;
      // It can still open: the clearance once the mass is known fits, and the wait is not over.
      wait_for_tube =
          WaitForTube(clearance_.FloorMargin(tube), room.flyable, t_now - refused_since_, settings_.tube_wait);
    } else if (result.ok()) {
      refused_since_ = -1.0;
      waiting_for_tube_ = false;  // (left set, every retry period asked for another plan: 70 in 9 s)
    }
    if (result.ok()) {
      std::string hit;
      if (obstacle_input_.revision() != revision) {
        // The obstacles changed while planning: checked with its own escape margins (carried to the new set),
        // a new plan already blocked is planned again. (With the old plan's margins an escape, which starts
        // inside a margin, was always blocked.)
        const Escape kept = checker_->escape();
        const double tolerance = have_tube_ ? clearance_.LocalPerceivedMargin(tube_) : 0.0;
        checker_->SetEscape(std::fabs(checker_->margin() - problem.margin) <= kSameEscapeMargin
                                ? CarryEscape(result.escape, problem.obstacles, obstacles_, tolerance)
                                : Escape());
        const bool blocked = !PlanFree(result.plan, 0.0, *checker_, &hit);
        checker_->SetEscape(kept);
        if (blocked) {
          Request(ReplanTrigger::kObstacles, hit);
          continue;
        }
      }
      plan_ = result.plan;
      plan_escape_ = result.escape;
      plan_margin_ = problem.margin;
      plan_obstacles_ = problem.obstacles;
      // An escape plan is checked from now on with the margins it was made with (SetObstacles clears them).
      KeepPlanEscape();
      plan_stamp_ = stamp;
      ++plan_id_;
      if (!initial) ++replans_;
      policy_.OnPlanned(problem.mass, stamp.toSec());
      publish = true;
    } else {
      ++failures_;
      policy_.OnFailed(stamp.toSec());
    }
    last_ok_ = result.ok();
    last_result_ = Describe(result, plan_id_, trigger, detail, made);
    if (!refusal.empty()) {
      char wait[96];
      std::snprintf(wait, sizeof(wait), "; waiting up to %.0f s for the tube to shrink",
                    settings_.tube_wait - (stamp.toSec() - refused_since_));
      last_result_ = refusal + (wait_for_tube ? std::string(wait) : " (" + why + ")");
      waiting_for_tube_ = wait_for_tube;
    }
    const std::uint32_t id = plan_id_;
    // A failed replan for a new mass or on request leaves the current plan valid when it is still
    // clear of every obstacle: keep it (the policy retries after its interval) rather than fault.
    // (On a loaded machine the 1 s wall-clock limit is sometimes not enough.)
    std::string blocked;
    GlobalResultFacts facts;
    facts.planned = publish;
    facts.current_plan_clear = !publish && !initial && trigger != ReplanTrigger::kObstacles &&
                               !plan_.waypoints.empty() && PlanFree(plan_, 0.0, *checker_, &blocked);
    facts.wait_for_tube = wait_for_tube;
    facts.escape_failed = escape_failed;
    const GlobalOutcome outcome = outcomes_.Decide(facts);
    if (outcome == GlobalOutcome::kRetryEscape) {
      char buf[96];
      std::snprintf(buf, sizeof(buf), "; escape %d of %d failed, planning again from the state %.1f s later",
                    outcomes_.escape_failures(), GlobalOutcomePolicy::kEscapeRetries,
                    GlobalOutcomePolicy::kEscapeRetryWait);
      last_result_ += buf;
      lock.unlock();
      PublishEvent(rattle_msgs::Event::GLOBAL_PLANNING_STARTED, last_result_);
      ROS_WARN_STREAM("rattle_planner: " << last_result_);
      lock.lock();
      completed_seq_ = serving;
      done_.notify_all();
      retry_after_ = stamp + ros::Duration(GlobalOutcomePolicy::kEscapeRetryWait);
      Request(trigger, detail);
      continue;
    }
    if (outcome == GlobalOutcome::kWaitForTube) {
      // Hold (the controller holds the robot without a plan) until the tube shrinks, or the wait ends.
      lock.unlock();
      PublishEvent(rattle_msgs::Event::GLOBAL_PLAN_WAITING, last_result_);
      ROS_WARN_STREAM_THROTTLE(5.0, "rattle_planner: " << last_result_);
      lock.lock();
      completed_seq_ = serving;
      done_.notify_all();
      continue;
    }
    lock.unlock();

    if (outcome == GlobalOutcome::kPublish) {
      rattle_msgs::Plan msg;
      GlobalPlanToMsg(result.plan, stamp, id, result.solve_time_s, &msg);
      pub_plan_.publish(msg);
      visualization_msgs::MarkerArray markers;
      GlobalPlanMarkers(result.plan, result.tree_edges, static_cast<std::size_t>(settings_.max_tree_markers), stamp,
                        &markers);
      pub_markers_.publish(markers);
      PublishEvent(rattle_msgs::Event::GLOBAL_PLAN_READY, last_result_);
      ROS_INFO_STREAM("rattle_planner: " << last_result_);
      if (heartbeat_) heartbeat_->Clear(rattle::faults::kGlobalPlannerFailed);
    } else if (outcome == GlobalOutcome::kKeep) {
      PublishEvent(rattle_msgs::Event::GLOBAL_PLAN_KEPT, "keeping plan " + std::to_string(id) + ": " + last_result_);
      ROS_WARN_STREAM("rattle_planner: keeping plan " << id << ": " << last_result_);
    } else {
      PublishEvent(rattle_msgs::Event::GLOBAL_PLANNING_FAILED, last_result_);
      ROS_ERROR_STREAM("rattle_planner: " << last_result_);
      if (heartbeat_) heartbeat_->Raise(rattle::faults::kGlobalPlannerFailed, last_result_);
    }

    lock.lock();
    completed_seq_ = serving;
    done_.notify_all();
  }
}

void GlobalPlannerRos::PublishEvent(std::uint8_t event, const std::string& reason) {
  pub_events_.publish(
      rattle::MakeEvent(ros::Time::now(), kNodeName, event, reason, static_cast<std::uint32_t>(replans_.load())));
}

void GlobalPlannerRos::PublishDiagnostics() {
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  if (!config_error_.empty()) {
    array.status.push_back(rattle::ConfigErrorStatus("rattle_planner/global", config_error_));
    pub_diag_.publish(array);
    return;
  }
  diagnostic_msgs::DiagnosticStatus status;
  status.name = "rattle_planner/global";
  status.hardware_id = "rattle";
  std::lock_guard<std::mutex> lock(mutex_);
  status.level =
      attempts_ == 0 || last_ok_ ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::ERROR;
  status.message = attempts_ == 0 ? (have_state_ ? "planning" : "waiting for gnc/ekf") : last_result_;
  using rattle::KeyValue;
  status.values = {KeyValue("plans", plan_id_),
                   KeyValue("attempts", static_cast<double>(attempts_)),
                   KeyValue("failures", static_cast<double>(failures_.load())),
                   KeyValue("retries", static_cast<double>(retries_)),
                   KeyValue("replans", static_cast<double>(replans_.load())),
                   KeyValue("triggers_obstacles", static_cast<double>(triggers_obstacles_)),
                   KeyValue("triggers_mass", static_cast<double>(triggers_mass_)),
                   KeyValue("triggers_request", static_cast<double>(triggers_request_)),
                   KeyValue("triggers_stall", static_cast<double>(triggers_stall_)),
                   KeyValue("triggers_tube", static_cast<double>(triggers_tube_)),
                   KeyValue("tube_refusals", static_cast<double>(tube_refusals_)),
                   KeyValue("clearance_margin_m", CurrentMargin()),
                   KeyValue("mass_used_kg", policy_.plan_mass()),
                   KeyValue("obstacles", static_cast<double>(obstacles_.size())),
                   KeyValue("rejected_states", static_cast<double>(rejected_states_)),
                   KeyValue("rejected_masses", static_cast<double>(rejected_masses_)),
                   KeyValue("rejected_obstacle_sets", static_cast<double>(obstacle_input_.rejected()))};
  rattle::AppendTiming("solve_ms", solve_ms_, &status.values);
  array.status.push_back(status);
  pub_diag_.publish(array);
}

}  // namespace rattle_planner
