#include "rattle_estimator/settings.h"

#include <algorithm>
#include <cmath>

namespace rattle_estimator {

using rattle::Range;

void DescribeEstimatorSettings(EstimatorSettings* s, rattle::SettingsTable* t) {
  t->Add("prior_theta", &s->prior_theta, Range::Positive());
  t->Add("prior_sigma", &s->prior_sigma, Range::Positive());
  t->Add("com_offset", &s->com_offset);
  t->Add("sigma_velocity", &s->sigma_velocity);
  t->Add("sigma_omega", &s->sigma_omega);
  t->Add("force_noise_psd", &s->force_noise_psd, Range::NonNegative());
  t->Add("torque_noise_psd", &s->torque_noise_psd, Range::NonNegative());
  t->Add("accel_noise_psd", &s->accel_noise_psd, Range::NonNegative());
  t->Add("alpha_noise_psd", &s->alpha_noise_psd, Range::NonNegative());
  t->Add("attitude_error_psd", &s->attitude_error_psd, Range::NonNegative());
  t->Add("attitude_bias_sigma", &s->attitude_bias_sigma, Range::NonNegative());
  t->Add("attitude_bias_time", &s->attitude_bias_time, Range::Positive());
  t->Add("drag_coefficient", &s->drag_coefficient, Range::NonNegative());
  t->Add("drag_uncertainty", &s->drag_uncertainty, Range::NonNegative());
  t->Add("theta_random_walk", &s->theta_random_walk, Range::NonNegative());
  t->Add("com_error_sigma", &s->com_error_sigma, Range::NonNegative());
  t->Add("com_error_after_change", &s->com_error_after_change, Range::NonNegative());
  t->Add("com_random_walk", &s->com_random_walk, Range::NonNegative());
  t->Add("com_product_correlation", &s->com_product_correlation, Range::NonNegative());
  t->Add("com_learn_after", &s->com_learn_after, Range::Positive());
  t->Add("max_substep", &s->max_substep, Range::Positive());
  t->Add("actuator_delay", &s->actuator_delay, Range::NonNegative());
  t->Add("actuator_time_constant", &s->actuator_time_constant, Range::NonNegative());
  t->Add("actuator_force_psd", &s->actuator_force_psd, Range::NonNegative());
  t->Add("actuator_torque_psd", &s->actuator_torque_psd, Range::NonNegative());
  t->Add("thrust_calibration", &s->thrust_calibration);
  t->Add("known_mass_sigma", &s->known_mass_sigma, Range::NonNegative());
  t->Add("calibration_lookback", &s->calibration_lookback, Range::NonNegative());
  t->Add("wrench_wait", &s->wrench_wait, Range::NonNegative());
  t->Add("max_latency", &s->max_latency, Range::Positive());
  t->Add("max_age", &s->max_age, Range::Positive());
  t->Add("buffer_size", &s->buffer_size, Range::AtLeast(8));
  t->Add("detect_model_change", &s->detect_model_change);
  t->Add("change_window", &s->change_window, Range::AtLeast(4));
  t->Add("change_threshold", &s->change_threshold, Range::Positive());
  t->Add("change_converged", &s->change_converged, Range::Positive());
  t->Add("change_settle", &s->change_settle, Range::NonNegative());
  t->Add("change_holdoff", &s->change_holdoff, Range::NonNegative());
  t->Add("drift_period", &s->drift_period, Range::NonNegative());
  t->Add("drift_threshold", &s->drift_threshold, Range::Positive());
  t->Add("change_coupling_offset", &s->change_coupling_offset, Range::NonNegative());
  t->Add("min_mass", &s->min_mass, Range::Positive());
}

void EstimatorSettings::Validate() const {
  rattle::ValidateRanges(*this, &DescribeEstimatorSettings);
  if (!rattle::InertiaFeasible(prior_theta.tail<3>())) {
    throw SettingsError("prior_theta", "the inertias violate the triangle inequality (the prior is the reset target)");
  }
}

EstimatorSettings SettingsFromScenario(const rattle::Scenario& scenario) {
  EstimatorSettings s;
  s.prior_theta = scenario.robot.estimate;
  s.prior_sigma = scenario.robot.sigma;
  s.com_offset = scenario.fsw.inertia.com_offset;
  s.sigma_velocity = std::max(scenario.noise.measurement(1), 1e-5);
  s.sigma_omega = std::max(scenario.noise.measurement(3), 1e-5);
  // Uniform disturbance of bound b resampled every sim step: white with density b^2 / 3 * dt (a force
  // and a torque; the estimator divides by its current estimate). The floors stay tiny.
  const double dt = 1.0 / scenario.sim.rate;
  const double f = scenario.noise.process.head<3>().maxCoeff();
  const double tau = scenario.noise.process.tail<3>().maxCoeff();
  s.force_noise_psd = f * f / 3.0 * dt;
  s.torque_noise_psd = tau * tau / 3.0 * dt;
  s.accel_noise_psd = 1e-14;
  s.alpha_noise_psd = 1e-14;
  // gnc/ekf's attitude: white noise at the publish rate as process noise; the slow bias as a state (as
  // white noise of its low-frequency density it biased every closed-loop mass estimate: param_ekf.h).
  const double sigma_att = scenario.noise.measurement(2);
  s.attitude_error_psd = sigma_att * sigma_att / scenario.sim.publish_rate;
  s.attitude_bias_sigma = scenario.nav.attitude_bias;
  s.attitude_bias_time = scenario.nav.bias_time_constant;
  s.thrust_calibration = scenario.rattle.thrust_calibration;
  // The world's air drag (its uncertainty stays drag_uncertainty's): a drag the model assumed but the world lacked
  // (0.0645 against an ideal world's 0) biased every relearnt mass by -0.15 % at 3 sigma.
  s.drag_coefficient = scenario.sim.drag_coefficient;
  // The PMCs' response: FSW's simulator's (the defaults) unless the world blows exactly the FAM's model.
  if (scenario.actuator != rattle::Actuator::kFswSim) {
    s.actuator_delay = s.actuator_time_constant = 0.0;
    s.actuator_force_psd = s.actuator_torque_psd = 0.0;
  }
  return s;
}

EstimatorNodeSettings LoadEstimatorNodeSettings(const YAML::Node& params, const std::string& prefix) {
  EstimatorNodeSettings s;
  rattle::SettingsTable table(prefix);
  table.Add("scenario", &s.scenario);
  table.Add("publish_rate", &s.publish_rate, Range::Positive());
  table.Add("period", &s.period, Range::Positive());
  table.Add("wrench_reference", &s.wrench_reference, {"com", "origin"});
  table.Add("starve_timeout", &s.starve_timeout, Range::Positive());
  DescribeEstimatorSettings(&s.estimator, &table);
  // The scenario first (it sets the baseline), then every key over it.
  if (table.ApplyKey(params, "scenario")) s.estimator = SettingsFromScenario(rattle::LoadScenarioFile(s.scenario));
  table.Load(params);
  table.ValidateWith([&s] { s.estimator.Validate(); });
  return s;
}

}  // namespace rattle_estimator
