// The planner nodes' settings: the shipped configs load, parameters override the scenario, and every
// misspelt or mistyped key is an error naming it.
#include <gtest/gtest.h>

#include "rattle_planner/node_settings.h"

namespace rattle_planner {
namespace {

const std::string kScenario = RATTLE_PLANNER_DIR "/test/data/planner_core_test.yaml";

YAML::Node Params(const std::string& yaml) {
  YAML::Node n = YAML::Load(yaml);
  if (n.IsNull()) n = YAML::Node(YAML::NodeType::Map);
  n["scenario"] = kScenario;
  return n;
}

YAML::Node ShippedConfig(const std::string& name) {
  YAML::Node n = YAML::LoadFile(RATTLE_PLANNER_DIR "/config/" + name);
  if (n.IsNull()) n = YAML::Node(YAML::NodeType::Map);
  n["scenario"] = kScenario;
  return n;
}

template <typename Load>
std::string ErrorKey(Load load, const YAML::Node& params) {
  try {
    load(params, "/ns/node/");
  } catch (const rattle::SettingsError& e) {
    return e.key();
  }
  return "";
}

TEST(NodeSettings, ShippedConfigsLoadAndMatchTheDefaults) {
  const GlobalPlannerNodeSettings g = LoadGlobalPlannerNodeSettings(ShippedConfig("global_planner.yaml"));
  EXPECT_DOUBLE_EQ(g.planner.time_limit, GlobalPlannerSettings().time_limit);
  EXPECT_EQ(g.seed, 1);  // the scenario's
  const LocalPlannerNodeSettings l = LoadLocalPlannerNodeSettings(ShippedConfig("local_planner.yaml"));
  EXPECT_DOUBLE_EQ(l.planner.measurement_rate, 1.0);
  EXPECT_EQ(l.weights.gamma0, rattle::InfoWeightSettings().gamma0);
  EXPECT_TRUE(l.info_aware);
}

TEST(NodeSettings, ParametersOverrideTheScenario) {
  const LocalPlannerNodeSettings l =
      LoadLocalPlannerNodeSettings(Params("{info_aware: false, beta: 5, gamma0: [1, 2, 3, 4], measurement_rate: 62.5}"));
  EXPECT_FALSE(l.info_aware);
  EXPECT_DOUBLE_EQ(l.weights.beta, 5.0);
  EXPECT_DOUBLE_EQ(l.weights.gamma0(3), 4.0);
  EXPECT_DOUBLE_EQ(l.planner.measurement_rate, 62.5);
  const GlobalPlannerNodeSettings g = LoadGlobalPlannerNodeSettings(Params("{algorithm: sst, robot_radius: 0.3, seed: 7}"));
  EXPECT_EQ(g.planner.algorithm, GlobalAlgorithm::kSst);
  EXPECT_DOUBLE_EQ(g.planner.robot_semi_axes(1), 0.3);
  EXPECT_EQ(g.seed, 7);
}

TEST(NodeSettings, BadKeysAreNamed) {
  const auto local = LoadLocalPlannerNodeSettings;
  const auto global = LoadGlobalPlannerNodeSettings;
  const auto coordinator = LoadCoordinatorNodeSettings;
  EXPECT_EQ(ErrorKey(local, Params("{measurment_rate: 1.0}")), "/ns/node/measurment_rate");
  EXPECT_EQ(ErrorKey(local, Params("{horizon_nodes: 40.5}")), "/ns/node/horizon_nodes");
  EXPECT_EQ(ErrorKey(local, Params("{mu_strategy: fastest}")), "/ns/node/mu_strategy");
  EXPECT_EQ(ErrorKey(local, Params("{gamma0: [1, 2, 3]}")), "/ns/node/gamma0");
  EXPECT_EQ(ErrorKey(local, Params("{plan_lead: 20}")), "/ns/node/plan_lead");
  EXPECT_EQ(ErrorKey(local, Params("{terminal_speed: 1.0}")), "terminal_speed");
  EXPECT_EQ(ErrorKey(local, YAML::Load("{dt: 0.3}")), "/ns/node/scenario");
  EXPECT_EQ(ErrorKey(global, Params("{algorithm: prm}")), "/ns/node/algorithm");
  EXPECT_EQ(ErrorKey(global, Params("{goal_bias: 1.5}")), "/ns/node/goal_bias");
  EXPECT_EQ(ErrorKey(global, Params("{time_limit: '1.0'}")), "/ns/node/time_limit");
  EXPECT_EQ(ErrorKey(global, Params("{hold_time: 2.01}")), "hold_time");
  EXPECT_EQ(ErrorKey(coordinator, Params("{shutdown_delay: -1}")), "/ns/node/shutdown_delay");
  EXPECT_EQ(ErrorKey(coordinator, Params("{position_tolerence: 0.1}")), "/ns/node/position_tolerence");
}

}  // namespace
}  // namespace rattle_planner
