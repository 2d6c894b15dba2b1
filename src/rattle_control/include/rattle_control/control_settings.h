#pragma once
// The control nodelet's settings: the tube MPC's (ControllerSettings) with the scenario's bounds,
// disturbance and torque limits, plus the node's own; loaded from one mapping (a config file or the
// node's private ROS parameters) over the scenario over the defaults. ROS-free.

#include <yaml-cpp/yaml.h>

#include <string>

#include "rattle_control/controller.h"
#include "rattle_core/rigid_body_model.h"
#include "rattle_core/settings_table.h"

namespace rattle_control {

using rattle::SettingsError;

struct ControlNodeSettings {
  std::string scenario;  // scenario file (empty: defaults, and no model until mob/inertia)
  ControllerSettings controller;
  double rate = 62.5;         // ancillary control rate [Hz] (= 1 / tube.sample_time)
  double mrpi_period = 0.05;  // a tube redesign must finish before the next estimate (20 Hz) [s]
  // Command gnc/ctl/command only while the FSW bridge's rattle/fsw/handover says RATTLE is in control
  // (on the robot FSW's own controller commands the FAM otherwise). false: command from the start
  // (tests of the controller alone, with no FSW below it).
  bool wait_for_handover = true;
  // gnc/ekf's age when it is published [s]: a command computed from it acts from stamp + this (the
  // scenario's nav.latency; on the robot one IMU step).
  double state_latency = 0.0;
  // The scenario's prior, used until the estimator speaks (mass 0: none).
  double prior_mass = 0.0;  // [kg]
  double prior_mass_sigma = 0.0;
  Eigen::Vector3d prior_inertia = rattle::InertialParams().inertia;  // [kg m^2]
};

// Keys: scenario, q_pos, q_vel, r (LQR and nominal MPC weights alike; r the stiffest ancillary gain), r_max,
// gain_candidates, z_tolerance (the ancillary gain chosen in [r, r_max], tube.h), force_max, epsilon (mRPI),
// force_error, confidence, nominal_margin (the tube), reinit_factor, reinit_ticks (excursions),
// mpc_period, plan_timeout, state_timeout, speed_limit, rate, mrpi_period, wait_for_handover. The
// scenario gives the bounds, the disturbance, gnc/ekf's error (noise.measurement, nav:) and drag.
// Throws SettingsError.
ControlNodeSettings LoadControlNodeSettings(const YAML::Node& params, const std::string& prefix = "");

}  // namespace rattle_control
