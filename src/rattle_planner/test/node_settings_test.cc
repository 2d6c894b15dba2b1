// The planner nodes' settings: the shipped configs load, parameters override the scenario, and every
// misspelt or mistyped key is an error naming it.
#include "rattle_planner/node_settings.h"

#include <gtest/gtest.h>

#include <functional>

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
  const LocalPlannerNodeSettings l = LoadLocalPlannerNodeSettings(
      Params("{info_aware: false, beta: 5, gamma0: [1, 2, 3, 4], measurement_rate: 62.5}"));
  EXPECT_FALSE(l.info_aware);
  EXPECT_DOUBLE_EQ(l.weights.beta, 5.0);
  EXPECT_DOUBLE_EQ(l.weights.gamma0(3), 4.0);
  EXPECT_DOUBLE_EQ(l.planner.measurement_rate, 62.5);
  const GlobalPlannerNodeSettings g =
      LoadGlobalPlannerNodeSettings(Params("{algorithm: sst, robot_radius: 0.3, seed: 7}"));
  EXPECT_EQ(g.planner.algorithm, GlobalAlgorithm::kSst);
  EXPECT_DOUBLE_EQ(g.planner.robot_semi_axes(1), 0.3);
  EXPECT_EQ(g.seed, 7);
}

TEST(NodeSettings, PlannersStayInsideTheFamsAchievableBox) {
  // On the FAM actuator the scenario's force/torque box is the FAM's (0.066 N along y at nominal).
  YAML::Node p = YAML::Node(YAML::NodeType::Map);
  p["scenario"] = RATTLE_PLANNER_DIR "/test/data/planner_fam_test.yaml";
  const rattle::Scenario sc = rattle::LoadScenarioFile(p["scenario"].as<std::string>());
  const GlobalPlannerNodeSettings g = LoadGlobalPlannerNodeSettings(p);
  EXPECT_LE(g.planner.primitive_force, sc.robot.force_limit.minCoeff());
  const LocalPlannerNodeSettings l = LoadLocalPlannerNodeSettings(p);
  EXPECT_LE(l.planner.force_max, sc.robot.force_limit.minCoeff());
  EXPECT_LE(l.planner.torque_max, sc.robot.torque_limit.minCoeff());
  p["primitives"] = YAML::Load("[[0.1, 0, 0]]");
  EXPECT_EQ(ErrorKey(&LoadGlobalPlannerNodeSettings, p), "/ns/node/primitives[0]");
}

TEST(NodeSettings, BadKeysAreNamed) {
  using Loader = std::function<void(const YAML::Node&, const std::string&)>;
  const Loader local = [](const YAML::Node& p, const std::string& x) { LoadLocalPlannerNodeSettings(p, x); };
  const Loader global = [](const YAML::Node& p, const std::string& x) { LoadGlobalPlannerNodeSettings(p, x); };
  const Loader coordinator = [](const YAML::Node& p, const std::string& x) { LoadCoordinatorNodeSettings(p, x); };
  struct Case {
    const Loader* load;
    const char* params;  // with the scenario added, unless "no scenario"
    const char* key;     // the key path the error must name
  };
  const Case cases[] = {
      {&local, "{measurment_rate: 1.0}", "/ns/node/measurment_rate"},  // misspelt
      {&local, "{horizon_nodes: 40.5}", "/ns/node/horizon_nodes"},     // not an integer
      {&local, "{mu_strategy: fastest}", "/ns/node/mu_strategy"},      // not a choice
      {&local, "{gamma0: [1, 2, 3]}", "/ns/node/gamma0"},              // wrong length
      {&local, "{plan_lead: 20}", "/ns/node/plan_lead"},               // beyond replan_period
      {&local, "{terminal_speed: 1.0}", "/ns/node/terminal_speed"},    // above max_speed
      {&global, "{algorithm: prm}", "/ns/node/algorithm"},
      {&global, "{goal_bias: 1.5}", "/ns/node/goal_bias"},
      {&global, "{time_limit: '1.0'}", "/ns/node/time_limit"},  // a quoted number is a string
      {&global, "{hold_time: 2.01}", "/ns/node/hold_time"},     // not a multiple of the step
      {&coordinator, "{shutdown_delay: -1}", "/ns/node/shutdown_delay"},
      {&coordinator, "{position_tolerence: 0.1}", "/ns/node/position_tolerence"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(ErrorKey(*c.load, Params(c.params)), c.key) << c.params;
  }
  EXPECT_EQ(ErrorKey(local, YAML::Load("{dt: 0.3}")), "/ns/node/scenario") << "the scenario is required";
}

}  // namespace
}  // namespace rattle_planner
