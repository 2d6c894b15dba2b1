#pragma once
// Settings of the online parameter estimator, with documented defaults. Filled from the scenario
// (prior) and rosparam (noise, guards) by one validating loader; invalid values throw at start-up.

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "rattle_core/rigid_body_model.h"
#include "rattle_core/scenario.h"

namespace rattle_estimator {

// A bad estimator setting; the message names the parameter.
class SettingsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct EstimatorSettings {
  rattle::Theta prior_theta = rattle::Theta(15.0, 0.1, 0.1, 0.1);              // theta_0 [kg, kg m^2]
  rattle::Theta prior_sigma = rattle::Theta(3.87, 0.0707, 0.0707, 0.0707);     // sqrt(diag P_0)
  Eigen::Vector3d com_offset = Eigen::Vector3d::Zero();                         // known CoM offset [m]

  double sigma_velocity = 0.0005;      // gnc/ekf velocity noise [m/s] (<= 0: use the message's cov_diag)
  double sigma_omega = 0.0005;         // gnc/ekf rate noise [rad/s] (<= 0: use 1e-3)
  double accel_noise_psd = 2e-10;      // process noise on v_dot [(m/s^2)^2 s]
  double alpha_noise_psd = 5e-9;       // process noise on omega_dot [(rad/s^2)^2 s]
  double theta_random_walk = 1e-10;     // random walk of theta [units^2 / s]
  double max_substep = 0.02;           // longest propagation sub-step [s]

  double wrench_wait = 0.004;          // process a measurement once a wrench stamped >= t - this arrived [s]
  double max_latency = 2.0;            // ... or once a measurement this much newer arrived [s]
  double max_age = 3.0;                // samples older than newest - max_age are stale [s]
  std::size_t buffer_size = 256;       // pending samples kept per stream

  bool detect_model_change = true;     // re-inflate the covariance on a sudden model change
  int change_window = 125;              // innovations in the sliding test window (~1 s)
  double change_threshold = 200.0;     // chi-square(1) threshold on any tested component of the window sum
  double change_converged = 0.01;      // testing starts once every sigma_i / theta_i is below this ...
  double change_settle = 5.0;          // ... continuously for this long [s] (EKF transients decay first)
  double change_holdoff = 5.0;         // [s] after a detection before the next test
  double min_mass = 0.1;               // feasibility floor [kg]

  // Throws SettingsError naming the first bad field.
  void Validate() const;
};

// Settings matching a scenario: prior from robot.estimate, CoM offset from robot.truth, noise from
// noise.* (uniform disturbance of bound b resampled every sim step -> white density b^2/3 * dt,
// scaled by the prior mass and smallest prior inertia).
EstimatorSettings SettingsFromScenario(const rattle::Scenario& scenario);

}  // namespace rattle_estimator
