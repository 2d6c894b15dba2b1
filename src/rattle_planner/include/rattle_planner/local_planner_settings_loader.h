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
};

// ~scenario (required) gives the robot, noise, limits and COVARWEIGHT's Gamma_0, alpha, beta and
// floors; every field can be overridden by a private parameter of the same name. Throws
// SettingsError or rattle::ScenarioError naming the problem.
LocalPlannerNodeSettings LoadLocalPlannerNodeSettings(const ros::NodeHandle& pnh);

}  // namespace rattle_planner
