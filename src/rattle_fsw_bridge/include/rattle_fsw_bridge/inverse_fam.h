#pragma once
// The wrench Astrobee's nozzles applied, from what the robot records: the PMC command (servo positions
// and impeller speed, after the FAM's saturation), the flight mode (impeller speed it implies) and the
// centre of mass the FAM was told (mob/inertia). The blower model is rattle_core/fam_model.h, the one the
// simulator blows with. An impeller does not reach a new commanded speed at once: the speed blowing is
// modelled from the command history with FSW's PMC ramp (200 rpm/s, nasa/astrobee gnc/pmc/src/pmc_sim.cc), from rest
// when the flight mode heard before the first command had the impellers off, else from the first
// command's speed (a bridge started on a flying robot). The PMCs' telemetry (hw/pmc/telemetry, the
// measured impeller speed in counts of 1.35 rad/s) keeps that model honest: a command is stamped when the
// FAM sent it, not when the PMC began to act on it (in a simulated run the first command reached the PMC
// 0.12 s after its stamp, and the model, ramping from the stamp, blew 2.5 rad/s, 3-6 % of the force, too
// fast through the whole spin-up), so every telemetry sample moves the modelled speed into the interval
// its count stands for. Likewise each nozzle flap slews towards its
// commanded position at most at the servo's rate (62 rad/s: the servo motor's no-load speed through its
// gears, nasa/astrobee gnc/pmc/src/shared.h; as the simulator's PMC). ROS-free; the live nodelet and the offline bag
// replay both use it, on the commands' stamps, so both compute the same wrenches.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

#include "rattle_core/fam_model.h"
#include "rattle_core/nozzle_trims.h"
#include "rattle_core/rigid_body_model.h"
#include "rattle_fsw_bridge/pmc_telemetry.h"

namespace rattle_fsw_bridge {

// One hw/pmc/command: per PMC the impeller speed command and six servo positions.
struct NozzleCommand {
  std::array<std::uint8_t, rattle::fam::kModules> motor_speed{{0, 0}};
  rattle::fam::NozzleVector nozzle_positions = rattle::fam::NozzleVector::Zero();  // 0..255
};

// Why a command gave no wrench, or what was odd about it.
enum class InverseFamStatus {
  kOk,
  kNoInertia,      // mob/inertia not heard: the torque's reference point is unknown
  kSpeedMismatch,  // the PMC command's impeller speed is not the flight mode's (the command's is used)
  kRamping,        // an impeller is still ramping towards its command (the wrench uses the modelled speed)
};

struct InverseFamOutput {
  rattle::Input wrench = rattle::Input::Zero();  // [F; tau about the told centre of mass], body frame
  InverseFamStatus status = InverseFamStatus::kOk;
};

class InverseFam {
 public:
  // `impeller_ramp_rate`: how fast an impeller changes speed [rad/s^2]; `pmc_timeout`: FSW's PMC watchdog,
  // after which without a command the PMCs shut down (null speed, nozzles at 128) [s].
  explicit InverseFam(double impeller_ramp_rate = kFswImpellerRampRate, double servo_rate = kServoRate,
                      double pmc_timeout = kFswPmcTimeout);

  // FSW's PMC model: 200 rpm/s.
  static constexpr double kFswImpellerRampRate = 200.0 * 2.0 * 3.14159265358979323846 / 60.0;
  // The nozzle servo's slew limit [rad/s of flap angle].
  static constexpr double kServoRate = 62.0;
  // FSW's PMC watchdog: 20 / control_rate_hz at 62.5 Hz (hardware/pmc_actuator/src/pmc_actuator_nodelet/
  // pmc_actuator_nodelet.cc, and the same in FSW's Gazebo PMC plugin).
  static constexpr double kFswPmcTimeout = 20.0 / 62.5;

  // From mob/flight_mode: false (and ignored) for a speed gain outside 0..3.
  bool SetSpeedGain(int speed_gain);
  // From mob/inertia: false (and ignored) when not finite.
  bool SetCenterOfMass(const Eigen::Vector3d& com);
  // The robot's nozzle trims (FSW's robot config): FSW's pmc_actuator trims every commanded position before
  // the servos see it, so the model does too.
  void SetNozzleTrims(const rattle::fam::NozzleTrims& trims) { trims_ = trims; }

  bool has_inertia() const { return has_com_; }
  bool has_flight_mode() const { return speed_gain_ >= 0; }
  const Eigen::Vector3d& center_of_mass() const { return com_; }

  // The wrench the nozzles blow for `command`, stamped `t` [s] (commands in time order; an older stamp
  // is taken as simultaneous). A flight mode heard that implies another speed than the command's is
  // reported as kSpeedMismatch.
  InverseFamOutput Apply(const NozzleCommand& command, double t);
  // From hw/pmc/telemetry: the PMCs' motor_speed readings, stamped `t` [s]. Which convention they follow
  // (the real PMC's counts or FSW's Gazebo rpm, pmc_telemetry.h) is detected against the model; once it
  // is known, the modelled speed at `t` (ramped on from the last command) is moved into the reading's
  // interval, widened by the ramp over the time between `t` and the last command when the sample is
  // older. Returns the largest correction [rad/s] (0 when the model agreed or the reading carries no
  // speed; before the first command a known reading starts the model).
  double ObserveSpeeds(const std::array<std::uint8_t, rattle::fam::kModules>& readings, double t);
  TelemetryConvention telemetry_convention() const { return decoder_.convention(); }
  // Command gaps longer than the PMC watchdog (the PMCs shut down in between, and the model with them).
  std::uint64_t pmc_timeouts() const { return pmc_timeouts_; }
  // The modelled impeller speeds [rad/s].
  const Eigen::Vector2d& impeller_speeds() const { return speeds_; }

 private:
  // Impeller `module`'s modelled speed `dt` [s] after the last command: ramping towards its target, and
  // towards rest once the PMC watchdog has run out.
  double RampedSpeed(int module, double dt) const;

  double ramp_rate_;
  double pmc_timeout_;
  TelemetryDecoder decoder_;
  std::uint64_t pmc_timeouts_ = 0;
  double slew_counts_per_s_;                 // servo_rate in servo counts per second
  static constexpr double kMaxPeriod = 0.1;  // [s] longest command period assumed for the flaps' travel
  double period_ = 0.016;                    // the last command period [s] (FSW's 62.5 Hz until measured)
  bool started_ = false;
  bool impellers_off_heard_ = false;  // a flight mode with speed 0 was heard before the first command
  bool speeds_observed_ = false;      // telemetry was heard before the first command
  double last_t_ = 0.0;
  Eigen::Vector2d speeds_ = Eigen::Vector2d::Zero();                         // modelled
  Eigen::Vector2d targets_ = Eigen::Vector2d::Zero();                        // the last command's
  rattle::fam::NozzleVector positions_ = rattle::fam::NozzleVector::Zero();  // modelled flap positions [counts]
  rattle::fam::NozzleVector goals_ = rattle::fam::NozzleVector::Zero();      // the last command's
  int speed_gain_ = -1;
  rattle::fam::NozzleTrims trims_;
  bool has_com_ = false;
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero();
};

// The same wrench moved from the told centre of mass to the body origin (the estimator's model input).
rattle::Input WrenchAboutOrigin(const rattle::Input& about_com, const Eigen::Vector3d& com);

}  // namespace rattle_fsw_bridge
