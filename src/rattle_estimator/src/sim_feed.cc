#include "rattle_estimator/sim_feed.h"

#include <cmath>

namespace rattle_estimator {

void RunSimFeed(astrobee_sim_lite::Simulator* sim, const astrobee_sim_lite::WrenchProfile& profile, double t_end,
                const SimFeedSink& sink) {
  const auto& scenario = sim->scenario();
  const int steps_per_publish = static_cast<int>(std::lround(scenario.sim.rate / scenario.sim.publish_rate));
  const int steps_per_command = steps_per_publish;  // commands at the publish rate, as the controller sends them
  Vec6 variance;
  variance << Eigen::Vector3d::Constant(std::pow(scenario.noise.measurement(1), 2)),
      Eigen::Vector3d::Constant(std::pow(scenario.noise.measurement(3), 2));
  std::uint64_t step = 0;
  while (sim->time() < t_end - 1e-9) {
    if (step % steps_per_command == 0) sim->SetCommand(profile.At(sim->time()));
    const rattle::Input before = sim->applied_wrench();
    sim->Step();
    ++step;
    const double t = sim->time();
    if (step % steps_per_publish == 0) {
      const astrobee_sim_lite::NavMeasurement nav = sim->MeasureNav();
      Measurement m;
      m.t = t;
      m.velocity = nav.velocity;
      m.omega = nav.omega;
      m.orientation = nav.orientation;
      m.variance = variance;
      if (sink.on_measurement) sink.on_measurement(m);
      if (sink.on_wrench) sink.on_wrench({t - sim->dt(), sim->applied_wrench()});
    } else if (sim->applied_wrench() != before && sink.on_wrench) {
      sink.on_wrench({t - sim->dt(), sim->applied_wrench()});
    }
  }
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
