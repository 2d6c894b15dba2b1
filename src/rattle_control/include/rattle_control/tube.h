#pragma once
// The robust tube for the current mass estimate (paper eqs. 6-8): ancillary LQR gain K per axis,
// disturbance box W (eq. 8), invariant set Z (Rakovic), and the constraints tightened by Z.

#include <array>

#include "rattle_control/mrpi.h"
#include "rattle_control/tube_model.h"

namespace rattle_control {

struct TubeSettings {
  double q_pos = 50.0;          // LQR state weight on position error
  double q_vel = 5.0;           // LQR state weight on velocity error
  double r = 0.1;               // LQR input weight
  double sample_time = 0.016;   // ancillary control period [s] (62.5 Hz)
  double force_noise = 0.002;   // unmodelled force disturbance bound per axis [N]
  double force_max = 0.15;      // force the controller may apply per axis [N]
  MrpiSettings mrpi;
};

struct Tube {
  bool ok = false;
  double mass = 0.0;
  double mass_sigma = 0.0;
  Eigen::RowVector2d k = Eigen::RowVector2d::Zero();  // same gain on every axis: u = k [p_err, v_err]
  Vec2 w_max = Vec2::Zero();                           // W half-widths per axis
  MrpiResult mrpi;                                     // Z per axis (identical axes)
  Vec2 z_max = Vec2::Zero();                           // Z half-widths: position, velocity
  double u_tightened = 0.0;                            // nominal force bound per axis: force_max - max |K z|
};

// Designs the tube for mass estimate `mass` with standard deviation `sigma`.
Tube DesignTube(double mass, double sigma, const TubeSettings& settings);

}  // namespace rattle_control
