#pragma once
// ROS layer of astrobee_sim_lite: owns the parameters, publishers and subscriber, and runs the
// simulator on its own thread, paced to `real_time_factor` against the wall clock.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_hw_msgs/PmcCommand.h>
#include <ff_hw_msgs/PmcState.h>
#include <ff_hw_msgs/PmcTelemetry.h>
#include <ff_msgs/EkfState.h>
#include <ff_msgs/FamCommand.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <rattle_msgs/EllipsoidArray.h>
#include <rattle_msgs/SimAck.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "astrobee_sim_lite/simulator.h"
#include "rattle_ros/shared_publisher.h"

namespace astrobee_sim_lite {

// Settings read from the private namespace; the scenario supplies everything else.
struct SimRosSettings {
  std::string scenario_path;      // ~scenario: scenario YAML file (required)
  double real_time_factor = 0.0;  // ~real_time_factor: > 0 overrides the scenario's
  int seed = -1;                  // ~seed: >= 0 overrides the scenario's
  double stop_time = 0.0;         // ~stop_time: > 0 stops the sim (and, with shutdown_at_stop, ROS) then [s]
  bool shutdown_at_stop = true;   // ~shutdown_at_stop
  bool shutdown_on_error =
      true;                // ~shutdown_on_error: a bad configuration shuts the manager down (read by the nodelet)
  bool publish_tf = true;  // ~publish_tf: world -> body (truth) and world -> body_est
  double diagnostics_period = 1.0;  // ~diagnostics_period: sim seconds between diagnostics
  double start_delay = 0.0;         // ~start_delay: wall seconds to wait before stepping (lets recorders connect)
  bool lockstep = false;            // ~lockstep: after each gnc/ekf stamped t, wait for a command stamped >= t
  double lockstep_timeout = 0.1;    // ~lockstep_timeout: ... but at most this long [s wall]
  // ~lockstep_window: ... and only while someone commands: a command answered a navigation update in
  // the last this many seconds of sim time (nobody commands while the impellers are off, or while the
  // FSW bridge hands control from one controller to the other) [s]
  double lockstep_window = 0.25;
  int wait_for_subscribers = 0;        // ~wait_for_subscribers: before stepping, wait (up to 60 s wall) until
                                       //   gnc/ekf has this many subscribers (a process's nodelets count once)
  int wait_for_truth_subscribers = 0;  // ~wait_for_truth_subscribers: ... and sim/applied_wrench this many
  // ~deterministic: do not step past a gnc/ekf until every component in ~deterministic_components has
  // answered it on sim/ack/<component> (rattle_msgs/SimAck), and then, when one of them commanded, until the FAM's
  // nozzle command for it has arrived. The run then does not depend on the machine's speed or load.
  bool deterministic = false;
  std::vector<std::string> deterministic_components;
  // ~deterministic_chain: what follows the nozzles, in order (the bridge's inverse FAM, then the estimator's
  // wrench input): after the nozzles for an update, wait until each link has answered every message the
  // link before it published for them (the first link: every nozzle command), so that what the chain
  // computes from them is out before the next update.
  std::vector<std::string> deterministic_chain;
  // ~deterministic_ready_only: components that say "ready" before the simulator starts but answer no update
  // (the recorder in the simulator's manager: the first messages are recorded).
  std::vector<std::string> deterministic_ready_only;
  double deterministic_timeout =
      60.0;              // ~deterministic_timeout: wall seconds an answer may take (then step on, counted)
  bool unpaced = false;  // ~unpaced: as fast as the components answer (real_time_factor ignored)
};

class SimRos {
 public:
  SimRos() = default;
  ~SimRos();

  // Loads the settings and the scenario and advertises everything. Returns false with a message
  // naming the problem when the configuration is bad (also published on `diagnostics`).
  bool Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error);

  // Starts the simulation thread.
  void Start();

  // Stops and joins the simulation thread.
  void Stop();

 private:
  void Loop();
  // Publishes the tick's outputs; returns the gnc/ekf stamp, or -1 when none was published.
  double PublishTick();
  void PublishObstacles();
  void PublishDiagnostics(bool final_report);
  void PublishConfigError(const std::string& error);
  void CommandCallback(const ff_msgs::FamCommand::ConstPtr& msg);
  void PmcCommandCallback(const ff_hw_msgs::PmcCommand::ConstPtr& msg);
  void CommandReceived(double stamp);
  void AckCallback(const rattle_msgs::SimAck::ConstPtr& msg);
  // Deterministic mode: waits for every answer to the gnc/ekf stamped nav_stamp (and for the nozzles when
  // a controller commanded); false when deterministic_timeout ran out.
  bool AwaitAnswers(double nav_stamp, std::unique_lock<std::mutex>* lock);
  bool AllReady();
  void PublishPmc(double t);

  SimRosSettings settings_;
  std::unique_ptr<Simulator> sim_;
  std::mutex sim_mutex_;  // guards sim_ between the loop and the command callback
  std::condition_variable command_arrived_;
  // Messages at the latest stamp seen (an older stamp is ignored): how many, and how many messages they
  // say they published on for the next link of the deterministic chain.
  struct StampCount {
    double stamp = -1e300;
    int count = 0;
    int forwarded = 0;
    void Add(double at, int published) {
      if (std::abs(at - stamp) < 1e-9) {
        ++count;
        forwarded += published;
      } else if (at > stamp) {
        stamp = at;
        count = 1;
        forwarded = published;
      }
    }
  };
  StampCount commands_;  // guarded by sim_mutex_: nozzle (or body wrench) commands
  std::uint64_t lockstep_timeouts_ = 0;
  struct Answer {
    double stamp = -2.0;      // latest gnc/ekf stamp answered (-0.5: ready, nothing answered; -2: not ready)
    int published = 0;        // gnc/ctl/command messages it published for that update
    bool ready_only = false;  // ~deterministic_ready_only: its readiness is waited for, no answer
  };
  std::map<std::string, Answer> answers_;  // guarded by sim_mutex_; keys: deterministic_components
  struct LinkAnswer {
    std::string name;
    StampCount answered;  // its answers at the latest message stamp it answered
  };
  std::vector<LinkAnswer> chain_;                     // guarded by sim_mutex_; deterministic_chain, in order
  std::map<std::string, std::uint32_t> late_inputs_;  // guarded by sim_mutex_: per component, from its answers
  std::uint64_t LateInputs();
  std::uint64_t deterministic_timeouts_ = 0, unknown_answers_ = 0;
  double answer_wait_s_ = 0.0;  // wall time spent waiting for answers (deterministic mode)
  std::thread thread_;
  std::atomic<bool> running_{false};
  int steps_per_publish_ = 4;
  double real_time_factor_ = 1.0;
  double achieved_rtf_ = 0.0;
  double final_drain_ = 1.0;  // [s wall] rattle::FinalDrain (set in Initialize)
  std::uint64_t pacing_overruns_ = 0;
  std::uint64_t nan_outputs_suppressed_ = 0;
  std::atomic<std::uint64_t> malformed_pmc_commands_{0};  // counted by the subscriber, read by the loop

  // Every navigation update's messages through shared pointers (rattle_ros/shared_publisher.h).
  rattle::SharedPublisher<ff_msgs::EkfState> pub_ekf_;
  rattle::SharedPublisher<geometry_msgs::PoseStamped> pub_pose_;
  rattle::SharedPublisher<geometry_msgs::TwistStamped> pub_twist_;
  rattle::SharedPublisher<sensor_msgs::Imu> pub_imu_;
  rattle::SharedPublisher<geometry_msgs::WrenchStamped> pub_wrench_;
  rattle::SharedPublisher<rosgraph_msgs::Clock> pub_clock_;
  rattle::SharedPublisher<ff_hw_msgs::PmcTelemetry> pub_pmc_telemetry_;  // actuator: fam
  rattle::SharedPublisher<rattle_msgs::EllipsoidArray> pub_obstacles_, pub_truth_obstacles_;
  rattle::SharedPublisher<ff_hw_msgs::PmcState> pub_pmc_state_;
  ros::Publisher pub_diag_;
  ros::Subscriber sub_command_;
  std::vector<ros::Subscriber> sub_acks_;  // deterministic mode: sim/ack/<component>, one per component and link
  ros::WallTimer error_timer_;             // repeats a configuration error on diagnostics
  std::string config_error_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;

  // Preallocated outgoing messages, reused every tick.
  ff_msgs::EkfState ekf_msg_;
  geometry_msgs::PoseStamped pose_msg_;
  geometry_msgs::TwistStamped twist_msg_;
  sensor_msgs::Imu imu_msg_;
  geometry_msgs::WrenchStamped wrench_msg_;
  rosgraph_msgs::Clock clock_msg_;
  ff_hw_msgs::PmcState pmc_state_msg_;
  ff_hw_msgs::PmcTelemetry pmc_telemetry_msg_;
  bool gazebo_rpm_telemetry_ = false;  // fsw.pmc_telemetry: gazebo_rpm
  std::vector<geometry_msgs::TransformStamped> tf_msgs_;
};

}  // namespace astrobee_sim_lite
