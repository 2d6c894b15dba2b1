#pragma once
// One loader for the estimator's settings: the scenario (~scenario) gives the prior and noise, then
// every field can be overridden by a private parameter of the same name. Throws SettingsError (or
// rattle::ScenarioError) naming the bad parameter; call at start-up only.

#include <ros/node_handle.h>

#include "rattle_estimator/settings.h"

namespace rattle_estimator {

EstimatorSettings LoadSettings(const ros::NodeHandle& pnh);

}  // namespace rattle_estimator
