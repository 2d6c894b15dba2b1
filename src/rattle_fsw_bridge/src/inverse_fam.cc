#include "rattle_fsw_bridge/inverse_fam.h"

#include <algorithm>

namespace rattle_fsw_bridge {

namespace fam = rattle::fam;

InverseFam::InverseFam(double impeller_ramp_rate) : ramp_rate_(impeller_ramp_rate) {}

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

InverseFamOutput InverseFam::Apply(const NozzleCommand& command, double t) {
  InverseFamOutput out;
  const Eigen::Vector2d target(fam::ImpellerCommandToSpeed(command.motor_speed[0]),
                               fam::ImpellerCommandToSpeed(command.motor_speed[1]));
  // The impellers ramp whether or not a wrench can be computed: advance the model first.
  if (!started_) {
    speeds_ = impellers_off_heard_ ? Eigen::Vector2d::Zero() : target;
    started_ = true;
  } else {
    const double step = ramp_rate_ * std::max(0.0, t - last_t_);
    for (int m = 0; m < fam::kModules; ++m) speeds_(m) += std::clamp(targets_(m) - speeds_(m), -step, step);
  }
  last_t_ = std::max(last_t_, t);
  targets_ = target;
  if (!has_com_) {
    out.status = InverseFamStatus::kNoInertia;
    return out;
  }
  const fam::BlowerOutput blown = fam::BlowerWrench(command.nozzle_positions, speeds_);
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

rattle::Input WrenchAboutOrigin(const rattle::Input& about_com, const Eigen::Vector3d& com) {
  return fam::ShiftWrench(about_com, com, Eigen::Vector3d::Zero());
}

}  // namespace rattle_fsw_bridge
