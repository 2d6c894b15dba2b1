#pragma once
// Astrobee's ISS flight modes (nasa/astrobee astrobee/config/worlds/iss.config, world_flight_modes):
// the impeller speed gain, whether FSW's controller runs, its gains and tolerances, the planner's hard
// limits. The choreographer publishes one of these on mob/flight_mode.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rattle {

struct FlightModeSpec {
  std::string name;
  bool control_enabled = false;
  int speed = 0;                  // impeller speed gain: 0 off, 1 quiet, 2 nominal, 3 aggressive
  double collision_radius = 0.0;  // [m]
  Eigen::Vector3d att_kp = Eigen::Vector3d::Constant(4.0);
  Eigen::Vector3d att_ki = Eigen::Vector3d::Constant(0.002);
  Eigen::Vector3d omega_kd = Eigen::Vector3d::Constant(3.2);
  Eigen::Vector3d pos_kp = Eigen::Vector3d::Constant(0.6);
  Eigen::Vector3d pos_ki = Eigen::Vector3d::Constant(0.0001);
  Eigen::Vector3d vel_kd = Eigen::Vector3d::Constant(1.2);
  double tolerance_pos = 0.0, tolerance_vel = 0.0, tolerance_att = 0.0, tolerance_omega = 0.0, tolerance_time = 1.0;
  double hard_limit_vel = 0.0, hard_limit_accel = 0.0, hard_limit_omega = 0.0, hard_limit_alpha = 0.0;
};

// The ISS flight modes, in iss.config's order (off, nominal, difficult, quiet, precision).
const std::vector<FlightModeSpec>& IssFlightModes();
// The mode named `name`, or nullptr.
const FlightModeSpec* FindFlightMode(const std::string& name);
// "off, nominal, difficult, quiet, precision", for error messages.
std::string FlightModeNames();

}  // namespace rattle
