#include "rattle_estimator/param_estimator.h"

#include <algorithm>
#include <cmath>

#include "rattle_core/quaternion.h"
#include "rattle_core/scenario.h"

namespace rattle_estimator {
namespace {

constexpr double kSameStamp = 1e-9;  // [s]

template <typename Sample>
bool HasStamp(const std::vector<Sample>& v, double t) {
  return std::any_of(v.begin(), v.end(), [t](const Sample& s) { return std::abs(s.t - t) < kSameStamp; });
}

template <typename Sample>
void InsertSorted(std::vector<Sample>* v, const Sample& s) {
  v->insert(std::upper_bound(v->begin(), v->end(), s, [](const Sample& a, const Sample& b) { return a.t < b.t; }), s);
}

}  // namespace

ParamEstimator::ParamEstimator(const EstimatorSettings& settings)
    : settings_(settings),
      ekf_(settings.com_offset),
      calibration_(settings.thrust_calibration, settings.known_mass_sigma, settings.calibration_lookback),
      window_(settings.change_window, Vec6::Zero()) {
  settings_.Validate();
  noise_.force_psd = settings.force_noise_psd + settings.actuator_force_psd;
  noise_.torque_psd = settings.torque_noise_psd + settings.actuator_torque_psd;
  noise_.attitude_psd = settings.attitude_error_psd;
  noise_.accel_psd = settings.accel_noise_psd;
  noise_.alpha_psd = settings.alpha_noise_psd;
  noise_.theta_random_walk = settings.theta_random_walk;
  noise_.drag_uncertainty = settings.drag_uncertainty;
  noise_.com_random_walk = settings.com_random_walk;
  noise_.com_product_correlation = settings.com_product_correlation;
  ekf_.SetComErrorSigma(settings.com_error_sigma);
  ekf_.SetDrag(settings.drag_coefficient);
  ekf_.SetAttitudeBias(settings.attitude_bias_sigma, settings.attitude_bias_time);
  prior_variance_ = settings.prior_sigma.cwiseProduct(settings.prior_sigma);
  pending_.reserve(settings.buffer_size + 1);
  wrenches_.reserve(settings.buffer_size + 1);
}

SampleStatus ParamEstimator::AddMeasurement(const Measurement& m) {
  if (!std::isfinite(m.t) || !m.velocity.allFinite() || !m.omega.allFinite() || !m.orientation.allFinite() ||
      !m.variance.allFinite() || !(m.orientation.norm() > 0.5)) {
    ++counters_.rejected_nonfinite;
    return SampleStatus::kNonFinite;
  }
  if (std::abs(m.t - last_t_) < kSameStamp || HasStamp(pending_, m.t)) {
    ++counters_.rejected_duplicate;
    return SampleStatus::kDuplicate;
  }
  if (m.t < newest_measurement_t_ - settings_.max_age) {
    ++counters_.rejected_stale;
    return SampleStatus::kStale;
  }
  if (m.t < last_t_) {
    ++counters_.rejected_out_of_order;
    return SampleStatus::kOutOfOrder;
  }
  InsertSorted(&pending_, m);
  newest_measurement_t_ = std::max(newest_measurement_t_, m.t);
  if (pending_.size() > settings_.buffer_size) Process(false);
  return SampleStatus::kAccepted;
}

SampleStatus ParamEstimator::AddWrench(const WrenchSample& raw) {
  if (!std::isfinite(raw.t) || !raw.wrench.allFinite()) {
    ++counters_.rejected_nonfinite;
    return SampleStatus::kNonFinite;
  }
  // What the PMCs blow: the commanded wrench from actuator_delay later (its stamp moved), low-passed.
  WrenchSample w = raw;
  w.t += settings_.actuator_delay;
  const auto same = std::find_if(wrenches_.begin(), wrenches_.end(),
                                 [&w](const WrenchSample& s) { return std::abs(s.t - w.t) < kSameStamp; });
  if (same != wrenches_.end()) {
    // A later command at the same instant supersedes the earlier one (it is what the PMCs blow: two
    // controllers commanding in one tick, as FSW's does for a moment after each flight-mode change),
    // unless the interval it starts has already been integrated.
    // ... and only the newest command: the lag filter can redo its last step, not an older one.
    const bool newest = std::abs(w.t - newest_wrench_t_) < kSameStamp;
    if ((!initialized_ || w.t > last_t_ - kSameStamp) && newest) {  // the interval it starts is not integrated yet
      same->wrench = ActuatorResponse(w, true);
      ++counters_.superseded;
      return SampleStatus::kAccepted;
    }
    ++counters_.rejected_duplicate;
    return SampleStatus::kDuplicate;
  }
  if (w.t < newest_wrench_t_ - settings_.max_age) {
    ++counters_.rejected_stale;
    return SampleStatus::kStale;
  }
  if (initialized_ && w.t < last_t_ - kSameStamp) {
    ++counters_.rejected_out_of_order;
    return SampleStatus::kOutOfOrder;
  }
  w.wrench = ActuatorResponse(w, false);
  InsertSorted(&wrenches_, w);
  newest_wrench_t_ = std::max(newest_wrench_t_, w.t);
  ++counters_.wrenches_used;
  if (wrenches_.size() > settings_.buffer_size) wrenches_.erase(wrenches_.begin());
  return SampleStatus::kAccepted;
}

rattle::Input ParamEstimator::ActuatorResponse(const WrenchSample& w, bool supersedes) {
  // A first-order lag sampled at the commands' stamps, each command held until the next (the servo's
  // response over one 16 ms tick, as the fit in settings.h). A superseding command redoes the last step.
  const double tau = settings_.actuator_time_constant;
  if (!(tau > 0.0)) return w.wrench;
  if (supersedes) {
    lag_state_ = lag_before_ + lag_gain_ * (w.wrench - lag_before_);
    return lag_state_;
  }
  if (!(lag_t_ > -1e299)) {
    lag_gain_ = 1.0;  // the first command: taken as settled
    lag_before_ = w.wrench;
  } else if (w.t > lag_t_) {
    const double dt = std::min(w.t - lag_t_, settings_.max_age);
    lag_gain_ = dt / (tau + dt);
    lag_before_ = lag_state_;
  } else {
    return w.wrench;  // out of order before the first measurement: not filtered
  }
  lag_t_ = w.t;
  lag_state_ = lag_before_ + lag_gain_ * (w.wrench - lag_before_);
  return lag_state_;
}

int ParamEstimator::Process(bool flush) {
  int processed = 0;
  while (!pending_.empty()) {
    const Measurement& m = pending_.front();
    // Covered once a wrench stamped after t has arrived: the wrench stream is in stamp order, so then
    // every wrench that acts up to t (and every same-stamp repeat of one) is known, and the result does
    // not depend on how the two streams interleave.
    const bool covered = newest_wrench_t_ > m.t - settings_.wrench_wait + kSameStamp;
    const bool overdue = newest_measurement_t_ >= m.t + settings_.max_latency;
    const bool overflow = pending_.size() > settings_.buffer_size;
    if (!(covered || overdue || overflow || flush)) break;
    if (!covered) ++counters_.forced;
    const Measurement next = m;
    pending_.erase(pending_.begin());
    ProcessOne(next);
    ++processed;
    if (on_processed_) on_processed_();
  }
  return processed;
}

rattle::Input ParamEstimator::WrenchAt(double t) const {
  rattle::Input u = rattle::Input::Zero();
  for (const WrenchSample& w : wrenches_) {
    if (w.t <= t + kSameStamp) {
      u = w.wrench;
    } else {
      break;
    }
  }
  return u;
}

void ParamEstimator::Propagate(double t0, double t1, const Eigen::Vector4d& q0, const Eigen::Vector4d& q1) {
  // Segment boundaries: the interval ends and every wrench change inside it.
  double t = t0;
  auto it = std::upper_bound(wrenches_.begin(), wrenches_.end(), t0 + kSameStamp,
                             [](double v, const WrenchSample& w) { return v < w.t; });
  while (t < t1 - kSameStamp) {
    const double segment_end = (it != wrenches_.end() && it->t < t1) ? it->t : t1;
    const rattle::Input u = WrenchAt(t);
    const int steps = std::max(1, static_cast<int>(std::ceil((segment_end - t) / settings_.max_substep - 1e-9)));
    const double h = (segment_end - t) / steps;
    for (int k = 0; k < steps; ++k) {
      const double mid = (t + (k + 0.5) * h - t0) / (t1 - t0);
      const Eigen::Vector4d q = rattle::QuatNormalized((1.0 - mid) * q0 + mid * q1);
      ekf_.Predict(u, q, h, noise_);
    }
    t = segment_end;
    if (it != wrenches_.end() && it->t < t1) ++it;
  }
  // Keep only the wrench in force at t1 and the later ones.
  auto in_force = std::upper_bound(wrenches_.begin(), wrenches_.end(), t1 + kSameStamp,
                                   [](double v, const WrenchSample& w) { return v < w.t; });
  if (in_force != wrenches_.begin()) wrenches_.erase(wrenches_.begin(), in_force - 1);
}

Vec6 ParamEstimator::VarianceOf(const Measurement& m) const {
  Vec6 var;
  var << Eigen::Vector3d::Constant(settings_.sigma_velocity * settings_.sigma_velocity),
      Eigen::Vector3d::Constant(settings_.sigma_omega * settings_.sigma_omega);
  for (int i = 0; i < 6; ++i) {
    const bool configured = (i < 3 ? settings_.sigma_velocity : settings_.sigma_omega) > 0.0;
    if (!configured && m.variance(i) > 0.0) var(i) = m.variance(i);
    if (!(var(i) > 0.0)) var(i) = 1e-6;
  }
  return var;
}

bool ParamEstimator::Feasible(const rattle::Theta& theta) const {
  // Non-physical values reset. The triangle inequality is not a reset: while one axis has been excited
  // and the others not, an honest estimate can break it for a moment (Izz learned up to 0.24 with Ixx
  // and Iyy still at the prior's 0.1), and resetting threw away what had been learned; it is counted.
  return theta.allFinite() && theta(0) > settings_.min_mass && (theta.tail<3>().array() > 0.0).all();
}

void ParamEstimator::ProcessOne(const Measurement& m) {
  const Vec6 variance = VarianceOf(m);
  const Eigen::Vector4d q = rattle::QuatNormalized(m.orientation);
  if (!initialized_) {
    ekf_.Initialize(m.velocity, m.omega, variance, settings_.prior_theta, prior_variance_, q);
    initialized_ = true;
  } else {
    Propagate(last_t_, m.t, last_q_, q.dot(last_q_) < 0.0 ? Eigen::Vector4d(-q) : q);
    Vec6 z;
    z << m.velocity, m.omega;
    // dc learns from the rates once the inertias are learnt: before, the torque it adds (- dc x F, through
    // 1/I) is a product of two unknowns the linearisation gets wrong, and learning both at once made the
    // inertias overconfident (closed-loop non-informative NEES 34); until then it learns from the velocity's
    // kinematics alone (the origin's v - R (omega x c)).
    const Eigen::Vector4d relative = RelativeSigma();
    const ParamEkf::ComLearning com = (relative.tail<3>().array() < settings_.com_learn_after).all()
                                          ? ParamEkf::ComLearning::kFull
                                          : ParamEkf::ComLearning::kKinematic;
    last_update_ = ekf_.Update(z, variance, q, com);
    if (ekf_.ProjectTheta(settings_.prior_theta * kThetaMaxOverPrior)) ++counters_.projections;
    if (!(ekf_.com_estimate().norm() <= kMaxComOffset)) {  // not a robot's centre of mass: start dc again
      ekf_.MoveCom(ekf_.com_offset(), ComErrorAfterChange());
      ++counters_.projections;
    }
    if (!Feasible(ekf_.theta()) || !ekf_.covariance().allFinite()) {
      ekf_.ResetTheta(settings_.prior_theta, prior_variance_);
      restarted_at_ = m.t;
      ++counters_.resets;
      reset_flag_ = true;
      ClearChangeWindow();
    } else {
      if (!rattle::InertiaFeasible(ekf_.theta().tail<3>())) ++counters_.triangle_violations;
      if (settings_.detect_model_change && (TestModelChange(last_update_, m.t) || TestDrift(m.t))) {
        // The parameters are re-learned from the prior's spread, and the kinematic states start again from
        // this measurement: between the change and its detection the velocity estimate lagged the truth by
        // far more than its covariance said (a learned model trusts its prediction), and left as it was, that
        // lag was read as information on the new mass (a pushes-only grasp ended 6 sigma off).
        if (before_change_) ekf_.SetThetaMean(*before_change_);
        ekf_.InflateTheta(prior_variance_);
        ekf_.InflateComError(ComErrorAfterChange());
        ekf_.RestartKinematics(z, variance);
        calibration_.OnModelChange(m.t);
      }
    }
  }
  calibration_.Update(m.t, ekf_.theta(), ekf_.theta_covariance());
  ++counters_.measurements_used;
  last_t_ = m.t;
  last_q_ = q;
}

void ParamEstimator::ClearChangeWindow() {
  drift_count_ = 0;  // the drift test's snapshots too: they describe the estimate before the reset or change
  window_count_[0] = window_count_[1] = 0;
  window_next_ = 0;
  window_sum_.setZero();
  std::fill(window_.begin(), window_.end(), Vec6::Zero());
}

void ParamEstimator::ClearChangeBlock(int block) {
  window_count_[block] = 0;
  window_sum_.segment<3>(3 * block).setZero();
  for (Vec6& w : window_) w.segment<3>(3 * block).setZero();
}

bool ParamEstimator::TestModelChange(const UpdateResult& r, double t) {
  // Only a learned model can reveal a change: unlearned parameters bias the innovations by
  // themselves. The velocity innovations depend on the mass alone (with no CoM offset), the rate
  // innovations on the inertias (also through the gyroscopic coupling), so each block is tested once
  // its own parameters are learned to `change_converged` and have settled: a payload grasped while
  // the inertias are still unknown (a non-informative run) is still detected through the mass.
  const Eigen::Vector4d relative = RelativeSigma();
  const bool inertia_learned = (relative.tail<3>().array() < settings_.change_converged).all();
  // A large centre-of-mass offset couples the blocks (the origin's velocity, measured, carries R (omega x c),
  // whose rate holds omega_dot x c); the ISS robot's 4.6 mm does not (omega_dot x c ~ 1e-5 m/s^2 against
  // F / m ~ 1e-2).
  const bool coupled = ekf_.com_estimate().norm() > settings_.change_coupling_offset;
  const bool learned[2] = {relative(0) < settings_.change_converged && (!coupled || inertia_learned),
                           inertia_learned && (!coupled || relative(0) < settings_.change_converged)};
  Vec6 w = r.innovation.cwiseQuotient(r.innovation_sigma);
  bool tested[2];
  for (int b = 0; b < 2; ++b) {
    if (!learned[b]) learned_since_[b] = 1e300;
    if (learned[b] && learned_since_[b] > t) learned_since_[b] = t;
    tested[b] = learned[b] && t >= learned_since_[b] + settings_.change_settle && t >= holdoff_until_;
    if (!tested[b]) {
      if (window_count_[b] > 0) ClearChangeBlock(b);
      w.segment<3>(3 * b).setZero();
    }
  }
  if (!tested[0] && !tested[1]) {
    change_statistic_ = 0.0;
    return false;
  }
  window_sum_ += w - window_[window_next_];
  window_[window_next_] = w;
  window_next_ = (window_next_ + 1) % settings_.change_window;
  change_statistic_ = 0.0;
  for (int b = 0; b < 2; ++b) {
    if (!tested[b]) continue;
    window_count_[b] = std::min(window_count_[b] + 1, settings_.change_window);
    if (window_count_[b] == settings_.change_window) {
      change_statistic_ =
          std::max(change_statistic_, window_sum_.segment<3>(3 * b).cwiseAbs2().maxCoeff() / settings_.change_window);
    }
  }
  if (!(change_statistic_ > settings_.change_threshold)) return false;
  OnChangeDetected(t);
  return true;
}

void ParamEstimator::OnChangeDetected(double t) {
  ++counters_.model_changes;
  change_flag_ = true;
  holdoff_until_ = t + settings_.change_holdoff;
  learned_since_[0] = learned_since_[1] = 1e300;
  // Between a change and its detection (seconds for the innovation test, up to a drift period for the drift
  // test) the old model's estimate chased the new robot: a 4 kg grasp 4 cm off, in a non-informative run,
  // drove Iyy from 0.17 to 0.8 (truth 0.24) in the 6.5 s before the detection, and the prior's spread inflated
  // about 0.8 left it 7 sigma off. The parameters are relearnt from the oldest snapshot instead.
  // Not a snapshot from less than a drift period after a previous change or reset: that one is the estimate
  // being relearnt from the prior's spread, and going back to it would throw the relearning away.
  before_change_.reset();
  if (drift_count_ > 0) {
    const DriftSnapshot& oldest = drift_[(drift_next_ + kDriftSteps + 1 - drift_count_) % (kDriftSteps + 1)];
    if (oldest.t >= restarted_at_ + settings_.drift_period && Feasible(oldest.theta)) before_change_ = oldest.theta;
  }
  restarted_at_ = t;
  ClearChangeWindow();
}

bool ParamEstimator::TestDrift(double t) {
  // A consistent filter's estimate moves between two instants by a change whose covariance is P_then - P_now
  // (the information gained meanwhile). A learned parameter that moves by far more drifts with a model it
  // no longer fits: a change the innovation test is too slow to see where the actuators' error is white noise
  // of its own (FSW's simulator's blower: a 3.7 kg grasp moved m by 8 % over 50 s, sigma 0.3 %, unflagged).
  if (!(settings_.drift_period > 0.0)) return false;
  const double step = settings_.drift_period / kDriftSteps;
  const int newest = (drift_next_ + kDriftSteps) % (kDriftSteps + 1);
  if (drift_count_ > 0 && t < drift_[newest].t + step) return false;
  const rattle::Theta theta = ekf_.theta();
  const Eigen::Vector4d var = ekf_.theta_covariance().diagonal();
  bool drifted = false;
  if (drift_count_ >= kDriftSteps && t >= holdoff_until_) {
    // kDriftSteps steps before this one (the newest kept is one step back, at drift_next_ - 1).
    const DriftSnapshot& then = drift_[(drift_next_ + 1) % (kDriftSteps + 1)];
    for (int i = 0; i < 4; ++i) {
      const bool learned = std::sqrt(then.var(i)) / std::abs(then.theta(i)) < settings_.change_converged;
      // The floor, a hundredth of the older variance: with no information gained no move is significant.
      const double gained = std::max(then.var(i) - var(i), 0.01 * then.var(i));
      const double d = theta(i) - then.theta(i);
      if (learned && d * d > settings_.drift_threshold * gained) drifted = true;
    }
  }
  drift_[drift_next_] = {t, theta, var};
  drift_next_ = (drift_next_ + 1) % (kDriftSteps + 1);
  drift_count_ = std::min(drift_count_ + 1, kDriftSteps + 1);
  if (drifted) OnChangeDetected(t);
  return drifted;
}

bool ParamEstimator::SetComOffset(const Eigen::Vector3d& com_offset) {
  if (!com_offset.allFinite() || com_offset.norm() > kMaxComOffset) {
    ++counters_.rejected_nonfinite;
    return false;
  }
  if (com_offset != ekf_.com_offset()) {
    // A new belief: the error learnt about the old one says nothing about it.
    ekf_.MoveCom(com_offset, settings_.com_error_sigma);  // (before Initialize: what it sets, Initialize resets)
    ++counters_.com_updates;
  }
  return true;
}

Eigen::Vector4d ParamEstimator::RelativeSigma() const {
  return ekf_.theta_covariance().diagonal().cwiseSqrt().cwiseQuotient(ekf_.theta().cwiseAbs());
}

double ParamEstimator::ComErrorAfterChange() const {
  // com_error_sigma 0: the belief is taken as exact, and stays so after a change.
  return settings_.com_error_sigma > 0.0 ? std::max(settings_.com_error_sigma, settings_.com_error_after_change) : 0.0;
}

bool ParamEstimator::TakeResetFlag() {
  const bool f = reset_flag_;
  reset_flag_ = false;
  return f;
}

bool ParamEstimator::TakeModelChangeFlag() {
  const bool f = change_flag_;
  change_flag_ = false;
  return f;
}

}  // namespace rattle_estimator
