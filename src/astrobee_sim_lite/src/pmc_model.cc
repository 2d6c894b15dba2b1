#include "astrobee_sim_lite/pmc_model.h"

#include <algorithm>
#include <cmath>

#include "rattle_core/flight_modes.h"

namespace astrobee_sim_lite {

namespace fam = rattle::fam;

namespace {
constexpr double kTimeSlack = 1e-9;  // [s]
// Servo positions per radian of nozzle flap: 255 counts span 79.91 - 15.68 deg (pmc/shared.h).
const double kCountsPerRad = fam::kServoMax / (fam::NozzleAngle(fam::kServoMax) - fam::NozzleAngle(0.0));
}  // namespace

PmcActuator::PmcActuator(const rattle::FswSpec& spec, bool fsw_blower) : spec_(spec), use_fsw_blower_(fsw_blower) {
  // A run that starts in a flying mode starts as a robot already flying in it: impellers at that speed,
  // nozzles at the null position, as if the FAM had just commanded it (the PMC timeout runs from t = 0).
  const rattle::FlightModeSpec* mode = rattle::FindFlightMode(spec.initial_flight_mode);
  if (mode != nullptr && mode->speed > 0) {
    const std::uint8_t counts = fam::ImpellerSpeedToCommand(fam::ImpellerSpeed(mode->speed));
    command_.motor_speed = {counts, counts};
    speed_.setConstant(fam::ImpellerCommandToSpeed(counts));
    last_command_time_ = 0.0;
    timed_out_ = false;
  }
  stepped_target_ = target_speed();
  output_ = fam::BlowerWrench(positions_, speed_);
  if (use_fsw_blower_) {
    fsw_blower_.Settle(speed_, positions_);
    output_.wrench = fsw_blower_.wrench();
  }
}

void PmcActuator::Command(const PmcCommand& command, double t) {
  command_ = command;
  // As FSW's pmc_actuator: the robot's nozzle trims on every commanded position.
  if (!spec_.nozzle_trims.Empty())
    command_.nozzle_positions = fam::TrimPositions(command.nozzle_positions, spec_.nozzle_trims);
  last_command_time_ = t;
  timed_out_ = false;
}

Eigen::Vector2d PmcActuator::target_speed() const {
  if (timed_out_) return Eigen::Vector2d::Zero();
  return Eigen::Vector2d(fam::ImpellerCommandToSpeed(command_.motor_speed[0]),
                         fam::ImpellerCommandToSpeed(command_.motor_speed[1]));
}

void PmcActuator::Step(double dt, double t, const Eigen::Vector3d& body_rates) {
  if (!timed_out_ && t - last_command_time_ > spec_.pmc_timeout + kTimeSlack) {
    timed_out_ = true;  // FSW pmc_actuator: null speed and null nozzle positions after its watchdog
    ++timeouts_;
  }
  const Eigen::Vector2d target = target_speed();
  stepped_target_ = target;
  const fam::NozzleVector goal =
      timed_out_ ? fam::NozzleVector::Constant(fam::kNullServoPosition) : command_.nozzle_positions;
  if (use_fsw_blower_) {
    // FSW's blower steps at its own 62.5 Hz on the commands the PMCs hold; the wrench is held in between.
    const std::array<std::uint8_t, fam::kModules> speeds =
        timed_out_ ? std::array<std::uint8_t, fam::kModules>{{0, 0}} : command_.motor_speed;
    while (next_blower_step_ <= t + kTimeSlack) {
      fsw_blower_.Step(speeds, goal, body_rates);
      next_blower_step_ += FswBlower::kDt;
    }
    speed_ = fsw_blower_.impeller_speeds();
    positions_ = fsw_blower_.servo_positions();
    output_.thrust = fsw_blower_.thrust();
    output_.delta_pressure = fsw_blower_.delta_pressure();
    output_.wrench = fsw_blower_.wrench();
    return;
  }
  // Impeller ramp: rest -> nominal speed in impeller_spinup seconds (pmc_sim.cc: 200 rpm/s).
  const double ramp = fam::ImpellerSpeed(fam::kSpeedNominal) / spec_.impeller_spinup * dt;
  for (int m = 0; m < fam::kModules; ++m) speed_(m) += std::clamp(target(m) - speed_(m), -ramp, ramp);
  const double slew = spec_.servo_rate * kCountsPerRad * dt;
  for (int n = 0; n < fam::kNozzles; ++n) positions_(n) += std::clamp(goal(n) - positions_(n), -slew, slew);
  output_ = fam::BlowerWrench(positions_, speed_);
}

PmcState PmcActuator::state(int module) const {
  const double error = speed_(module) - stepped_target_(module);
  if (std::abs(error) <= spec_.pmc_arrive_tolerance) return PmcState::kReady;
  return error < 0.0 ? PmcState::kRampingUp : PmcState::kRampingDown;
}

}  // namespace astrobee_sim_lite
