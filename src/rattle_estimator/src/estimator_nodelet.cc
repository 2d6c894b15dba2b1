// The parameter estimator nodelet. A bad configuration is logged and reported on diagnostics.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "rattle_estimator/estimator_ros.h"

namespace rattle_estimator {

class EstimatorNodelet final : public nodelet::Nodelet {
 private:
  void onInit() override {
    std::string error;
    if (!node_.Initialize(getNodeHandle(), getPrivateNodeHandle(), &error)) {
      NODELET_FATAL_STREAM("rattle_estimator: " << error);
    }
  }
  EstimatorRos node_;
};

}  // namespace rattle_estimator

PLUGINLIB_EXPORT_CLASS(rattle_estimator::EstimatorNodelet, nodelet::Nodelet)
