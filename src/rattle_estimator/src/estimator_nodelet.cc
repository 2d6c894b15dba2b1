// The parameter estimator nodelet. A bad configuration is logged and reported on diagnostics.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_core/nodelet_host.h"
#include "rattle_estimator/estimator_ros.h"

RATTLE_NODELET(rattle_estimator, EstimatorNodelet, EstimatorRos, "rattle_estimator", false, kEstimatorInitFailed)
