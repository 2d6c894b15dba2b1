#include "astrobee_sim_lite/scripted_wrench_ros.h"

#include <cmath>

#include "astrobee_sim_lite/conversions.h"
#include "rattle_core/topics.h"

namespace astrobee_sim_lite {

namespace {

bool ToDouble(XmlRpc::XmlRpcValue& v, double* out) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    *out = static_cast<double>(v);
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    *out = static_cast<int>(v);
  } else {
    return false;
  }
  return std::isfinite(*out);
}

}  // namespace

bool ParseSegments(XmlRpc::XmlRpcValue& value, std::vector<WrenchSegment>* segments, std::string* error) {
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    *error = "~segments must be a list of [t_start, t_end, Fx, Fy, Fz, tx, ty, tz]";
    return false;
  }
  for (int i = 0; i < value.size(); ++i) {
    const std::string key = "~segments[" + std::to_string(i) + "]";
    XmlRpc::XmlRpcValue& row = value[i];
    if (row.getType() != XmlRpc::XmlRpcValue::TypeArray || row.size() != 8) {
      *error = key + " must be a list of 8 numbers [t_start, t_end, Fx, Fy, Fz, tx, ty, tz]";
      return false;
    }
    double v[8];
    for (int j = 0; j < 8; ++j) {
      if (!ToDouble(row[j], &v[j])) {
        *error = key + "[" + std::to_string(j) + "] must be a finite number";
        return false;
      }
    }
    if (!(v[1] > v[0])) {
      *error = key + ": t_end must be greater than t_start";
      return false;
    }
    WrenchSegment s;
    s.t_start = v[0];
    s.t_end = v[1];
    for (int j = 0; j < 6; ++j) s.wrench(j) = v[2 + j];
    segments->push_back(s);
  }
  return true;
}

bool ScriptedWrenchRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  XmlRpc::XmlRpcValue value;
  std::vector<WrenchSegment> segments;
  if (!pnh.getParam("segments", value)) {
    *error = "parameter ~segments is not set";
    return false;
  }
  if (!ParseSegments(value, &segments, error)) return false;
  profile_ = WrenchProfile(segments);
  double rate = 62.5;
  pnh.param("rate", rate, rate);
  if (!(rate > 0.0) || !std::isfinite(rate)) {
    *error = "~rate must be > 0";
    return false;
  }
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
