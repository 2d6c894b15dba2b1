#include "rattle_core/flight_modes.h"

namespace rattle {
namespace {

FlightModeSpec Mode(const char* name, bool control, int speed, double radius, double tol_pos, double tol_att,
                    double vel, double accel, double omega, double alpha) {
  FlightModeSpec m;
  m.name = name;
  m.control_enabled = control;
  m.speed = speed;
  m.collision_radius = radius;
  m.tolerance_pos = tol_pos;
  m.tolerance_att = tol_att;
  m.hard_limit_vel = vel;
  m.hard_limit_accel = accel;
  m.hard_limit_omega = omega;
  m.hard_limit_alpha = alpha;
  return m;  // gains: iss.config gives every mode att_kp 4, att_ki 0.002, omega_kd 3.2, pos_kp 0.6, ...
}

}  // namespace

const std::vector<FlightModeSpec>& IssFlightModes() {
  static const std::vector<FlightModeSpec> modes = {
      Mode("off", false, 0, 0.0, 0.1, 0.1745, 1.0, 1.0, 3.1415, 0.175),
      Mode("nominal", true, 2, 0.25, 0.2, 0.3491, 0.2, 0.0175, 0.1745, 0.1745),
      Mode("difficult", true, 3, 0.25, 0.2, 0.3490, 0.4, 0.02, 0.5236, 0.25),
      Mode("quiet", true, 1, 0.25, 0.1, 0.1745, 0.02, 0.002, 0.0174, 0.0174),
      Mode("precision", true, 3, 0.25, 0.1, 0.1745, 0.02, 0.01, 0.1745, 0.1745)};
  return modes;
}

const FlightModeSpec* FindFlightMode(const std::string& name) {
  for (const FlightModeSpec& m : IssFlightModes()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::string FlightModeNames() {
  std::string out;
  for (const FlightModeSpec& m : IssFlightModes()) out += (out.empty() ? "" : ", ") + m.name;
  return out;
}

}  // namespace rattle
