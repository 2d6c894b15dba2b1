#pragma once
// Astrobee's propulsion: two propulsion modules (PMCs), each an impeller blowing into a plenum with six
// servo-driven nozzles. Two halves of one model, shared by the simulator (what the body feels), the
// FSW bridge (the wrench the nozzles applied, from hw/pmc/command) and the planners (what is achievable):
//   - FamAllocator: body wrench about the centre of mass the FAM was told -> nozzle servo positions, as
//     FSW's FAM does (pseudo-inverse, null-space shift against negative thrust, plenum pressure lookup,
//     clamp to the servo range);
//   - BlowerWrench: nozzle positions + impeller speeds -> the thrust of each nozzle and the body wrench
//     about the body origin, from the same plenum curve (so allocation then blower is an identity inside
//     the achievable set).
// Constants and their sources are in fam_model.cc.

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "rattle_core/rigid_body_model.h"

namespace rattle {
namespace fam {

constexpr int kNozzles = 12;  // 1-6 on PMC 1 (starboard, +y), 7-12 on PMC 2 (port, -y)
constexpr int kModules = 2;
constexpr int kNozzlesPerModule = 6;
constexpr double kServoMax = 255.0;  // servo position range 0 (closed) .. 255 (open)
// The PMCs' null nozzle position: FSW's pmc_actuator sends it (untrimmed) on a watchdog timeout.
constexpr double kNullServoPosition = 128.0;

using NozzleVector = Eigen::Matrix<double, kNozzles, 1>;

// Flight-mode speed gains (ff_msgs/FlightMode::speed).
enum SpeedGain : std::uint8_t { kSpeedOff = 0, kSpeedQuiet = 1, kSpeedNominal = 2, kSpeedAggressive = 3 };

// Impeller speed [rad/s] for a speed gain; 0 for kSpeedOff, -1 for a gain outside 0..3.
double ImpellerSpeed(int speed_gain);
// Impeller speed [rad/s] <-> PmcGoal::motor_speed counts (FSW's impeller_speed2pwm, rounded as the FAM does).
std::uint8_t ImpellerSpeedToCommand(double speed);
double ImpellerCommandToSpeed(std::uint8_t command);
// PmcStatus::motor_speed counts (telemetry scale) for a measured impeller speed.
std::uint8_t ImpellerSpeedToTelemetry(double speed);
// The speed [rad/s] a telemetry count stands for (the middle of its rounding interval), and the
// interval's half width [rad/s]: a count c means a speed in [c - 1/2, c + 1/2] x the telemetry scale.
double ImpellerTelemetryToSpeed(std::uint8_t counts);
double ImpellerTelemetryResolution();
// FSW's Gazebo PMC plugin's telemetry: the impeller speed in rpm, rounded, and 0 outside 0..255 rpm
// (simulation/src/gazebo_model_plugin_pmc/gazebo_model_plugin_pmc.cc): at flight speeds it reads 0.
std::uint8_t ImpellerSpeedToGazeboRpm(double speed);
// The speed [rad/s] a Gazebo reading of 1..255 rpm stands for (a 0 reads as "0 or above 255 rpm").
double GazeboRpmToSpeed(std::uint8_t rpm);
constexpr double kGazeboRpmClip = 255.0;  // [rpm]

// Nozzle geometry in the body frame, about the body origin [m], and the blowing directions.
const Eigen::Matrix<double, kNozzles, 3>& NozzlePositions();
const Eigen::Matrix<double, kNozzles, 3>& NozzleDirections();
// Nozzle flap angle [rad] for a servo position 0..255 (clamped), and the open area [m^2] it gives nozzle i.
double NozzleAngle(double servo_position);
double NozzleArea(int nozzle, double angle);
// Nozzle i's discharge coefficient (FSW's, determined by test).
double DischargeCoefficient(int nozzle);

// thrust -> [force; torque] about `point` (body frame): column i is the wrench of 1 N from nozzle i.
Eigen::Matrix<double, 6, kNozzles> ThrustToWrench(const Eigen::Vector3d& point);

// Result of an allocation.
struct Allocation {
  NozzleVector positions = NozzleVector::Zero();  // servo positions 0..255 (continuous; the PMC command rounds)
  NozzleVector thrust = NozzleVector::Zero();     // thrust per nozzle the FAM asked for [N]
  int clamped = 0;                                // nozzles clamped at the servo range (0: achievable)
  bool impeller_off = false;                      // speed 0: no thrust possible, nozzles left open as FSW does
};

// FSW's force allocation module.
class FamAllocator {
 public:
  explicit FamAllocator(const Eigen::Vector3d& center_of_mass = Eigen::Vector3d::Zero());

  // The centre of mass the FAM was told (mob/inertia); the commanded torque is about it.
  void SetCenterOfMass(const Eigen::Vector3d& center_of_mass);
  const Eigen::Vector3d& center_of_mass() const { return com_; }

  // Nozzle thrusts for `wrench` = [F; tau about the CoM] (body frame), no negative thrust.
  NozzleVector Thrusts(const Input& wrench) const;
  // Servo positions for `wrench` at impeller speed `impeller_speed` [rad/s] (both PMCs).
  Allocation Allocate(const Input& wrench, double impeller_speed) const;

 private:
  Eigen::Vector3d com_;
  Eigen::Matrix<double, kNozzles, 6> wrench_to_thrust_;
};

// What the nozzles blow.
struct BlowerOutput {
  NozzleVector thrust = NozzleVector::Zero();                // per nozzle [N]
  Eigen::Vector2d delta_pressure = Eigen::Vector2d::Zero();  // plenum pressure per PMC [Pa]
  Input wrench = Input::Zero();                              // [F; tau about the body origin], body frame
};

// Body wrench from servo positions (0..255) and each PMC's impeller speed [rad/s].
BlowerOutput BlowerWrench(const NozzleVector& positions, const Eigen::Vector2d& impeller_speeds);

// The same wrench about another body point: tau_b = tau_a + (a - b) x F.
Input ShiftWrench(const Input& wrench, const Eigen::Vector3d& from, const Eigen::Vector3d& to);

// Largest s >= 0 with s * direction achievable (no nozzle clamped) at `impeller_speed`; `direction` is a
// wrench about the allocator's CoM. 0 when the impeller is off or the direction is zero.
double MaxAlong(const FamAllocator& fam, const Input& direction, double impeller_speed);

// Per-axis force and torque bounds such that every wrench in the box [-f, f] x [-tau, tau] (about the
// allocator's CoM) is achievable at `impeller_speed`: the per-axis maxima scaled by one factor until all
// 64 corners allocate without clamping. `torque_share` in (0, 1) splits the corner budget between force
// and torque (the force box is scaled by 1 - torque_share, the torque box by torque_share, then both by
// the largest common factor that fits).
struct WrenchBox {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // [N m]
};
WrenchBox AchievableBox(const FamAllocator& fam, double impeller_speed, double torque_share);

}  // namespace fam
}  // namespace rattle
