#pragma once
// The propulsion hardware below FSW's FAM: two PMCs, each an impeller that ramps towards its commanded
// speed and six nozzle servos that slew towards their commanded positions at a bounded rate. When commands
// stop for longer than the PMC timeout, the PMCs fall back to the null command (impellers off, nozzles
// half open), as FSW's pmc_actuator does; commanded positions are trimmed with the robot's nozzle trims
// (fsw.robot_config) as FSW's pmc_actuator trims them. What the body feels is rattle::fam::BlowerWrench of the
// positions and speeds actually reached. ROS-free.

#include <array>
#include <cstdint>

#include "astrobee_sim_lite/fsw_blower.h"
#include "rattle_core/fam_model.h"
#include "rattle_core/scenario.h"

namespace astrobee_sim_lite {

// One hw/pmc/command: per PMC an impeller speed command (counts) and six servo positions (0..255).
struct PmcCommand {
  std::array<std::uint8_t, rattle::fam::kModules> motor_speed{{0, 0}};
  rattle::fam::NozzleVector nozzle_positions = rattle::fam::NozzleVector::Constant(rattle::fam::kNullServoPosition);
};

// ff_hw_msgs/PmcState values.
enum class PmcState : std::int32_t { kUnknown = 0, kRampingUp = 1, kRampingDown = 2, kReady = 3 };

class PmcActuator {
 public:
  // Starts at rest, or -- when fsw.initial_flight_mode flies -- with the impellers already at its speed.
  // `fsw_blower`: the nozzles, servos and impellers are FSW's simulator's (fsw_blower.h, stepped at its
  // 62.5 Hz) instead of the slew-limited servos and ramped impellers blowing what the FAM's model predicts.
  explicit PmcActuator(const rattle::FswSpec& spec, bool fsw_blower = false);

  // A command received at sim time t (non-finite positions are rejected by the caller).
  void Command(const PmcCommand& command, double t);
  // Advances the impellers and servos by dt, ending at sim time t; `body_rates` [rad/s] for the
  // impellers' gyroscopic torque (FSW's blower only).
  void Step(double dt, double t, const Eigen::Vector3d& body_rates = Eigen::Vector3d::Zero());

  const rattle::fam::BlowerOutput& output() const { return output_; }
  const Eigen::Vector2d& impeller_speed() const { return speed_; }  // [rad/s]
  Eigen::Vector2d target_speed() const;                             // [rad/s]
  const rattle::fam::NozzleVector& nozzle_positions() const { return positions_; }
  // What the PMC reports for `module`: its impeller against the speed it last stepped toward. A command
  // received since the last Step shows from the next one (the simulator's loop receives commands between
  // its steps; reported on receipt, a state published for t could show a command that acts after t, or
  // not, as the threads ran).
  PmcState state(int module) const;
  bool timed_out() const { return timed_out_; }
  std::uint64_t timeouts() const { return timeouts_; }

 private:
  rattle::FswSpec spec_;
  PmcCommand command_;
  double last_command_time_ = -1.0;
  bool timed_out_ = true;  // no command yet: null command
  std::uint64_t timeouts_ = 0;
  Eigen::Vector2d speed_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d stepped_target_ = Eigen::Vector2d::Zero();  // [rad/s] the target of the last Step
  rattle::fam::NozzleVector positions_ = rattle::fam::NozzleVector::Constant(rattle::fam::kNullServoPosition);
  rattle::fam::BlowerOutput output_;
  bool use_fsw_blower_ = false;
  FswBlower fsw_blower_;
  double next_blower_step_ = 0.0;  // sim time of FSW's blower's next 62.5 Hz step
};

}  // namespace astrobee_sim_lite
