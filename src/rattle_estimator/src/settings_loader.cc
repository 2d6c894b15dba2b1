#include "rattle_estimator/settings_loader.h"

#include <string>
#include <vector>

namespace rattle_estimator {
namespace {

template <int N>
void OverrideVector(const ros::NodeHandle& pnh, const std::string& name, Eigen::Matrix<double, N, 1>* v) {
  std::vector<double> values;
  if (!pnh.getParam(name, values)) return;
  if (values.size() != static_cast<std::size_t>(N)) {
    throw SettingsError("~" + name + " must be a list of " + std::to_string(N) + " numbers");
  }
  for (int i = 0; i < N; ++i) (*v)(i) = values[i];
}

void Override(const ros::NodeHandle& pnh, const std::string& name, double* v) { pnh.getParam(name, *v); }

}  // namespace

EstimatorSettings LoadSettings(const ros::NodeHandle& pnh) {
  EstimatorSettings s;
  std::string scenario_path;
  if (pnh.getParam("scenario", scenario_path) && !scenario_path.empty()) {
    s = SettingsFromScenario(rattle::LoadScenarioFile(scenario_path));
  }
  OverrideVector<4>(pnh, "prior_theta", &s.prior_theta);
  OverrideVector<4>(pnh, "prior_sigma", &s.prior_sigma);
  OverrideVector<3>(pnh, "com_offset", &s.com_offset);
  Override(pnh, "sigma_velocity", &s.sigma_velocity);
  Override(pnh, "sigma_omega", &s.sigma_omega);
  Override(pnh, "accel_noise_psd", &s.accel_noise_psd);
  Override(pnh, "alpha_noise_psd", &s.alpha_noise_psd);
  Override(pnh, "theta_random_walk", &s.theta_random_walk);
  Override(pnh, "max_substep", &s.max_substep);
  Override(pnh, "wrench_wait", &s.wrench_wait);
  Override(pnh, "max_latency", &s.max_latency);
  Override(pnh, "max_age", &s.max_age);
  int buffer = static_cast<int>(s.buffer_size);
  pnh.getParam("buffer_size", buffer);
  if (buffer < 0) throw SettingsError("~buffer_size must be >= 8");
  s.buffer_size = static_cast<std::size_t>(buffer);
  pnh.getParam("detect_model_change", s.detect_model_change);
  pnh.getParam("change_window", s.change_window);
  Override(pnh, "change_threshold", &s.change_threshold);
  Override(pnh, "change_converged", &s.change_converged);
  Override(pnh, "change_settle", &s.change_settle);
  Override(pnh, "change_holdoff", &s.change_holdoff);
  Override(pnh, "min_mass", &s.min_mass);
  s.Validate();
  return s;
}

}  // namespace rattle_estimator
