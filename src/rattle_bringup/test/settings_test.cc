// Every shipped config file and scenario goes through the loaders the nodes run (no master): what is
// tested and benchmarked is what flies.
#include "rattle_estimator/settings.h"

#include <dirent.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rattle_control/control_settings.h"
#include "rattle_core/scenario.h"
#include "rattle_planner/node_settings.h"

namespace {

std::vector<std::string> Scenarios() {
  std::vector<std::string> out;
  const std::string dir = RATTLE_BRINGUP_DIR "/scenarios";
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string name = e->d_name;
      if (name.size() > 5 && name.substr(name.size() - 5) == ".yaml") out.push_back(dir + "/" + name);
    }
    closedir(d);
  }
  return out;
}

// A shipped config file with the scenario key the launch files add.
YAML::Node Config(const std::string& path, const std::string& scenario) {
  YAML::Node n = YAML::LoadFile(path);
  if (n.IsNull()) n = YAML::Node(YAML::NodeType::Map);
  n["scenario"] = scenario;
  return n;
}

TEST(ShippedSettings, EveryScenarioAndConfigLoads) {
  const auto scenarios = Scenarios();
  ASSERT_GE(scenarios.size(), 3u);
  for (const std::string& sc : scenarios) {
    SCOPED_TRACE(sc);
    EXPECT_NO_THROW(rattle::LoadScenarioFile(sc));
    EXPECT_NO_THROW(rattle_estimator::LoadEstimatorNodeSettings(Config(RATTLE_ESTIMATOR_CONFIG "/estimator.yaml", sc)));
    EXPECT_NO_THROW(
        rattle_planner::LoadGlobalPlannerNodeSettings(Config(RATTLE_PLANNER_CONFIG "/global_planner.yaml", sc)));
    EXPECT_NO_THROW(
        rattle_planner::LoadLocalPlannerNodeSettings(Config(RATTLE_PLANNER_CONFIG "/local_planner.yaml", sc)));
    EXPECT_NO_THROW(rattle_planner::LoadCoordinatorNodeSettings(YAML::Load("{scenario: " + sc + "}")));
    EXPECT_NO_THROW(rattle_control::LoadControlNodeSettings(YAML::Load("{scenario: " + sc + "}")));
  }
}

// The deployed local planner is the tuned one: the defaults, with the scenario's robot and noise.
TEST(ShippedSettings, DeployedLocalPlannerIsTheTunedOne) {
  const std::string sc = RATTLE_BRINGUP_DIR "/scenarios/iss_default.yaml";
  const auto s = rattle_planner::LoadLocalPlannerNodeSettings(Config(RATTLE_PLANNER_CONFIG "/local_planner.yaml", sc));
  EXPECT_DOUBLE_EQ(s.planner.measurement_rate, rattle_planner::LocalPlannerSettings().measurement_rate);
  EXPECT_DOUBLE_EQ(s.planner.measurement_rate, 1.0);
  EXPECT_EQ(s.weights.gamma0, rattle::InfoWeightSettings().gamma0);
  EXPECT_DOUBLE_EQ(s.weights.beta, rattle::InfoWeightSettings().beta);
  EXPECT_FALSE(s.info_on_final_horizon);
  EXPECT_DOUBLE_EQ(s.plan_lead, 3.0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
