#include "rattle_control/control_settings.h"

#include <algorithm>
#include <cmath>

#include "rattle_core/scenario.h"

namespace rattle_control {

ControlNodeSettings LoadControlNodeSettings(const YAML::Node& params, const std::string& prefix) {
  using rattle::Range;
  ControlNodeSettings s;
  ControllerSettings& c = s.controller;
  double actuator_force_limit = INFINITY;  // the scenario's per-axis force box (the FAM's achievable one)
  rattle::SettingsTable table(prefix);
  table.Add("scenario", &s.scenario);
  if (table.ApplyKey(params, "scenario") && !s.scenario.empty()) {
    const rattle::Scenario sc = rattle::LoadScenarioFile(s.scenario);
    c.bounds = sc.bounds;
    // A body-frame disturbance box rotated into world axes.
    c.tube.force_noise = std::sqrt(3.0) * sc.noise.process.head<3>().maxCoeff();
    // gnc/ekf's error: white noise (noise.measurement), the slow bias and the latency (nav:).
    c.tube.nav.sigma_position = sc.noise.measurement(0);
    c.tube.nav.sigma_velocity = sc.noise.measurement(1);
    c.tube.nav.position_bias = sc.nav.position_bias;
    c.tube.nav.bias_time_constant = sc.nav.bias_time_constant;
    c.tube.nav.latency = sc.nav.latency;
    s.state_latency = sc.nav.latency;
    // Drag at the speed limit (the controller does not model it), per axis.
    c.tube.force_error = sc.sim.drag_coefficient * c.speed_limit * c.speed_limit;
    c.attitude.torque_limit = sc.robot.torque_limit;
    actuator_force_limit = sc.robot.force_limit.minCoeff();
    s.prior_mass = sc.robot.estimate(0);
    s.prior_mass_sigma = sc.robot.sigma(0);
    s.prior_inertia = sc.robot.estimate.tail<3>();
  }
  table.Add("q_pos", &c.tube.q_pos, Range::Positive());
  table.Add("q_vel", &c.tube.q_vel, Range::Positive());
  table.Add("r", &c.tube.r, Range::Positive());
  table.Add("r_max", &c.tube.r_max, Range::Positive());
  table.Add("gain_candidates", &c.tube.gain_candidates, Range::Between(1, 16));
  table.Add("z_tolerance", &c.tube.z_tolerance, Range::NonNegative());
  table.Add("force_max", &c.tube.force_max, Range::Positive());
  table.Add("epsilon", &c.tube.mrpi.epsilon, Range::Positive());
  table.Add("force_error", &c.tube.force_error, Range::NonNegative());
  table.Add("confidence", &c.tube.confidence, Range::Positive());
  table.Add("bias_exceedance_hours", &c.tube.bias_exceedance_hours, Range::Positive());
  table.Add("nominal_margin", &c.tube.nominal_margin, Range::Between(0.0, 0.9));
  table.Add("reinit_factor", &c.reinit_factor, Range::AtLeast(1.0));
  table.Add("reinit_ticks", &c.reinit_ticks, Range::AtLeast(1));
  table.Add("mpc_period", &c.mpc_period, Range::Positive());
  table.Add("force_reference", &c.force_reference);
  table.Add("plan_timeout", &c.plan_timeout, Range::Positive());
  table.Add("state_timeout", &c.state_timeout, Range::Positive());
  table.Add("speed_limit", &c.speed_limit, Range::Positive());
  table.Add("rate", &s.rate, Range::Positive());
  table.Add("mrpi_period", &s.mrpi_period, Range::Positive());
  table.Add("wait_for_handover", &s.wait_for_handover);
  table.Add("state_latency", &s.state_latency, Range::Between(0.0, 1.0));
  table.Load(params);
  // The tube never plans on more force than the actuator can deliver on every axis.
  c.tube.force_max = std::min(c.tube.force_max, actuator_force_limit);
  c.tube.sample_time = 1.0 / s.rate;
  c.tube.speed_limit = c.speed_limit;
  // The nominal MPC weighs the errors as the ancillary LQR does.
  c.mpc.q_pos = c.tube.q_pos;
  c.mpc.q_vel = c.tube.q_vel;
  c.mpc.r = c.tube.r;
  return s;
}

}  // namespace rattle_control
