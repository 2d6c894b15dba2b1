// The parameter estimator nodelet. A bad configuration is logged and reported on diagnostics.
#include <pluginlib/class_list_macros.hpp>

#include "rattle_estimator/estimator_ros.h"
#include "rattle_core/nodelet_host.h"

namespace rattle_estimator {

class EstimatorNodelet final : public rattle::NodeletHost<EstimatorRos> {
 public:
  EstimatorNodelet() : NodeletHost("rattle_estimator") {}
};

}  // namespace rattle_estimator

PLUGINLIB_EXPORT_CLASS(rattle_estimator::EstimatorNodelet, nodelet::Nodelet)
