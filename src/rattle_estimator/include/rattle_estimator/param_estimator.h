#pragma once
// The online parameter estimator: puts asynchronous measurements and applied wrenches in time
// order, processes each measurement with the wrench that acted over its interval, guards against
// bad samples, resets on an infeasible estimate and re-inflates the covariance on a sudden model
// change. Deterministic: the result depends only on the samples' stamps and values, not on their
// arrival interleaving, so a live run and a bag replay agree.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "rattle_estimator/param_ekf.h"
#include "rattle_estimator/settings.h"
#include "rattle_estimator/thrust_calibration.h"

namespace rattle_estimator {

// A navigation measurement (from ff_msgs/EkfState).
struct Measurement {
  double t = 0.0;                                             // stamp [s]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();         // world [m/s]
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();            // body [rad/s]
  Eigen::Vector4d orientation = Eigen::Vector4d(0, 0, 0, 1);  // world <- body, x y z w
  Vec6 variance = Vec6::Zero();                               // of [v, omega]; entries <= 0 take the settings'
};

// An applied (post-saturation) body wrench, held from its stamp until the next one.
struct WrenchSample {
  double t = 0.0;
  rattle::Input wrench = rattle::Input::Zero();
};

enum class SampleStatus { kAccepted, kNonFinite, kDuplicate, kOutOfOrder, kStale };

struct EstimatorCounters {
  std::uint32_t measurements_used = 0;
  std::uint32_t wrenches_used = 0;
  std::uint32_t rejected_nonfinite = 0;
  std::uint32_t rejected_duplicate = 0;
  std::uint32_t rejected_out_of_order = 0;
  std::uint32_t rejected_stale = 0;
  std::uint32_t resets = 0;
  std::uint32_t model_changes = 0;
  std::uint32_t forced = 0;               // measurements processed without a covering wrench (latency rule)
  std::uint32_t superseded = 0;           // wrenches replaced by a later one with the same stamp (not rejected)
  std::uint32_t com_updates = 0;          // centre-of-mass changes taken (mob/inertia re-read)
  std::uint32_t triangle_violations = 0;  // updates after which the inertias broke the triangle inequality
  std::uint32_t projections = 0;  // updates whose estimate was projected back to theta <= 20 x the prior, or whose
                                  // centre of mass left kMaxComOffset (dc started again)
  std::uint32_t rejected() const {
    return rejected_nonfinite + rejected_duplicate + rejected_out_of_order + rejected_stale;
  }
};

class ParamEstimator {
 public:
  // Throws SettingsError on invalid settings.
  explicit ParamEstimator(const EstimatorSettings& settings);

  SampleStatus AddMeasurement(const Measurement& m);
  // `w` as the inverse FAM computed it from the commands; the estimator models the PMCs' response to it
  // (settings' actuator_delay and actuator_time_constant).
  SampleStatus AddWrench(const WrenchSample& w);

  // Processes every pending measurement whose interval is covered; returns how many. With
  // `flush`, processes all pending measurements (end of a bag).
  int Process(bool flush = false);

  // Called after each processed measurement (whatever call processed it): a node publishes from here,
  // so what it publishes depends on the measurements' stamps, not on how they were batched.
  void SetOnProcessed(std::function<void()> on_processed) { on_processed_ = std::move(on_processed); }

  // A new centre of mass (body frame [m], from mob/inertia: FSW's configured one, e.g. after a grasp
  // the operator re-set). Used from the next propagation on; false (and counted as rejected) for a
  // non-finite one or one farther than kMaxComOffset from the body origin.
  static constexpr double kMaxComOffset = 0.5;        // [m]
  static constexpr double kThetaMaxOverPrior = 20.0;  // estimates are kept below this multiple of the prior
  bool SetComOffset(const Eigen::Vector3d& com_offset);
  const Eigen::Vector3d& com_offset() const { return ekf_.com_offset(); }  // FSW's belief c_b
  // The estimated centre of mass c_b + dc [m, body frame] and its covariance.
  Eigen::Vector3d com_estimate() const { return initialized_ ? ekf_.com_estimate() : ekf_.com_offset(); }
  Eigen::Matrix3d com_covariance() const {
    return initialized_
               ? ekf_.com_covariance()
               : Eigen::Matrix3d(Eigen::Matrix3d::Identity() * settings_.com_error_sigma * settings_.com_error_sigma);
  }

  // The robot's own mass (the first mob/inertia's) for the thrust-scale calibration; false for a bad one.
  bool SetKnownMass(double mass) { return calibration_.SetKnownMass(mass); }
  // The calibration and the robot's parameters it gives (theta() is relative to the FAM's thrust model).
  const ThrustCalibration& calibration() const { return calibration_; }

  bool initialized() const { return initialized_; }
  double time() const { return last_t_; }  // stamp of the last processed measurement
  rattle::Theta theta() const { return initialized_ ? ekf_.theta() : settings_.prior_theta; }
  Eigen::Matrix4d theta_covariance() const {
    return initialized_ ? ekf_.theta_covariance() : Eigen::Matrix4d(prior_variance_.asDiagonal());
  }
  const ParamEkf& ekf() const { return ekf_; }
  const EstimatorCounters& counters() const { return counters_; }
  const UpdateResult& last_update() const { return last_update_; }
  const EstimatorSettings& settings() const { return settings_; }
  // The wrench the estimator models as acting at t: the applied wrench through the actuator response (kept
  // only from the last processed measurement on).
  rattle::Input ModelledWrenchAt(double t) const { return WrenchAt(t); }
  // Latest model-change test statistic (0 while the model is not yet learned).
  double change_statistic() const { return change_statistic_; }

  // True once after a reset / model change (cleared by the call).
  bool TakeResetFlag();
  bool TakeModelChangeFlag();

 private:
  void ProcessOne(const Measurement& m);
  void Propagate(double t0, double t1, const Eigen::Vector4d& q0, const Eigen::Vector4d& q1);
  // True when a model change is detected at t (counted, flagged; the caller re-inflates).
  bool TestModelChange(const UpdateResult& r, double t);
  // True when a learned parameter moved between drift snapshots by far more than the information gained
  // allows (counted, flagged like TestModelChange).
  bool TestDrift(double t);
  void OnChangeDetected(double t);
  void ClearChangeWindow();
  rattle::Input WrenchAt(double t) const;
  bool Feasible(const rattle::Theta& theta) const;
  double ComErrorAfterChange() const;     // dc's sigma after a model change [m]
  Eigen::Vector4d RelativeSigma() const;  // sigma_i / |theta_i| at the current estimate
  Vec6 VarianceOf(const Measurement& m) const;
  rattle::Input ActuatorResponse(const WrenchSample& w, bool supersedes);  // the lagged wrench from w

  EstimatorSettings settings_;
  ProcessNoise noise_;
  rattle::Theta prior_variance_;
  ParamEkf ekf_;
  ThrustCalibration calibration_;
  bool initialized_ = false;
  double last_t_ = -1e300;
  Eigen::Vector4d last_q_ = Eigen::Vector4d(0, 0, 0, 1);
  double newest_measurement_t_ = -1e300;
  double newest_wrench_t_ = -1e300;
  std::vector<Measurement> pending_;    // sorted by t
  std::vector<WrenchSample> wrenches_;  // sorted by t; front is the one in force at last_t_
  EstimatorCounters counters_;
  UpdateResult last_update_;
  std::function<void()> on_processed_;
  // The actuator lag's state: after and before the last command, that command's gain and (delayed) stamp.
  rattle::Input lag_state_ = rattle::Input::Zero();
  rattle::Input lag_before_ = rattle::Input::Zero();
  double lag_gain_ = 1.0;
  double lag_t_ = -1e300;
  bool reset_flag_ = false;
  bool change_flag_ = false;

  // Sliding window of whitened innovations [v; omega] for the model-change test, in two blocks:
  // velocity (tested once the mass is learned) and rate (once the inertias are). A block's entries are
  // zero while it is not tested; count_ says how many of the newest entries are tested values.
  void ClearChangeBlock(int block);
  std::vector<Vec6> window_;
  Vec6 window_sum_ = Vec6::Zero();
  int window_next_ = 0;
  int window_count_[2] = {0, 0};
  double holdoff_until_ = -1e300;
  double change_statistic_ = 0.0;
  double learned_since_[2] = {1e300, 1e300};  // per block: time since which its parameters are learned
  // The drift test's snapshots, one every drift_period / kDriftSteps: the newest compared with the one a
  // drift_period before (a sliding comparison: a drift is seen within a step of reaching significance).
  static constexpr int kDriftSteps = 10;
  struct DriftSnapshot {
    double t = -1e300;
    rattle::Theta theta = rattle::Theta::Zero();
    Eigen::Vector4d var = Eigen::Vector4d::Zero();
  };
  std::array<DriftSnapshot, kDriftSteps + 1> drift_;
  int drift_next_ = 0, drift_count_ = 0;
  // The oldest snapshot's theta when a change was detected (the estimate before it began), if there was one.
  std::optional<rattle::Theta> before_change_;
  double restarted_at_ = -1e300;  // the last model change or reset [s]
};

}  // namespace rattle_estimator
