#include "rattle_estimator/thrust_calibration.h"

#include <algorithm>
#include <cmath>

namespace rattle_estimator {

const char* CalibrationPhaseName(CalibrationPhase phase) {
  switch (phase) {
    case CalibrationPhase::kOff:
      return "off";
    case CalibrationPhase::kWaiting:
      return "waiting";
    case CalibrationPhase::kCalibrating:
      return "calibrating";
    case CalibrationPhase::kCalibrated:
      return "calibrated";
    case CalibrationPhase::kUncalibrated:
      return "uncalibrated";
  }
  return "unknown";
}

ThrustCalibration::ThrustCalibration(bool enabled, double known_mass_sigma, double lookback)
    : phase_(enabled ? CalibrationPhase::kWaiting : CalibrationPhase::kOff),
      known_mass_sigma_(known_mass_sigma),
      lookback_(lookback),
      history_(static_cast<std::size_t>(std::ceil(lookback * 125.0)) + 64) {}

bool ThrustCalibration::SetKnownMass(double mass) {
  if (!std::isfinite(mass) || !(mass > 0.0)) return false;
  // The first one only: FSW's configuration the robot starts as. A later mob/inertia is someone's new belief
  // (the inertia relay forwarding RATTLE's own estimate, in the FAM's units: taken, it made k = 1).
  if (phase_ != CalibrationPhase::kWaiting) return true;
  known_mass_ = mass;
  phase_ = CalibrationPhase::kCalibrating;
  return true;
}

void ThrustCalibration::Update(double t, const rattle::Theta& theta_fam, const Eigen::Matrix4d& covariance_fam) {
  if (!theta_fam.allFinite() || !(theta_fam(0) > 0.0) || !covariance_fam.allFinite()) return;  // keep the last
  if (calibrating()) {
    // k = m0 / m_fam; theta = (m0, k I_fam). Jacobian of theta in (m0, m_fam, I_fam).
    const double m0 = known_mass_, mf = theta_fam(0);
    k_ = m0 / mf;
    const double var_m0 = known_mass_sigma_ * known_mass_sigma_ * m0 * m0;
    var_k_ = k_ * k_ * (var_m0 / (m0 * m0) + covariance_fam(0, 0) / (mf * mf));
    theta_ << m0, k_ * theta_fam.tail<3>();
    Eigen::Matrix<double, 4, 5> j = Eigen::Matrix<double, 4, 5>::Zero();  // columns: m0, m_fam, I_fam
    j(0, 0) = 1.0;
    for (int i = 1; i < 4; ++i) {
      j(i, 0) = theta_fam(i) / mf;
      j(i, 1) = -k_ * theta_fam(i) / mf;
      j(i, 1 + i) = k_;
    }
    Eigen::Matrix<double, 5, 5> source = Eigen::Matrix<double, 5, 5>::Zero();
    source(0, 0) = var_m0;
    source.bottomRightCorner<4, 4>() = covariance_fam;
    covariance_ = j * source * j.transpose();
    history_[next_] = {t, k_, var_k_};
    next_ = (next_ + 1) % history_.size();
    count_ = std::min(count_ + 1, history_.size());
    return;
  }
  // Frozen k (1 and exact when off or uncalibrated): theta = k theta_fam, k independent of theta_fam.
  theta_ = k_ * theta_fam;
  covariance_ = k_ * k_ * covariance_fam + var_k_ * theta_fam * theta_fam.transpose();
}

void ThrustCalibration::OnModelChange(double t) {
  if (phase_ == CalibrationPhase::kWaiting) {
    phase_ = CalibrationPhase::kUncalibrated;
    return;
  }
  if (!calibrating()) return;
  if (count_ == 0) {  // no calibrated sample yet: nothing to freeze
    phase_ = CalibrationPhase::kUncalibrated;
    return;
  }
  // The newest sample at least lookback before the detection (else the oldest kept).
  for (std::size_t n = 1; n <= count_; ++n) {
    const Sample& s = history_[(next_ + history_.size() - n) % history_.size()];
    k_ = s.k;
    var_k_ = s.var_k;
    if (s.t <= t - lookback_) break;
  }
  phase_ = CalibrationPhase::kCalibrated;
}

}  // namespace rattle_estimator
