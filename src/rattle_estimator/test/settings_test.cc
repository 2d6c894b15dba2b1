// The estimator node's settings go through the one loader: the shipped config, the scenario, and
// every key a misspelt or mistyped parameter could hit.
#include "rattle_estimator/settings.h"

#include <gtest/gtest.h>

namespace rattle_estimator {
namespace {

const std::string kScenario = RATTLE_ESTIMATOR_DIR "/test/data/estimator_test.yaml";

YAML::Node ShippedConfig() {
  YAML::Node n = YAML::LoadFile(RATTLE_ESTIMATOR_DIR "/config/estimator.yaml");
  return n.IsNull() ? YAML::Node(YAML::NodeType::Map) : n;
}

TEST(EstimatorNodeSettings, ShippedConfigLoads) {
  YAML::Node params = ShippedConfig();
  params["scenario"] = kScenario;
  const EstimatorNodeSettings s = LoadEstimatorNodeSettings(params);
  const EstimatorSettings from_scenario = SettingsFromScenario(rattle::LoadScenarioFile(kScenario));
  EXPECT_EQ(s.estimator.prior_theta, from_scenario.prior_theta);
  EXPECT_DOUBLE_EQ(s.estimator.accel_noise_psd, from_scenario.accel_noise_psd);
  EXPECT_DOUBLE_EQ(s.publish_rate, 20.0);
}

TEST(EstimatorNodeSettings, TheScenariosAirDragIsTheModels) {
  rattle::Scenario scenario = rattle::LoadScenarioFile(kScenario);
  scenario.sim.drag_coefficient = 0.0;  // an ideal world (the estimator tests')
  EXPECT_EQ(SettingsFromScenario(scenario).drag_coefficient, 0.0);
  scenario.sim.drag_coefficient = 0.2;
  EXPECT_DOUBLE_EQ(SettingsFromScenario(scenario).drag_coefficient, 0.2);
}

TEST(EstimatorNodeSettings, ParametersOverrideTheScenario) {
  const EstimatorNodeSettings s = LoadEstimatorNodeSettings(
      YAML::Load("{scenario: " + kScenario + ", prior_theta: [12, 0.2, 0.2, 0.2], change_window: 50}"));
  EXPECT_DOUBLE_EQ(s.estimator.prior_theta(0), 12.0);
  EXPECT_EQ(s.estimator.change_window, 50);
}

std::string ErrorKey(const std::string& yaml) {
  try {
    LoadEstimatorNodeSettings(YAML::Load(yaml), "/estimator/");
  } catch (const rattle::SettingsError& e) {
    return e.key();
  }
  return "";
}

TEST(EstimatorNodeSettings, BadParametersAreNamed) {
  EXPECT_EQ(ErrorKey("{theta_randomwalk: 1e-10}"), "/estimator/theta_randomwalk");
  EXPECT_EQ(ErrorKey("{change_window: 12.5}"), "/estimator/change_window");
  EXPECT_EQ(ErrorKey("{publish_rate: 0}"), "/estimator/publish_rate");
  EXPECT_EQ(ErrorKey("{prior_sigma: [1, 2, 3]}"), "/estimator/prior_sigma");
  EXPECT_EQ(ErrorKey("{buffer_size: 2}"), "/estimator/buffer_size");
  EXPECT_EQ(ErrorKey("{prior_theta: [10, 0.1, 0.1, 0.5]}"), "/estimator/prior_theta");  // triangle inequality
  EXPECT_EQ(ErrorKey("{scenario: /nonexistent.yaml}"), "<file>");
}

}  // namespace
}  // namespace rattle_estimator
