#pragma once
// One loader for the local planner node's settings (start-up only).

#include <ros/node_handle.h>

#include "rattle_core/scenario.h"
#include "rattle_planner/covar_weight.h"
#include "rattle_planner/local_planner.h"

namespace rattle_planner {

struct LocalPlannerNodeSettings {
  rattle::Scenario scenario;
  LocalPlannerSettings planner;
  CovarWeightSettings weights;
  bool info_aware = true;      // ~info_aware: default the scenario's rattle.info_aware
  double replan_period = 12.0;  // ~replan_period: T_l [s sim time]; default N dt
  double plan_lead = 3.0;       // ~plan_lead: plans start this far ahead on the previous plan [s sim time]
  double max_deviation = 0.05;  // ~max_deviation: farther than this from the previous plan, plan from now [m]
  bool info_on_final_horizon = false;  // ~info_on_final_horizon: keep Gamma on the horizon that ends at the goal
};

// ~scenario (required) gives the robot, noise, limits and COVARWEIGHT's Gamma_0, alpha, beta and
// floors; every field can be overridden by a private parameter of the same name. Throws
// SettingsError or rattle::ScenarioError naming the problem.
LocalPlannerNodeSettings LoadLocalPlannerNodeSettings(const ros::NodeHandle& pnh);

}  // namespace rattle_planner
