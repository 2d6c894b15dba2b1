#pragma once
// ROS layer of the global planner: keeps the latest state (gnc/ekf), mass estimate (mob/inertia)
// and obstacle set (rattle/obstacles), and plans on a worker thread so no callback ever blocks:
// the first plan once a state arrives, then replans from the current state when an obstacle change
// blocks the rest of the plan, when the mass estimate moves past the threshold, or on the
// rattle/replan service. Publishes rattle/global_plan (latched), markers, rattle/events (planning started, plan ready,
// kept, waiting, failed), diagnostics.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_msgs/EkfState.h>
#include <geometry_msgs/InertiaStamped.h>
#include <rattle_msgs/EllipsoidArray.h>
#include <rattle_msgs/Event.h>
#include <rattle_msgs/Handover.h>
#include <rattle_msgs/Plan.h>
#include <rattle_msgs/Tube.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rattle_core/component_inputs.h"
#include "rattle_planner/clearance_model.h"
#include "rattle_planner/global_outcome.h"
#include "rattle_planner/global_planner.h"
#include "rattle_planner/node_settings.h"
#include "rattle_planner/planner_conversions.h"
#include "rattle_planner/replan_policy.h"
#include "rattle_ros/deterministic_mode.h"
#include "rattle_ros/heartbeat.h"
#include "rattle_ros/ros_diagnostics.h"
#include "rattle_ros/shared_publisher.h"

namespace rattle_planner {

class GlobalPlannerRos {
 public:
  void AttachHeartbeat(rattle::Heartbeat* heartbeat) { heartbeat_ = heartbeat; }
  GlobalPlannerRos() = default;
  ~GlobalPlannerRos();

  // Loads the settings and advertises everything; false with the problem named (also repeated on
  // `diagnostics`) when the configuration is bad.
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

 private:
  void OnEkf(const ff_msgs::EkfState::ConstPtr& msg);
  void OnInertia(const geometry_msgs::InertiaStamped::ConstPtr& msg);
  void OnObstacles(const rattle_msgs::EllipsoidArray::ConstPtr& msg);
  void OnHandover(const rattle_msgs::Handover::ConstPtr& msg);
  void MaybeRequestInitial();  // under mutex_: the first plan once there is a state and RATTLE is in control
  bool OnReplan(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void Request(ReplanTrigger trigger, const std::string& detail);  // caller holds mutex_
  void Worker();
  void PublishEvent(std::uint8_t event, const std::string& reason);
  void PublishDiagnostics();

  GlobalPlannerNodeSettings settings_;
  std::unique_ptr<GlobalPlanner> planner_;
  std::unique_ptr<CollisionChecker> checker_;  // the current obstacle set, for checking the plan's remainder

  std::mutex mutex_;  // guards everything below, between callbacks and the worker
  std::condition_variable wake_;
  std::condition_variable done_;
  bool stop_ = false;
  bool have_state_ = false;
  bool in_control_ = false;  // rattle/fsw/handover (true without ~wait_for_handover)
  bool initial_requested_ = false;
  Vector6d state_ = Vector6d::Zero();
  ros::Time state_stamp_;
  double mass_ = 0.0;
  std::vector<rattle::Ellipsoid> obstacles_;
  ObstacleInput obstacle_input_;  // rattle/obstacles: validated, once per revision
  ReplanPolicy policy_;
  ReplanTrigger pending_ = ReplanTrigger::kNone;
  bool planning_ = false;  // a plan is being computed (a mass change then waits for its result)
  std::string pending_detail_;
  GlobalPlan plan_;
  ros::Time plan_stamp_;
  std::uint32_t plan_id_ = 0;
  std::uint64_t attempts_ = 0;
  std::atomic<std::uint64_t> failures_{0}, replans_{0};  // also read by PublishEvent without the lock
  std::uint64_t retries_ = 0;                            // attempts beyond the first, over all plans (under the lock)
  std::uint64_t request_seq_ = 0;                        // requests made
  std::uint64_t completed_seq_ = 0;                      // requests answered by a finished attempt
  std::uint64_t rejected_states_ = 0, rejected_masses_ = 0;
  std::uint64_t triggers_obstacles_ = 0, triggers_mass_ = 0, triggers_request_ = 0, triggers_stall_ = 0;
  std::string last_result_;
  bool last_ok_ = false;
  unsigned int next_seed_ = 1;
  rattle::TimingRing<256> solve_ms_;
  std::string config_error_;

  std::thread worker_;
  rattle::Heartbeat* heartbeat_ = nullptr;  // the nodelet host's (FSW fault reporting)
  rattle::SharedPublisher<rattle_msgs::Plan> pub_plan_;
  rattle::SharedPublisher<visualization_msgs::MarkerArray> pub_markers_;
  rattle::SharedPublisher<rattle_msgs::Event> pub_events_;
  ros::Publisher pub_diag_;
  ros::Subscriber sub_ekf_, sub_inertia_, sub_obstacles_, sub_handover_, sub_tube_;
  // Deterministic mode: plans while answering the gnc/ekf that triggered it (answered once the plan and
  // its retries are out); the mass estimate, the obstacles and the hand-over take effect
  // after their stamps (ComponentInputs); the planner stops on its iteration budget only.
  rattle::DeterministicMode deterministic_;
  rattle::WorkerGate gate_{&deterministic_};  // deterministic mode: the worker answers the update, the plan out
  rattle::ComponentInputs inputs_;            // on arrival, or at their stamps in deterministic mode (Initialize)
  rattle::ComponentInputs::Channel<bool>* handover_in_ = nullptr;
  rattle::ComponentInputs::Channel<double>* mass_in_ = nullptr;
  rattle::ComponentInputs::Channel<rattle_msgs::EllipsoidArray::ConstPtr>* obstacle_in_ = nullptr;
  rattle::ComponentInputs::Channel<TubeClearance>* tube_in_ = nullptr;
  // The clearance model (clearance_model.h): the tube's last clearance, and the margin the current plan
  // was made with. With no tube heard (no controller), the settings' collision_margin.
  ClearanceModel clearance_;
  TubeClearance tube_;
  bool have_tube_ = false;
  double plan_margin_ = 0.0;
  std::vector<rattle::Ellipsoid> plan_obstacles_;  // the obstacle set the plan in force was made with
  GlobalOutcomePolicy outcomes_;                   // publish, keep, retry the escape, wait for the tube, or fault
  // Within the dead band the tube's growth is judged with (ApplyTube), a plan's margin is the checker's: its
  // escape margins apply [m].
  static constexpr double kSameEscapeMargin = 0.005;
  ros::Time retry_after_;  // the state an escape failed from (the retry plans from a newer one)
  Escape plan_escape_;     // the escape margins it was made with (none: empty start_margin)
  // A route refused for the tube (it exists with less clearance): since when (sim time, < 0: none), and
  // the tube margin it was refused at (a retry waits for it to shrink).
  double refused_since_ = -1.0;
  double refused_margin_ = 0.0;
  double answered_at_ = -1.0;  // sim time of the last plan's answer (the tube wait's retry period)
  bool waiting_for_tube_ = false;
  std::uint64_t tube_refusals_ = 0, triggers_tube_ = 0;
  double CurrentMargin() const;               // under mutex_
  void ApplyTube(const TubeClearance& tube);  // under mutex_
  void OnTube(const rattle_msgs::Tube::ConstPtr& msg);
  void ApplyMass(double m);  // under mutex_
  void KeepPlanEscape();     // the plan's escape margins on the checker (see CarryEscape)
  void ApplyObstacles(const rattle_msgs::EllipsoidArray& msg);  // under mutex_
  void ApplyHandover(bool rattle_in_control);                   // under mutex_
  ros::ServiceServer srv_replan_;
  ros::WallTimer diag_timer_;
};

}  // namespace rattle_planner
