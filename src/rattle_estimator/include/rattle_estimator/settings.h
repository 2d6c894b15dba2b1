#pragma once
// Settings of the online parameter estimator, with the shipped, tuned values as defaults. The
// scenario gives the prior and the noise (SettingsFromScenario); every field is a key of the table
// that LoadEstimatorNodeSettings reads from a YAML file or the node's ROS parameters.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>

#include "rattle_core/rigid_body_model.h"
#include "rattle_core/scenario.h"
#include "rattle_core/settings_table.h"

namespace rattle_estimator {

using rattle::SettingsError;

struct EstimatorSettings {
  rattle::Theta prior_theta = rattle::Theta(15.0, 0.1, 0.1, 0.1);           // theta_0 [kg, kg m^2]
  rattle::Theta prior_sigma = rattle::Theta(3.87, 0.0707, 0.0707, 0.0707);  // sqrt(diag P_0)
  // Centre of mass in the body frame [m]: FSW's configured one (the scenario's fsw.inertia, i.e. what the
  // choreographer publishes on mob/inertia), replaced by every mob/inertia the node receives. Never the truth.
  Eigen::Vector3d com_offset = Eigen::Vector3d::Zero();

  double sigma_velocity = 0.0005;  // gnc/ekf velocity noise [m/s] (<= 0: use the message's cov_diag)
  double sigma_omega = 0.0005;     // gnc/ekf rate noise [rad/s] (<= 0: use 1e-3)
  // Process noise. The disturbance is a force and a torque, so its effect on v_dot and omega_dot is
  // scaled by the current estimate (m_hat, the smallest I_hat) at every propagation step; the
  // accel/alpha densities are a floor on top (model error not scaled by theta).
  double force_noise_psd = 0.0;    // disturbance force [N^2 s]
  double torque_noise_psd = 0.0;   // disturbance torque [(N m)^2 s]
  double accel_noise_psd = 2e-10;  // floor on v_dot [(m/s^2)^2 s]
  double alpha_noise_psd = 5e-9;   // floor on omega_dot [(rad/s^2)^2 s]
  // The measured attitude rotates the body force into the world frame: an attitude error delta
  // gives a world force error |F| delta. Its density [rad^2 s] (white noise sigma^2 / rate, plus a bias
  // of sigma_b and correlation time T as 2 sigma_b^2 T) scales (|F| / m_hat)^2 into v_dot noise.
  double attitude_error_psd = 0.0;
  // ... and its slow part, estimated as a state (ParamEkf's delta): gnc/ekf's attitude bias, stationary
  // sigma per axis [rad] and correlation time [s] (the simulator's nav.attitude_bias and
  // nav.bias_time_constant; 0.5 deg and 30 s, as the `nav:` defaults). 0: no bias state.
  double attitude_bias_sigma = 0.0087;
  double attitude_bias_time = 30.0;
  // Air drag the model includes, F = -k |v| v (world frame) [N s^2/m^2]: Astrobee's nominal rho Cd A / 2
  // (ISS air 1.2 kg/m^3, Cd 1.05, 0.32 m face); with a scenario, its world's sim.drag_coefficient
  // (SettingsFromScenario: the simulator's air is the module's, as the noise levels are). The relative error
  // drag_uncertainty enters as process noise (ProcessNoise).
  double drag_coefficient = 0.0645;
  double drag_uncertainty = 0.3;
  double theta_random_walk = 2e-12;  // random walk of theta [units^2 / s] (rattle_estimator/README.md, "Tuning notes")
  // The error of FSW's centre of mass (com_offset, mob/inertia's), estimated as a state (ParamEkf's dc):
  // its prior sigma per axis [m] (the range a user may meet without a payload: a battery swap, FSW's
  // configuration of another robot; 0: the belief is taken as exact), the sigma it is raised to on a model
  // change (a payload's own offset: 2 kg held 0.2 m out moves a 10 kg robot's by 3.3 cm), and a random walk.
  double com_error_sigma = 0.005;
  double com_error_after_change = 0.03;
  double com_random_walk = 0.0;  // [m^2 / s]
  // dc's second-order product with the inertias as noise correlated over this [s] (ParamEkf::Predict): the
  // time the factors stay unlearned (the inertias take 20-40 s of excitation). Seeds 3001-3020: 20 s, 4.39.
  double com_product_correlation = 20.0;
  // dc learns from every innovation once each inertia's sigma_i / theta_i is below this (before, from the
  // velocity's kinematics alone: ParamEkf::ComLearning).
  double com_learn_after = 0.05;
  double max_substep = 0.02;  // longest propagation sub-step [s]

  // What the PMCs blow against what the inverse FAM says (FSW's FAM's model: instantaneous nozzles). The
  // defaults are the PMCs of FSW's own simulator (nasa/astrobee gnc/pmc/src/pmc_sim.cc: each servo a PID
  // and a DC motor through a geared backlash, 63 % of a step at 64 ms), fitted to its blower's wrench: the
  // applied wrench delayed by actuator_delay and low-passed with actuator_time_constant (a 62.5 Hz
  // stream: 0.032 s and 0.024 s took the residual force from 6.2e-3 to 1.5e-3 N rms in iss_fsw_sim), and the
  // rest as white noise of these densities (its measured ones: force 2.5e-7 to 9.2e-7 N^2 s, torque 2e-9
  // to 1e-8 (N m)^2 s). 0 for a world that blows the FAM's model (SettingsFromScenario, `actuator: fam`).
  double actuator_delay = 0.032;          // [s]
  double actuator_time_constant = 0.024;  // [s]
  double actuator_force_psd = 1e-6;       // [N^2 s]
  double actuator_torque_psd = 1e-8;      // [(N m)^2 s]
  // Thrust-scale calibration (thrust_calibration.h): true when the robot starts as FSW's configuration
  // knows it, so that mob/inertia's mass (known to known_mass_sigma, relative) calibrates what the PMCs
  // blow against the FAM's model until the first model change; k is then frozen at its value from
  // calibration_lookback before the detection. false (the default: the paper's protocol, the mass unknown
  // from the start): the parameters are relative to the FAM's thrust model.
  bool thrust_calibration = false;
  double known_mass_sigma = 0.005;
  double calibration_lookback = 20.0;  // [s] (a drift can be seen that late after the change began)

  // Process a measurement at t once a wrench stamped after t - wrench_wait arrived [s]. 0: after t, which
  // makes the result independent of arrival order (with 4 ms, a replay of a run with gnc/ekf's latency
  // on differed from the live estimate by 6e-4: same-stamp wrenches were taken or refused by arrival).
  double wrench_wait = 0.0;
  double max_latency = 2.0;       // ... or once a measurement this much newer arrived [s]
  double max_age = 3.0;           // samples older than newest - max_age are stale [s]
  std::size_t buffer_size = 256;  // pending samples kept per stream

  bool detect_model_change = true;  // re-inflate the covariance on a sudden model change
  int change_window = 125;          // innovations in the sliding test window (2 s at 62.5 Hz)
  // chi-square(1) threshold on a window mean of any tested component: 60 fired without a change in 1
  // of 20 ISS runs (200 did not); a 4 kg grasp gives ~1e4.
  double change_threshold = 200.0;
  double change_converged = 0.01;  // testing starts once every sigma_i / theta_i is below this ...
  double change_settle = 5.0;      // ... continuously for this long [s] (EKF transients decay first)
  double change_holdoff = 5.0;     // [s] after a detection before the next test
  // The drift test (ParamEstimator::TestDrift): every drift_period / 10, a parameter learned to
  // change_converged that moved over the last drift_period [s] (0: off) by more than sqrt(drift_threshold) x
  // the standard deviation of the information gained meanwhile is a model change.
  double drift_period = 10.0;
  double drift_threshold = 36.0;
  double change_coupling_offset = 0.02;  // a CoM offset above this [m] tests the mass only with the inertias learned
  double min_mass = 0.1;                 // feasibility floor [kg]

  // Throws SettingsError naming the first bad field.
  void Validate() const;
};

// The keys of EstimatorSettings (its field names) bound to `s`, with their ranges.
void DescribeEstimatorSettings(EstimatorSettings* s, rattle::SettingsTable* table);

// The estimator nodelet's settings: the estimator's, plus the node's own.
struct EstimatorNodeSettings {
  std::string scenario;        // scenario file: prior and noise (empty: EstimatorSettings' defaults)
  double publish_rate = 20.0;  // rattle/param_est and mob/inertia_est [Hz of stamp time]
  double period = 0.016;       // a navigation update (62.5 Hz) must be processed within this [s]
  // What rattle/applied_wrench's torque is about: "com" (the FSW bridge's inverse FAM, about the centre
  // of mass) or "origin" (the body origin, as the simulator's ground truth sim/applied_wrench).
  std::string wrench_reference = "com";
  double starve_timeout = 2.0;  // an input silent this long after its first message is a fault [s]
  EstimatorSettings estimator;
};

// `params` (a mapping: a config file or the node's private ROS parameters) over the scenario's
// settings over the defaults. `prefix` is put before keys in errors. Throws SettingsError.
EstimatorNodeSettings LoadEstimatorNodeSettings(const YAML::Node& params, const std::string& prefix = "");

// Settings matching a scenario: prior from robot.estimate, the centre of mass FSW is configured with
// (fsw.inertia, as mob/inertia carries it; not robot.truth), noise from noise.* (uniform disturbance of
// bound b resampled every sim step -> white force/torque density b^2/3 * dt) and the navigation
// attitude error from noise.measurement and nav.attitude_bias.
EstimatorSettings SettingsFromScenario(const rattle::Scenario& scenario);

}  // namespace rattle_estimator
