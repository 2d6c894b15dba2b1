#include "rattle_estimator/settings.h"

#include <algorithm>
#include <cmath>

#include "rattle_core/scenario.h"

namespace rattle_estimator {
namespace {

void RequirePositive(double v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v)) throw SettingsError(std::string(name) + " must be a finite number > 0");
}

void RequireNonNegative(double v, const char* name) {
  if (!(v >= 0.0) || !std::isfinite(v)) throw SettingsError(std::string(name) + " must be a finite number >= 0");
}

}  // namespace

void EstimatorSettings::Validate() const {
  for (int i = 0; i < 4; ++i) {
    RequirePositive(prior_theta(i), "prior_theta");
    RequirePositive(prior_sigma(i), "prior_sigma");
  }
  if (!rattle::InertiaFeasible(prior_theta.tail<3>())) {
    throw SettingsError("prior_theta inertias violate the triangle inequality (the prior is the reset target)");
  }
  if (!com_offset.allFinite()) throw SettingsError("com_offset must be finite");
  if (!std::isfinite(sigma_velocity)) throw SettingsError("sigma_velocity must be finite");
  if (!std::isfinite(sigma_omega)) throw SettingsError("sigma_omega must be finite");
  RequirePositive(accel_noise_psd, "accel_noise_psd");
  RequirePositive(alpha_noise_psd, "alpha_noise_psd");
  RequireNonNegative(theta_random_walk, "theta_random_walk");
  RequirePositive(max_substep, "max_substep");
  RequireNonNegative(wrench_wait, "wrench_wait");
  RequirePositive(max_latency, "max_latency");
  RequirePositive(max_age, "max_age");
  if (buffer_size < 8) throw SettingsError("buffer_size must be >= 8");
  if (change_window < 4) throw SettingsError("change_window must be >= 4");
  RequirePositive(change_threshold, "change_threshold");
  RequirePositive(change_converged, "change_converged");
  RequireNonNegative(change_holdoff, "change_holdoff");
  RequireNonNegative(change_settle, "change_settle");
  RequirePositive(min_mass, "min_mass");
}

EstimatorSettings SettingsFromScenario(const rattle::Scenario& scenario) {
  EstimatorSettings s;
  s.prior_theta = scenario.robot.estimate;
  s.prior_sigma = scenario.robot.sigma;
  s.com_offset = scenario.robot.truth.com_offset;
  s.sigma_velocity = std::max(scenario.noise.measurement(1), 1e-5);
  s.sigma_omega = std::max(scenario.noise.measurement(3), 1e-5);
  // Uniform disturbance of bound b resampled every sim step: white with density b^2 / 3 * dt,
  // scaled by the prior's mass and smallest inertia (floored to stay positive).
  const double dt = 1.0 / scenario.sim.rate;
  const double f = scenario.noise.process.head<3>().maxCoeff();
  const double tau = scenario.noise.process.tail<3>().maxCoeff();
  s.accel_noise_psd = std::max(f * f / 3.0 * dt / std::pow(scenario.robot.estimate(0), 2), 1e-14);
  s.alpha_noise_psd = std::max(tau * tau / 3.0 * dt / std::pow(scenario.robot.estimate.tail<3>().minCoeff(), 2), 1e-14);
  return s;
}

}  // namespace rattle_estimator
