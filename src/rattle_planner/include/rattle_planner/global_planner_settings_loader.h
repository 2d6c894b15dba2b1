#pragma once
// One loader for the global planner node: the scenario (~scenario, required) gives the bounds,
// goal, robot radius and prior mass; every planner setting can be overridden by a private parameter
// of the same name. Throws SettingsError or rattle::ScenarioError naming the problem; start-up only.

#include <ros/node_handle.h>

#include "rattle_core/scenario.h"
#include "rattle_planner/global_planner_settings.h"
#include "rattle_planner/replan_policy.h"

namespace rattle_planner {

struct GlobalPlannerNodeSettings {
  rattle::Scenario scenario;
  GlobalPlannerSettings planner;
  ReplanPolicySettings replan;
  bool plan_on_start = true;         // ~plan_on_start: plan as soon as a state arrives
  bool publish_tree = true;          // ~publish_tree: RRT tree markers
  int max_tree_markers = 20000;      // ~max_tree_markers: tree edges drawn at most
  int seed = 1;                      // ~seed: first plan's seed (then +1 per plan); default: the scenario's
};

GlobalPlannerNodeSettings LoadGlobalPlannerNodeSettings(const ros::NodeHandle& pnh);

}  // namespace rattle_planner
