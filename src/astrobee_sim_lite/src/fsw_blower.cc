#include "astrobee_sim_lite/fsw_blower.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "astrobee_sim_lite/fsw_blower_tables.h"

namespace astrobee_sim_lite {

namespace fam = rattle::fam;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRpm = 2.0 * kPi / 60.0;
// Servo (gnc/pmc/include/pmc/shared.h, gnc/pmc/src/pmc_sim.cc).
constexpr double kNozzleGear = 0.5;
constexpr double kServoMaxTheta = kNozzleGear * (79.91 - 15.68) * kDeg;  // output angle range [rad]
constexpr double kPwmToAngle = kServoMaxTheta / 255.0;
constexpr double kBacklashHalfWidth = 1.0 * kDeg / 2.0;  // motor side [rad]
constexpr double kServoK = 0.2893 * 0.01 / 1.5;          // [N m/A], [V s/rad]
constexpr double kServoR = 6.0 / 1.5;                    // [ohm]
constexpr double kServoFriction = 3e-7;                  // [N m s]
constexpr double kServoInertia = 2.5e-8;                 // [kg m^2]
constexpr double kServoGear = 1.0 / 100.0;
// Impeller.
constexpr double kSpeedToPwm = 0.792095;                                // [counts per rad/s]
constexpr double kMaxSpeedChange = 200.0 * kRpm * FswBlower::kDt;       // per step [rad/s]
constexpr double kImpSpeedK = 374.0 * kRpm;                             // [(rad/s)/V]
constexpr double kImpR = 1.2;                                           // [ohm]
constexpr double kImpTorqueK = 0.0255;                                  // [N m/A]
constexpr double kImpFriction = 0.144 * kImpTorqueK / (4380.0 * kRpm);  // [N m s]
constexpr double kImpInertia = 0.001;                                   // [kg m^2]
// Plenum.
constexpr double kLeakArea[fam::kModules] = {0.0044667, 0.0042273};  // zero_thrust_area [m^2], PMC 1, 2
constexpr double kImpellerDiameter = 5.5 * 0.0254;                   // [m]
constexpr double kAirDensity = 1.2;                                  // [kg/m^3]
const Eigen::Vector3d kImpellerAxis[fam::kModules] = {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0)};

// The impeller PID's integral that holds `speed` steadily: zero error, and the voltage that makes the
// motor's torque balance its friction.
double SteadyIntegral(double speed, double ki) {
  const double current = kImpFriction * speed / kImpTorqueK;
  return (speed / kImpSpeedK + kImpR * current) / ki;
}
}  // namespace

double FswBlower::Pid::Run(double x) {
  // FSW's discrete PID, in FSW's order ("matches simulink"): the output uses the integral before this step.
  const double d = kd * x - last;
  const double out = kp * x + ki * integral + d;
  last += d * kDt;
  integral += x * kDt;
  return std::clamp(out, -limit, limit);
}

double FswPlenumCoefficient(double area) {
  using fsw_blower::kAreaLookup;
  using fsw_blower::kCdpLookup;
  using fsw_blower::kLookupRows;
  if (area <= kAreaLookup[0]) return kCdpLookup[0];
  if (area >= kAreaLookup[kLookupRows - 1]) return kCdpLookup[kLookupRows - 1];  // FSW reads past the end here
  const int k = static_cast<int>(std::upper_bound(kAreaLookup, kAreaLookup + kLookupRows, area) - kAreaLookup) - 1;
  const double r = (area - kAreaLookup[k]) / (kAreaLookup[k + 1] - kAreaLookup[k]);
  return (1.0 - r) * kCdpLookup[k] + r * kCdpLookup[k + 1];
}

FswBlower::FswBlower() : about_origin_(fam::ThrustToWrench(Eigen::Vector3d::Zero())) {
  for (Pid& p : servo_pid_) p = Pid{5.0, 1.5, 0.8, 6.0};
  for (Pid& p : impeller_pid_) p = Pid{0.2, 0.1, 0.05, 16.6};
  motor_angle_.setZero();
  backlash_.setZero();
  motor_rate_.setZero();
}

void FswBlower::Settle(const Eigen::Vector2d& speeds, const fam::NozzleVector& positions) {
  for (int m = 0; m < fam::kModules; ++m) {
    speed_(m) = speed_ref_(m) = std::max(0.0, speeds(m));
    impeller_pid_[m].last = 0.0;
    impeller_pid_[m].integral = SteadyIntegral(speed_(m), impeller_pid_[m].ki);
  }
  for (int n = 0; n < fam::kNozzles; ++n) {
    motor_angle_(n) = backlash_(n) = kPwmToAngle * std::clamp(positions(n), 0.0, 255.0) / kServoGear;
    motor_rate_(n) = 0.0;
    servo_pid_[n].last = servo_pid_[n].integral = 0.0;
  }
}

fam::NozzleVector FswBlower::servo_positions() const { return backlash_ * kServoGear / kPwmToAngle; }

void FswBlower::Step(const std::array<std::uint8_t, fam::kModules>& impeller_commands,
                     const fam::NozzleVector& servo_commands, const Eigen::Vector3d& body_rates) {
  fam::NozzleVector area;
  for (int n = 0; n < fam::kNozzles; ++n) {
    // Backlash on the motor side, from the previous step's motor angle.
    if (motor_angle_(n) < backlash_(n) - kBacklashHalfWidth) {
      backlash_(n) = motor_angle_(n) + kBacklashHalfWidth;
    } else if (motor_angle_(n) > backlash_(n) + kBacklashHalfWidth) {
      backlash_(n) = motor_angle_(n) - kBacklashHalfWidth;
    }
    const double error = kPwmToAngle * servo_commands(n) - backlash_(n) * kServoGear;
    const double voltage = servo_pid_[n].Run(error);
    const double current = (voltage - kServoK * motor_rate_(n)) / kServoR;
    motor_angle_(n) = std::clamp(motor_angle_(n) + kDt * motor_rate_(n), 0.0, kServoMaxTheta / kServoGear);
    const double torque = kServoK * current - kServoFriction * motor_rate_(n);
    motor_rate_(n) += torque / kServoInertia * kDt;
    const double nozzle_theta = backlash_(n) * kServoGear / kNozzleGear;
    area(n) = fam::NozzleArea(n, fam::NozzleAngle(0.0) + nozzle_theta);
  }
  wrench_.setZero();
  for (int m = 0; m < fam::kModules; ++m) {
    // Impeller: the command rate-limited, the speed loop, the motor.
    double reference = impeller_commands[m] / kSpeedToPwm;
    reference = std::clamp(reference, speed_ref_(m) - kMaxSpeedChange, speed_ref_(m) + kMaxSpeedChange);
    speed_ref_(m) = reference;
    const double voltage = std::clamp(impeller_pid_[m].Run(reference - speed_(m)), -kBatteryVoltage, kBatteryVoltage);
    const double current = (voltage - speed_(m) / kImpSpeedK) / kImpR;
    const double motor_torque = current * kImpTorqueK - kImpFriction * speed_(m);
    speed_(m) += motor_torque / kImpInertia * kDt;
    // Plenum, with the updated impeller speed.
    double total = kLeakArea[m];
    for (int i = 0; i < fam::kNozzlesPerModule; ++i) {
      const int n = m * fam::kNozzlesPerModule + i;
      total += fam::DischargeCoefficient(n) * area(n);
    }
    delta_p_(m) =
        speed_(m) * speed_(m) * FswPlenumCoefficient(total) * kImpellerDiameter * kImpellerDiameter * kAirDensity;
    for (int i = 0; i < fam::kNozzlesPerModule; ++i) {
      const int n = m * fam::kNozzlesPerModule + i;
      const double cd = fam::DischargeCoefficient(n);
      thrust_(n) = 2.0 * delta_p_(m) * cd * cd * area(n) * kThrustErrorScale;
    }
    // The motor's reaction on the body and the gyroscopic torque of the impeller's momentum.
    wrench_.tail<3>() +=
        kImpellerAxis[m] * -motor_torque + body_rates.cross(kImpellerAxis[m] * kImpInertia * speed_(m));
  }
  wrench_ += about_origin_ * thrust_;
}

}  // namespace astrobee_sim_lite
