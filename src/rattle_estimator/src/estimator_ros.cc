#include "rattle_estimator/estimator_ros.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "rattle_core/fault_table.h"
#include "rattle_core/topics.h"
#include "rattle_estimator/conversions.h"
#include "rattle_estimator/settings.h"
#include "rattle_fsw_bridge/inverse_fam.h"
#include "rattle_ros/ros_diagnostics.h"
#include "rattle_ros/ros_params.h"

namespace rattle_estimator {

namespace topics = rattle::topics;
using rattle::KeyValue;

namespace {
const char* const kWrenchLink = "estimator_wrench";  // its name in the simulator's ~deterministic_chain
}  // namespace

bool EstimatorRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  pub_diag_ = nh.advertise<diagnostic_msgs::DiagnosticArray>(topics::kDiagnostics, 10);
  diag_timer_ =
      nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { PublishDiagnostics(); });
  EstimatorNodeSettings settings;
  try {
    settings = LoadEstimatorNodeSettings(rattle::PrivateParams(pnh), rattle::ParamPrefix(pnh));
    est_ = std::make_unique<ParamEstimator>(settings.estimator);
    est_->SetOnProcessed([this] { PublishIfDue(); });
  } catch (const std::exception& e) {
    *error = e.what();
    config_error_ = *error;
    PublishDiagnostics();
    return false;
  }
  wrench_about_com_ = settings.wrench_reference == "com";
  starve_timeout_ = settings.starve_timeout;
  const double rate = settings.publish_rate;
  publish_period_ = 1.0 / rate;
  const double period = settings.period;
  process_ms_.set_period_ms(1e3 * period);
  deterministic_.Start(nh, "estimator", false,
                       kWrenchLink);  // before the subscriptions (their callbacks may run at once)
  // Every estimate is a record (the summary, the bag, a replay compare them one by one): a queue deep enough that
  // a slow subscriber (a replay played at 20x, a busy machine) loses none. A queue of 10 lost 114 of 3365 in CI.
  pub_estimate_ = nh.advertise<rattle_msgs::ParamEstimate>(topics::kParamEst, 1000);
  pub_inertia_ = nh.advertise<geometry_msgs::InertiaStamped>(topics::kMobInertiaEst, 10, true);
  pub_com_ = nh.advertise<rattle_msgs::ComEstimate>(topics::kComEst, 1000);
  pub_calibration_ = nh.advertise<rattle_msgs::ThrustCalibration>(topics::kCalibration, 1000);
  sub_ekf_ = nh.subscribe(topics::kGncEkf, 4000, &EstimatorRos::OnEkf, this, ros::TransportHints().tcpNoDelay());
  sub_wrench_ =
      nh.subscribe(topics::kAppliedWrench, 4000, &EstimatorRos::OnWrench, this, ros::TransportHints().tcpNoDelay());
  sub_inertia_ = nh.subscribe(topics::kMobInertia, 5, &EstimatorRos::OnInertia, this);
  deterministic_.Ready();
  const auto& s = est_->settings();
  ROS_INFO_STREAM("rattle_estimator: prior theta [" << s.prior_theta.transpose() << "], sigma ["
                                                    << s.prior_sigma.transpose() << "], publishing at " << rate
                                                    << " Hz");
  return true;
}

void EstimatorRos::OnEkf(const ff_msgs::EkfState::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg->status != ff_msgs::EkfState::STATUS_INVALID && msg->confidence != ff_msgs::EkfState::CONFIDENCE_LOST) {
      ++ekf_received_;
      last_ekf_t_ = ros::Time::now().toSec();
      est_->AddMeasurement(MeasurementFromMsg(*msg));
      ProcessAndPublish();
    }
  }
  deterministic_.Ack(msg->header.stamp);
}

void EstimatorRos::OnInertia(const geometry_msgs::InertiaStamped::ConstPtr& msg) {
  // FSW's centre of mass (the choreographer's mob/inertia: the robot's configuration, or what the
  // operator set after a grasp), and the first one's mass for the thrust-scale calibration (the robot FSW is
  // configured with: thrust_calibration.h). Mass and inertia are otherwise what RATTLE learns.
  const Eigen::Vector3d com(msg->inertia.com.x, msg->inertia.com.y, msg->inertia.com.z);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!est_->SetKnownMass(msg->inertia.m)) {
    ROS_WARN_STREAM_THROTTLE(
        5.0, "rattle_estimator: mob/inertia mass rejected (not finite and positive): " << msg->inertia.m);
  }
  const Eigen::Vector3d before = est_->com_offset();
  if (!est_->SetComOffset(com)) {
    ROS_WARN_STREAM_THROTTLE(5.0, "rattle_estimator: mob/inertia centre of mass rejected (non-finite or farther than "
                                      << ParamEstimator::kMaxComOffset << " m): " << com.transpose());
    return;
  }
  com_source_ = "mob/inertia";
  if (com != before) {
    ROS_INFO_STREAM("rattle_estimator: centre of mass from mob/inertia: [" << com.transpose() << "] m (was ["
                                                                           << before.transpose() << "])");
  }
}

void EstimatorRos::OnWrench(const geometry_msgs::WrenchStamped::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++wrench_received_;
    last_wrench_t_ = ros::Time::now().toSec();
    WrenchSample w = WrenchFromMsg(*msg);
    if (wrench_about_com_) {
      w.wrench = rattle_fsw_bridge::WrenchAboutOrigin(w.wrench, est_->com_offset());
    }
    est_->AddWrench(w);
    ProcessAndPublish();
  }
  // Deterministic mode: the estimate the wrench completed is out before the simulator steps on (the last
  // link of its ~deterministic_chain: nozzles, inverse FAM, here).
  deterministic_.AnswerLink(msg->header.stamp);
}

void EstimatorRos::ProcessAndPublish() {
  const auto t0 = std::chrono::steady_clock::now();
  // Published from inside Process, after each measurement that reaches the next grid stamp: which
  // estimates come out depends on the measurements' stamps only, not on how many one call processes
  // (that depends on arrival order: with gnc/ekf's latency and drops a replay batches differently).
  const int processed = est_->Process();
  if (processed == 0) return;
  process_ms_.Add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
}

void EstimatorRos::PublishIfDue() {
  reset_since_publish_ |= est_->TakeResetFlag();
  change_since_publish_ |= est_->TakeModelChangeFlag();
  if (est_->time() < next_publish_) return;
  if (!est_->theta().allFinite() || !est_->theta_covariance().allFinite()) {
    ++suppressed_nonfinite_;
    return;
  }
  EstimateToMsg(*est_, reset_since_publish_, change_since_publish_, &estimate_msg_);
  EstimateToInertiaMsg(*est_, &inertia_msg_);
  EstimateToComMsg(*est_, &com_msg_);
  EstimateToCalibrationMsg(*est_, &calibration_msg_);
  pub_estimate_.publish(estimate_msg_);
  pub_inertia_.publish(inertia_msg_);
  pub_com_.publish(com_msg_);
  pub_calibration_.publish(calibration_msg_);
  ++published_;
  reset_since_publish_ = change_since_publish_ = false;
  // On a fixed grid of stamps, so the average rate is publish_rate whatever the measurement rate.
  next_publish_ = std::max(next_publish_ + publish_period_, est_->time() - publish_period_) - 1e-9;
}

void EstimatorRos::CheckStarved() {
  if (!heartbeat_ || !est_) return;
  const double now = ros::Time::now().toSec();
  std::string why;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (last_ekf_t_ >= 0.0 && now - last_ekf_t_ > starve_timeout_) {
      why = "no gnc/ekf for " + std::to_string(now - last_ekf_t_) + " s";
    } else if (last_wrench_t_ >= 0.0 && now - last_wrench_t_ > starve_timeout_) {
      why = "no rattle/applied_wrench for " + std::to_string(now - last_wrench_t_) + " s";
    }
  }
  if (why.empty()) {
    heartbeat_->Clear(rattle::faults::kEstimatorStarved);
  } else {
    heartbeat_->Raise(rattle::faults::kEstimatorStarved, why);
  }
}

void EstimatorRos::PublishDiagnostics() {
  CheckStarved();
  diagnostic_msgs::DiagnosticArray array;
  diagnostic_msgs::DiagnosticStatus status = rattle::ConfigErrorStatus("rattle_estimator", config_error_);
  if (config_error_.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    const EstimatorCounters& c = est_->counters();
    status.level = c.rejected() > 0 || c.resets > 0 ? diagnostic_msgs::DiagnosticStatus::WARN
                                                    : diagnostic_msgs::DiagnosticStatus::OK;
    status.message = est_->initialized() ? "estimating" : "waiting for gnc/ekf";
    if (c.resets > 0) status.message += "; reset to the prior after an infeasible estimate";
    status.values = {
        KeyValue("time", est_->time()),
        KeyValue("measurements_used", c.measurements_used),
        KeyValue("wrenches_used", c.wrenches_used),
        KeyValue("rejected_nonfinite", c.rejected_nonfinite),
        KeyValue("rejected_duplicate", c.rejected_duplicate),
        KeyValue("rejected_out_of_order", c.rejected_out_of_order),
        KeyValue("rejected_stale", c.rejected_stale),
        KeyValue("resets", c.resets),
        KeyValue("model_changes", c.model_changes),
        KeyValue("forced_without_wrench", c.forced),
        KeyValue("superseded_wrenches", c.superseded),
        KeyValue("com_updates", c.com_updates),
        KeyValue("triangle_violations", c.triangle_violations),
        KeyValue("projections", c.projections),
        KeyValue("com_source", com_source_),
        KeyValue("calibration", CalibrationPhaseName(est_->calibration().phase())),
        KeyValue("thrust_scale", est_->calibration().scale()),
        KeyValue("thrust_scale_sigma", est_->calibration().scale_sigma()),
        KeyValue("com_x", est_->com_offset().x()),
        KeyValue("com_y", est_->com_offset().y()),
        KeyValue("com_z", est_->com_offset().z()),
        KeyValue("published", published_),
        KeyValue("ekf_received", ekf_received_),
        KeyValue("wrench_received", wrench_received_),
        KeyValue("suppressed_nonfinite", suppressed_nonfinite_),
        KeyValue("processed_per_update",
                 process_ms_.count() ? static_cast<double>(c.measurements_used + c.wrenches_used) / process_ms_.count()
                                     : 0.0)};
    rattle::AppendTiming("update_ms", process_ms_, &status.values);
  }
  array.status.push_back(status);
  pub_diag_.publish(array);
}

}  // namespace rattle_estimator
