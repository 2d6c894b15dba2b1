#pragma once
// Message <-> estimator conversions, in one place.

#include <ff_msgs/EkfState.h>
#include <geometry_msgs/InertiaStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <rattle_msgs/ComEstimate.h>
#include <rattle_msgs/ParamEstimate.h>
#include <rattle_msgs/ThrustCalibration.h>

#include "rattle_estimator/param_estimator.h"

namespace rattle_estimator {

// gnc/ekf -> measurement (variances from cov_diag: velocity 6..8; omega has none in EkfState).
Measurement MeasurementFromMsg(const ff_msgs::EkfState& msg);

// rattle/applied_wrench (or the simulator's sim/applied_wrench) -> wrench sample.
WrenchSample WrenchFromMsg(const geometry_msgs::WrenchStamped& msg);

// Current estimate -> rattle/param_est (stamp = last measurement used). `reset` / `model_change`
// say whether one happened since the previous message.
void EstimateToMsg(const ParamEstimator& est, bool reset, bool model_change, rattle_msgs::ParamEstimate* msg);

// Current centre-of-mass estimate -> rattle/com_est.
void EstimateToComMsg(const ParamEstimator& est, rattle_msgs::ComEstimate* msg);

// Current thrust-scale calibration and the robot's parameters it gives -> rattle/calibration.
void EstimateToCalibrationMsg(const ParamEstimator& est, rattle_msgs::ThrustCalibration* msg);

// Current estimate -> mob/inertia_est (principal axes = body axes, the estimated centre of mass).
void EstimateToInertiaMsg(const ParamEstimator& est, geometry_msgs::InertiaStamped* msg);

}  // namespace rattle_estimator
