#include "rattle_fsw_bridge/inverse_fam.h"

#include <algorithm>

namespace rattle_fsw_bridge {

namespace fam = rattle::fam;

InverseFam::InverseFam(double impeller_ramp_rate, double servo_rate, double pmc_timeout)
    : ramp_rate_(impeller_ramp_rate),
      pmc_timeout_(pmc_timeout),
      slew_counts_per_s_(servo_rate * fam::kServoMax / (fam::NozzleAngle(fam::kServoMax) - fam::NozzleAngle(0.0))) {}

bool InverseFam::SetSpeedGain(int speed_gain) {
  if (fam::ImpellerSpeed(speed_gain) < 0.0) return false;
  speed_gain_ = speed_gain;
  if (!started_ && speed_gain == fam::kSpeedOff) impellers_off_heard_ = true;
  return true;
}

bool InverseFam::SetCenterOfMass(const Eigen::Vector3d& com) {
  if (!com.allFinite()) return false;
  com_ = com;
  has_com_ = true;
  return true;
}

InverseFamOutput InverseFam::Apply(const NozzleCommand& raw, double t) {
  InverseFamOutput out;
  NozzleCommand command = raw;
  if (!trims_.Empty()) command.nozzle_positions = fam::TrimPositions(raw.nozzle_positions, trims_);
  const Eigen::Vector2d target(fam::ImpellerCommandToSpeed(command.motor_speed[0]),
                               fam::ImpellerCommandToSpeed(command.motor_speed[1]));
  // The impellers ramp whether or not a wrench can be computed: advance the model first.
  if (!started_) {
    if (!speeds_observed_) speeds_ = impellers_off_heard_ ? Eigen::Vector2d::Zero() : target;
    positions_ = command.nozzle_positions;
    started_ = true;
  } else {
    const double dt = std::max(0.0, t - last_t_);
    if (dt > 0.0) period_ = std::min(dt, kMaxPeriod);
    for (int m = 0; m < fam::kModules; ++m) speeds_(m) = RampedSpeed(m, dt);
    // After the watchdog the PMCs head for the null nozzle positions (untrimmed, as FSW's pmc_actuator).
    const double to_goal = std::min(dt, pmc_timeout_);
    const double slew = slew_counts_per_s_ * to_goal;
    for (int n = 0; n < fam::kNozzles; ++n) positions_(n) += std::clamp(goals_(n) - positions_(n), -slew, slew);
    if (dt > pmc_timeout_) {
      ++pmc_timeouts_;
      const double rest = slew_counts_per_s_ * (dt - pmc_timeout_);
      for (int n = 0; n < fam::kNozzles; ++n)
        positions_(n) += std::clamp(fam::kNullServoPosition - positions_(n), -rest, rest);
    }
  }
  last_t_ = std::max(last_t_, t);
  targets_ = target;
  goals_ = command.nozzle_positions;
  if (!has_com_) {
    out.status = InverseFamStatus::kNoInertia;
    return out;
  }
  // The flaps move towards the new command until the next one: the wrench held over that interval is
  // taken at their modelled positions half a command period on.
  const double half = 0.5 * slew_counts_per_s_ * period_;
  const fam::NozzleVector mid = positions_ + (goals_ - positions_).cwiseMax(-half).cwiseMin(half);
  const fam::BlowerOutput blown = fam::BlowerWrench(mid, speeds_);
  out.wrench = fam::ShiftWrench(blown.wrench, Eigen::Vector3d::Zero(), com_);
  if ((speeds_ - target).cwiseAbs().maxCoeff() > 1e-6) out.status = InverseFamStatus::kRamping;
  if (speed_gain_ >= 0) {
    const std::uint8_t expected = fam::ImpellerSpeedToCommand(fam::ImpellerSpeed(speed_gain_));
    if (command.motor_speed[0] != expected || command.motor_speed[1] != expected) {
      out.status = InverseFamStatus::kSpeedMismatch;
    }
  }
  return out;
}

double InverseFam::ObserveSpeeds(const std::array<std::uint8_t, fam::kModules>& readings, double t) {
  double measured = 0.0, half_width = 0.0;
  if (!started_) {
    // No command yet: a reading of known meaning is the speed the first command's ramp starts from.
    for (int m = 0; m < fam::kModules; ++m) {
      if (!decoder_.Speed(readings[m], &measured, &half_width)) return 0.0;
      speeds_(m) = measured;
    }
    speeds_observed_ = true;
    return 0.0;
  }
  const double dt = t - last_t_;
  double largest = 0.0;
  for (int m = 0; m < fam::kModules; ++m) {
    const double predicted = dt >= 0.0 ? RampedSpeed(m, dt) : speeds_(m);
    decoder_.Observe(readings[m], predicted);
    if (!decoder_.Speed(readings[m], &measured, &half_width)) continue;
    // A sample from before the last command: the speed then, within the ramp.
    const double slack = half_width + (dt >= 0.0 ? 0.0 : ramp_rate_ * -dt);
    const double correction = std::clamp(predicted, measured - slack, measured + slack) - predicted;
    speeds_(m) = std::max(0.0, speeds_(m) + correction);
    largest = std::max(largest, std::abs(correction));
  }
  return largest;
}

double InverseFam::RampedSpeed(int module, double dt) const {
  const double to_target = std::min(dt, pmc_timeout_);
  const double step = ramp_rate_ * to_target;
  double speed = speeds_(module) + std::clamp(targets_(module) - speeds_(module), -step, step);
  if (dt > pmc_timeout_) speed = std::max(0.0, speed - ramp_rate_ * (dt - pmc_timeout_));  // shut down: to rest
  return speed;
}

rattle::Input WrenchAboutOrigin(const rattle::Input& about_com, const Eigen::Vector3d& com) {
  return fam::ShiftWrench(about_com, com, Eigen::Vector3d::Zero());
}

}  // namespace rattle_fsw_bridge
