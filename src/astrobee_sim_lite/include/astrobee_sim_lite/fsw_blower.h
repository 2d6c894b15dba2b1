#pragma once
// FSW's own simulator's blower (nasa/astrobee gnc/pmc/src/pmc_sim.cc @6db2122c, constants in
// gnc/pmc/include/pmc/shared.h and gnc/pmc/src/shared.cc; what FSW's Gazebo flies with its
// bypass_blower_model false), written from its published constants. Per PMC, stepped at FSW's 62.5 Hz:
//   - each of the six nozzle servos: a PID (5, 1.5, 0.8, +-6 V; FSW's discrete form) on the output angle
//     error, a DC motor (k = 0.2893 x 0.01 / 1.5 N m/A, 4 ohm, friction 3e-7 N m s, 2.5e-8 kg m^2) through a
//     1:100 gearbox with +-0.5 deg of backlash, and the 2:1 nozzle gear;
//   - the impeller: the commanded speed rate-limited at 200 rpm/s, a PID (0.2, 0.1, 0.05, +-16.6 V, then
//     the battery's voltage) and a DC motor (374 rpm/V, 1.2 ohm, 0.0255 N m/A, 0.001 kg m^2);
//   - the plenum: pressure coefficient looked up from the total open area, the PMC's own leak area
//     (0.0044667 m^2 for PMC 1, 0.0042273 m^2 for PMC 2) included, and each nozzle's thrust scaled by
//     FSW's thrust_error_scale_factor 1.25.
// The wrench is about the body origin (FSW's centre of mass there, "as used originally in the simulink"),
// with the impellers' motor reaction torques and the gyroscopic torque of their momentum. FSW's FAM
// knows none of the servo lag, the second leak area or the 1.25: that mismatch is the world's. (FSW's
// current ROS 2 Gazebo plugin adds the sum of both PMCs once per PMC, doubling the wrench: not copied.)
// ROS-free.

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "rattle_core/fam_model.h"

namespace astrobee_sim_lite {

class FswBlower {
 public:
  static constexpr double kDt = 1.0 / 62.5;        // FSW's PMC step [s]
  static constexpr double kBatteryVoltage = 14.0;  // [V] (FSW's Gazebo PMC plugin)
  static constexpr double kThrustErrorScale = 1.25;

  // At rest with the nozzles closed, or (`speeds` > 0) already spinning steadily at `speeds` [rad/s] with
  // the nozzles held at `positions`.
  FswBlower();
  void Settle(const Eigen::Vector2d& speeds, const rattle::fam::NozzleVector& positions);

  // One FSW step of kDt with the commands the PMCs received (impeller counts, servo positions 0..255) and
  // the body rates [rad/s, body frame].
  void Step(const std::array<std::uint8_t, rattle::fam::kModules>& impeller_commands,
            const rattle::fam::NozzleVector& servo_commands, const Eigen::Vector3d& body_rates);

  const rattle::Input& wrench() const { return wrench_; }              // [F; tau about the origin]
  const Eigen::Vector2d& impeller_speeds() const { return speed_; }    // [rad/s]
  const rattle::fam::NozzleVector& thrust() const { return thrust_; }  // per nozzle [N]
  const Eigen::Vector2d& delta_pressure() const { return delta_p_; }   // [Pa]
  // Nozzle flap angles as servo positions (0..255): what the servos reached.
  rattle::fam::NozzleVector servo_positions() const;

 private:
  struct Pid {
    double kp, ki, kd, limit;
    double last = 0.0, integral = 0.0;
    double Run(double x);
  };

  std::array<Pid, rattle::fam::kNozzles> servo_pid_;
  std::array<Pid, rattle::fam::kModules> impeller_pid_;
  rattle::fam::NozzleVector motor_angle_, backlash_, motor_rate_;  // servo motor side [rad, rad/s]
  Eigen::Vector2d speed_ = Eigen::Vector2d::Zero(), speed_ref_ = Eigen::Vector2d::Zero();
  rattle::fam::NozzleVector thrust_ = rattle::fam::NozzleVector::Zero();
  Eigen::Vector2d delta_p_ = Eigen::Vector2d::Zero();
  rattle::Input wrench_ = rattle::Input::Zero();
  Eigen::Matrix<double, 6, rattle::fam::kNozzles> about_origin_;  // thrust -> wrench about the origin
};

// FSW's Lookup (gnc/pmc/src/shared.cc): the plenum pressure coefficient for a total open area [m^2].
double FswPlenumCoefficient(double area);

}  // namespace astrobee_sim_lite
