#include "rattle_fsw_bridge/inverse_fam.h"

namespace rattle_fsw_bridge {

namespace fam = rattle::fam;

bool InverseFam::SetSpeedGain(int speed_gain) {
  if (fam::ImpellerSpeed(speed_gain) < 0.0) return false;
  speed_gain_ = speed_gain;
  return true;
}

bool InverseFam::SetCenterOfMass(const Eigen::Vector3d& com) {
  if (!com.allFinite()) return false;
  com_ = com;
  has_com_ = true;
  return true;
}

InverseFamOutput InverseFam::Apply(const NozzleCommand& command) const {
  InverseFamOutput out;
  if (!has_com_) {
    out.status = InverseFamStatus::kNoInertia;
    return out;
  }
  const Eigen::Vector2d speeds(fam::ImpellerCommandToSpeed(command.motor_speed[0]),
                               fam::ImpellerCommandToSpeed(command.motor_speed[1]));
  const fam::BlowerOutput blown = fam::BlowerWrench(command.nozzle_positions, speeds);
  out.wrench = fam::ShiftWrench(blown.wrench, Eigen::Vector3d::Zero(), com_);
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
