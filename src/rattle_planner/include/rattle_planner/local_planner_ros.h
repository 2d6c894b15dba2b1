#pragma once
// ROS layer of the information-aware local planner: keeps the latest state (gnc/ekf), parameter
// estimate (rattle/param_est), global plan (rattle/global_plan) and obstacle set (rattle/obstacles);
// every replan period T_l (sim time), and at once when a new global plan arrives, it sets Gamma by
// COVARWEIGHT from the current sigma (zero when not information-aware), solves on a worker thread
// from the latest state, warm-started from the previous plan, and publishes rattle/local_plan,
// rattle/info_weights, rattle/events (a plan missed, a fallback flown, planning failed) and diagnostics.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_msgs/EkfState.h>
#include <rattle_msgs/EllipsoidArray.h>
#include <rattle_msgs/Event.h>
#include <rattle_msgs/InfoWeights.h>
#include <rattle_msgs/ParamEstimate.h>
#include <rattle_msgs/Plan.h>
#include <rattle_msgs/Tube.h>
#include <ros/ros.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rattle_core/component_inputs.h"
#include "rattle_planner/covar_weight.h"
#include "rattle_planner/global_plan.h"
#include "rattle_planner/local_planner.h"
#include "rattle_planner/local_policy.h"
#include "rattle_planner/node_settings.h"
#include "rattle_planner/planner_conversions.h"
#include "rattle_planner/replan_policy.h"
#include "rattle_ros/deterministic_mode.h"
#include "rattle_ros/heartbeat.h"
#include "rattle_ros/ros_diagnostics.h"
#include "rattle_ros/shared_publisher.h"

namespace rattle_planner {

class LocalPlannerRos {
 public:
  void AttachHeartbeat(rattle::Heartbeat* heartbeat) { heartbeat_ = heartbeat; }
  LocalPlannerRos() = default;
  ~LocalPlannerRos();

  // False with the problem named (also repeated on `diagnostics`) when the configuration is bad.
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void OnEkf(const ff_msgs::EkfState::ConstPtr& msg);
  void OnParamEst(const rattle_msgs::ParamEstimate::ConstPtr& msg);
  void OnGlobalPlan(const rattle_msgs::Plan::ConstPtr& msg);
  void OnObstacles(const rattle_msgs::EllipsoidArray::ConstPtr& msg);
  void OnTube(const rattle_msgs::Tube::ConstPtr& msg);
  void OnTimer(const ros::TimerEvent&);
  void Worker();
  void PublishEvent(std::uint8_t event, const std::string& reason);
  void PublishDiagnostics();

  LocalPlannerNodeSettings settings_;
  std::unique_ptr<LocalPlanner> planner_;

  std::mutex mutex_;  // guards everything below between callbacks and the worker
  std::condition_variable wake_;
  bool stop_ = false;
  bool requested_ = false;
  std::string request_reason_;
  bool have_state_ = false;
  rattle::State state_ = rattle::State::Zero();
  ros::Time state_stamp_;
  rattle::Theta theta_ = rattle::Theta::Zero();
  rattle::Theta sigma_ = rattle::Theta::Zero();
  bool have_global_ = false;
  GlobalPlan global_;
  ros::Time global_stamp_;
  bool plan_now_ = false;     // the next plan starts from the current state (an obstacle appeared)
  ReplanPolicy mass_replan_;  // the mass the plan in force was made with, and when to plan again for a new one
  // A replan now when the estimate at time t moved from the plan's mass, or with a model change.
  void RequestForEstimate(double mass, bool model_change, double t);
  double global_progress_ = 0.0;  // plan time on global_ the last local plan started from [s]
  std::uint32_t global_id_ = 0;
  std::vector<rattle::Ellipsoid> obstacles_;
  std::vector<rattle::Ellipsoid> plan_obstacles_;  // what the last plan was solved with
  ObstacleInput obstacle_input_;                   // rattle/obstacles: validated, once per revision
  // The controller's tube (rattle/tube); the planner is rebuilt when it changes (TightenByTube).
  TubeTightening tube_, applied_tube_;
  std::uint64_t tube_updates_ = 0, rejected_tubes_ = 0;
  std::vector<rattle::Input> previous_inputs_;  // last published plan's inputs, for warm start / fallback
  std::vector<rattle::State> previous_states_;  // ... and its states (where the next plan starts)
  ros::Time previous_stamp_;                    // its start time t0
  std::uint32_t plan_id_ = 0;
  std::uint64_t solved_ = 0, fallbacks_ = 0, time_limit_fallbacks_ = 0, invalid_ = 0, starts_inside_margin_ = 0;
  std::uint64_t rejected_states_ = 0, rejected_estimates_ = 0, rejected_plans_ = 0;
  std::string last_result_;
  rattle::TimingRing<256> solve_ms_;
  std::string config_error_;

  std::string FailureStreakReason() const;  // under mutex_
  std::thread worker_;
  rattle::Heartbeat* heartbeat_ = nullptr;
  LocalResultPolicy results_{LocalPlannerNodeSettings()};  // retries, streaks (set from settings_ in Initialize)
  rattle::SharedPublisher<rattle_msgs::Plan> pub_plan_;
  rattle::SharedPublisher<rattle_msgs::InfoWeights> pub_weights_;
  rattle::SharedPublisher<rattle_msgs::Event> pub_events_;
  ros::Publisher pub_diag_;
  ros::Subscriber sub_ekf_, sub_param_, sub_global_, sub_obstacles_, sub_tube_;
  ros::Timer timer_;
  ros::WallTimer diag_timer_;
  // Deterministic mode: plans on the gnc/ekf due (a replan period's, or the first after a new global plan),
  // answers it once the plan (and its retries) is out, and takes the estimate, the obstacles and the tube
  // after their stamps (ComponentInputs); the solver stops on its iteration limit only.
  rattle::DeterministicMode deterministic_;
  bool busy_ = false;
  rattle::WorkerGate gate_{&deterministic_};  // deterministic mode: the worker answers the update, the plan out
  double next_period_ = 0.0;                  // [s sim time] the next replan period's plan is due
  struct Estimate {
    rattle::Theta theta, sigma;
    bool model_change = false;
  };
  double model_change_t_ = -1.0;    // stamp of the estimator's last reported model change [s]; < 0: none
  rattle::ComponentInputs inputs_;  // on arrival, or at their stamps in deterministic mode (Initialize)
  rattle::ComponentInputs::Channel<Estimate>* estimate_in_ = nullptr;
  rattle::ComponentInputs::Channel<rattle_msgs::EllipsoidArray::ConstPtr>* obstacle_in_ = nullptr;
  rattle::ComponentInputs::Channel<TubeTightening>* tube_in_ = nullptr;
  void ApplyObstacles(const rattle_msgs::EllipsoidArray& msg);  // under mutex_
  void ApplyEstimate(const Estimate& e, double t);              // under mutex_; t: when it takes effect
};

}  // namespace rattle_planner
