// rviz markers and truth path for the simulator.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "astrobee_sim_lite/viz_ros.h"

namespace astrobee_sim_lite {

class VizNodelet final : public nodelet::Nodelet {
 private:
  void onInit() override {
    std::string error;
    if (!viz_.Initialize(getNodeHandle(), getPrivateNodeHandle(), &error)) NODELET_FATAL_STREAM("viz: " << error);
  }
  VizRos viz_;
};

}  // namespace astrobee_sim_lite

PLUGINLIB_EXPORT_CLASS(astrobee_sim_lite::VizNodelet, nodelet::Nodelet)
