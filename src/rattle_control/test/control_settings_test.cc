// The control node's settings: the scenario sets bounds, disturbance and limits; a bad key is named.
#include "rattle_control/control_settings.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rattle_control {
namespace {

const std::string kScenario = RATTLE_CONTROL_DIR "/test/control_test.yaml";

TEST(ControlNodeSettings, ScenarioAndParameters) {
  const rattle::Scenario sc = rattle::LoadScenarioFile(kScenario);
  const ControlNodeSettings s = LoadControlNodeSettings(YAML::Load("{scenario: " + kScenario + ", rate: 50}"));
  EXPECT_EQ(s.controller.bounds.min, sc.bounds.min);
  EXPECT_DOUBLE_EQ(s.controller.tube.force_noise, std::sqrt(3.0) * sc.noise.process.head<3>().maxCoeff());
  EXPECT_DOUBLE_EQ(s.prior_mass, sc.robot.estimate(0));
  EXPECT_DOUBLE_EQ(s.controller.tube.sample_time, 0.02);
  EXPECT_DOUBLE_EQ(s.controller.mpc.q_pos, s.controller.tube.q_pos);
}

TEST(ControlNodeSettings, TheTubeNeverPlansOnMoreForceThanTheFamDelivers) {
  // On the FAM actuator the scenario's force box is the FAM's achievable one (0.066 N along y at nominal).
  const std::string fam = RATTLE_CONTROL_DIR "/test/control_fam_test.yaml";
  const rattle::Scenario sc = rattle::LoadScenarioFile(fam);
  const ControlNodeSettings s = LoadControlNodeSettings(YAML::Load("{scenario: " + fam + "}"));
  EXPECT_LE(s.controller.tube.force_max, sc.robot.force_limit.minCoeff());
  EXPECT_LT(s.controller.tube.force_max, 0.1);
  EXPECT_EQ(s.controller.attitude.torque_limit, sc.robot.torque_limit);
  // With the ideal actuator's larger box the configured force_max stands.
  EXPECT_DOUBLE_EQ(
      LoadControlNodeSettings(YAML::Load("{scenario: " + kScenario + ", force_max: 0.2}")).controller.tube.force_max,
      0.2);
}

TEST(ControlNodeSettings, BadParametersAreNamed) {
  auto key = [](const std::string& yaml) -> std::string {
    try {
      LoadControlNodeSettings(YAML::Load(yaml), "/control/");
    } catch (const rattle::SettingsError& e) {
      return e.key();
    }
    return "";
  };
  EXPECT_EQ(key("{qpos: 50}"), "/control/qpos");
  EXPECT_EQ(key("{rate: -1}"), "/control/rate");
  EXPECT_EQ(key("{epsilon: fine}"), "/control/epsilon");
  EXPECT_EQ(key("{}"), "");
}

}  // namespace
}  // namespace rattle_control
