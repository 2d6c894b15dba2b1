#include "rattle_planner/node_settings.h"

#include <algorithm>
#include <string>

namespace rattle_planner {
namespace {

using rattle::Range;

// Reads the required `scenario` key first: the scenario sets the baseline every other key overrides.
rattle::Scenario RequiredScenario(const YAML::Node& params, const rattle::SettingsTable& table,
                                  const std::string& path) {
  if (!table.ApplyKey(params, "scenario") || path.empty()) {
    throw SettingsError(table.Path("scenario"), "is required (the scenario YAML file)");
  }
  return rattle::LoadScenarioFile(path);
}

// Starts a planner node's table: the `scenario` key read first, the planner's settings from the
// scenario, then the planner's own keys over them.
template <typename NodeSettings, typename Planner>
void BeginPlannerTable(const YAML::Node& params, Planner (*from_scenario)(const rattle::Scenario&),
                       void (*describe)(Planner*, rattle::SettingsTable*), NodeSettings* s,
                       rattle::SettingsTable* table) {
  table->Add("scenario", &s->scenario_path);
  s->scenario = RequiredScenario(params, *table, s->scenario_path);
  s->planner = from_scenario(s->scenario);
  describe(&s->planner, table);
}

}  // namespace

GlobalPlannerNodeSettings LoadGlobalPlannerNodeSettings(const YAML::Node& params, const std::string& prefix) {
  GlobalPlannerNodeSettings s;
  rattle::SettingsTable table(prefix);
  BeginPlannerTable(params, &GlobalSettingsFromScenario, &DescribeGlobalPlannerSettings, &s, &table);
  table.Add("mass_replan_threshold", &s.replan.mass_threshold, Range::Positive());
  table.Add("mass_replan_min_interval", &s.replan.mass_min_interval, Range::NonNegative());
  table.Add("stall_replan_timeout", &s.replan.stall_timeout, Range::NonNegative());
  table.Add("stall_replan_progress", &s.replan.stall_progress, Range::NonNegative());
  table.Add("stall_replan_goal_distance", &s.replan.stall_goal_distance, Range::NonNegative());
  table.Add("plan_on_start", &s.plan_on_start);
  table.Add("wait_for_handover", &s.wait_for_handover);
  table.Add("publish_tree", &s.publish_tree);
  table.Add("max_tree_markers", &s.max_tree_markers, Range::NonNegative());
  table.Add("seed", &s.seed);
  table.Add("plan_retries", &s.retry.retries, Range::Between(0.0, 10.0));
  table.Add("retry_budget_growth", &s.retry.budget_growth, Range::Between(1.0, 10.0));
  table.Add("follow_tube", &s.follow_tube);
  table.Add("local_obstacle_margin", &s.local_obstacle_margin, Range::NonNegative());
  table.Add("clearance_slack", &s.clearance_slack, Range::NonNegative());
  table.Add("tube_wait", &s.tube_wait, Range::NonNegative());
  table.Add("tube_retry_period", &s.tube_retry_period, Range::NonNegative());
  table.Load(params);
  table.ValidateWith([&s] { s.planner.Validate(); });
  // Primitives are world-frame forces: one of norm f fits the body-frame box in any attitude when f is at
  // most the box's smallest side (the FAM's achievable box on the FAM actuator).
  const double cap = s.scenario.robot.force_limit.minCoeff();
  s.planner.primitive_force = std::min(s.planner.primitive_force, cap);
  for (std::size_t i = 0; i < s.planner.primitives.size(); ++i) {
    if (s.planner.primitives[i].norm() > cap * (1.0 + 1e-9)) {
      throw SettingsError(table.Path("primitives") + "[" + std::to_string(i) + "]",
                          "|F| = " + std::to_string(s.planner.primitives[i].norm()) +
                              " N is beyond what the actuator delivers in every attitude (" + std::to_string(cap) +
                              " N, the smallest side of robot.force_limit)");
    }
  }
  if (s.seed < 0) s.seed = static_cast<int>(s.scenario.seed);
  return s;
}

LocalPlannerNodeSettings LoadLocalPlannerNodeSettings(const YAML::Node& params, const std::string& prefix) {
  LocalPlannerNodeSettings s;
  rattle::SettingsTable table(prefix);
  BeginPlannerTable(params, &LocalSettingsFromScenario, &DescribeLocalPlannerSettings, &s, &table);
  s.weights = s.scenario.rattle;
  s.info_aware = s.scenario.rattle.info_aware;
  rattle::DescribeInfoWeights(&s.weights, &table);
  table.Add("info_aware", &s.info_aware);
  table.Add("replan_period", &s.replan_period, Range::Positive());
  table.Add("plan_lead", &s.plan_lead, Range::NonNegative());
  table.Add("max_deviation", &s.max_deviation, Range::Positive());
  table.Add("reference_lead", &s.reference_lead, Range::NonNegative());
  table.Add("follow_tube", &s.follow_tube);
  table.Add("tube_force_share", &s.tube_force_share, Range{0.0, 1.0, true, false});
  table.Add("info_on_final_horizon", &s.info_on_final_horizon);
  table.Add("plan_retries", &s.plan_retries, Range::Between(0, 10));
  table.Add("fault_after_failures", &s.fault_after_failures, Range::Between(1, 100));
  table.Add("relearn_wait", &s.relearn_wait, Range::AtLeast(0.0));
  table.Add("replan_on_redetection", &s.replan_on_redetection);
  table.Add("mass_replan_threshold", &s.mass_replan_threshold, Range::Positive());
  table.Add("mass_replan_interval", &s.mass_replan_interval, Range::NonNegative());
  table.Load(params);
  table.ValidateWith([&s] { s.planner.Validate(); });
  if (!(s.plan_lead < s.replan_period)) throw SettingsError(table.Path("plan_lead"), "must be below replan_period");
  return s;
}

CoordinatorNodeSettings LoadCoordinatorNodeSettings(const YAML::Node& params, const std::string& prefix) {
  CoordinatorNodeSettings s;
  rattle::SettingsTable table(prefix);
  table.Add("scenario", &s.scenario_path);
  s.coordinator = CoordinatorSettingsFromScenario(RequiredScenario(params, table, s.scenario_path));
  DescribeCoordinatorSettings(&s.coordinator, &table);
  table.Add("shutdown_when_finished", &s.shutdown_when_finished);
  table.Add("shutdown_delay", &s.shutdown_delay, Range::NonNegative());
  table.Add("wait_for_handover", &s.wait_for_handover);
  table.Load(params);
  table.ValidateWith([&s] { s.coordinator.Validate(); });
  return s;
}

}  // namespace rattle_planner
