#pragma once
// The wrench Astrobee's nozzles applied, from what the robot records: the PMC command (servo positions
// and impeller speed, after the FAM's saturation), the flight mode (impeller speed it implies) and the
// centre of mass the FAM was told (mob/inertia). The blower model is rattle_core/fam_model.h, the one the
// simulator blows with. ROS-free; the live nodelet and the offline bag replay both use it.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>

#include "rattle_core/fam_model.h"
#include "rattle_core/rigid_body_model.h"

namespace rattle_fsw_bridge {

// One hw/pmc/command: per PMC the impeller speed command and six servo positions.
struct NozzleCommand {
  std::array<std::uint8_t, rattle::fam::kModules> motor_speed{{0, 0}};
  rattle::fam::NozzleVector nozzle_positions = rattle::fam::NozzleVector::Zero();  // 0..255
};

// Why a command gave no wrench, or what was odd about it.
enum class InverseFamStatus {
  kOk,
  kNoInertia,        // mob/inertia not heard: the torque's reference point is unknown
  kSpeedMismatch,    // the PMC command's impeller speed is not the flight mode's (the command's is used)
};

struct InverseFamOutput {
  rattle::Input wrench = rattle::Input::Zero();  // [F; tau about the told centre of mass], body frame
  InverseFamStatus status = InverseFamStatus::kOk;
};

class InverseFam {
 public:
  // From mob/flight_mode: false (and ignored) for a speed gain outside 0..3.
  bool SetSpeedGain(int speed_gain);
  // From mob/inertia: false (and ignored) when not finite.
  bool SetCenterOfMass(const Eigen::Vector3d& com);

  bool has_inertia() const { return has_com_; }
  bool has_flight_mode() const { return speed_gain_ >= 0; }
  const Eigen::Vector3d& center_of_mass() const { return com_; }

  // The wrench the nozzles blow for `command`. The impeller speed is the command's (what the PMCs were
  // told); a flight mode heard that implies another speed is reported as kSpeedMismatch.
  InverseFamOutput Apply(const NozzleCommand& command) const;

 private:
  int speed_gain_ = -1;
  bool has_com_ = false;
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero();
};

// The same wrench moved from the told centre of mass to the body origin (the estimator's model input).
rattle::Input WrenchAboutOrigin(const rattle::Input& about_com, const Eigen::Vector3d& com);

}  // namespace rattle_fsw_bridge
