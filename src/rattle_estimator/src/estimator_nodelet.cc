// The parameter estimator nodelet. A bad configuration is logged and reported on diagnostics.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_estimator/estimator_ros.h"
#include "rattle_ros/nodelet_host.h"

RATTLE_NODELET(rattle_estimator, EstimatorNodelet, EstimatorRos, "rattle_estimator", false, kEstimatorInitFailed)
