// The simulator nodelet. A bad scenario is fatal: it is logged, published on diagnostics and, unless
// ~shutdown_on_error is false, shuts the manager down so the launch fails visibly.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "astrobee_sim_lite/sim_ros.h"

namespace astrobee_sim_lite {

class SimNodelet final : public nodelet::Nodelet {
 private:
  void onInit() override {
    std::string error;
    if (!sim_.Initialize(getNodeHandle(), getPrivateNodeHandle(), &error)) {
      NODELET_FATAL_STREAM("astrobee_sim_lite: " << error);
      if (getPrivateNodeHandle().param("shutdown_on_error", true)) ros::requestShutdown();
      return;
    }
    sim_.Start();
  }
  SimRos sim_;
};

}  // namespace astrobee_sim_lite

PLUGINLIB_EXPORT_CLASS(astrobee_sim_lite::SimNodelet, nodelet::Nodelet)
