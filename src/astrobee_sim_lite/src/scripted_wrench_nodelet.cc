// Scripted wrench commands on gnc/ctl/command (stands in for the controller).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "astrobee_sim_lite/scripted_wrench_ros.h"

namespace astrobee_sim_lite {

class ScriptedWrenchNodelet final : public nodelet::Nodelet {
 private:
  void onInit() override {
    std::string error;
    if (!node_.Initialize(getNodeHandle(), getPrivateNodeHandle(), &error)) {
      NODELET_FATAL_STREAM("scripted_wrench: " << error);
      if (getPrivateNodeHandle().param("shutdown_on_error", true)) ros::requestShutdown();
    }
  }
  ScriptedWrenchRos node_;
};

}  // namespace astrobee_sim_lite

PLUGINLIB_EXPORT_CLASS(astrobee_sim_lite::ScriptedWrenchNodelet, nodelet::Nodelet)
