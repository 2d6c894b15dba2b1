#include "astrobee_sim_lite/scripted_wrench_ros.h"

#include <cmath>

#include "astrobee_sim_lite/conversions.h"
#include "rattle_core/settings_table.h"
#include "rattle_core/topics.h"
#include "rattle_ros/ros_params.h"

namespace astrobee_sim_lite {

bool ScriptedWrenchRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  std::vector<WrenchSegment> segments;
  double rate = 62.5;             // [Hz] of sim time, Astrobee's GNC rate
  bool shutdown_on_error = true;  // read by the nodelet
  try {
    rattle::SettingsTable table(rattle::ParamPrefix(pnh));
    table.AddCustom("segments",
                    [&segments](const YAML::Node& n, const std::string& p) { segments = ReadWrenchSegments(n, p); });
    table.Add("rate", &rate, rattle::Range::Positive());
    table.Add("shutdown_on_error", &shutdown_on_error);
    const YAML::Node params = rattle::PrivateParams(pnh);
    table.Load(params);
    if (!params["segments"]) throw rattle::SettingsError(table.Path("segments"), "is required");
  } catch (const rattle::SettingsError& e) {
    *error = e.what();
    return false;
  }
  profile_ = WrenchProfile(segments);
  msg_.header.frame_id = rattle::topics::kFrameBody;
  msg_.control_mode = 2;  // Astrobee nominal
  pub_ = nh.advertise<ff_msgs::FamCommand>(rattle::topics::kGncCtlCommand, 10);
  timer_ = nh.createTimer(ros::Duration(1.0 / rate), &ScriptedWrenchRos::Tick, this);
  ROS_INFO_STREAM("scripted_wrench: " << segments.size() << " segments until t = " << profile_.EndTime() << " s");
  return true;
}

void ScriptedWrenchRos::Tick(const ros::TimerEvent& event) {
  const double t = event.current_real.toSec();
  msg_.header.stamp = event.current_real;
  WrenchToMsg(profile_.At(t), &msg_.wrench);
  pub_.publish(msg_);
}

}  // namespace astrobee_sim_lite
