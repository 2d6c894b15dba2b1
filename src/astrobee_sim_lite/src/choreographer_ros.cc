#include "astrobee_sim_lite/choreographer_ros.h"

#include <cmath>

#include "astrobee_sim_lite/conversions.h"
#include "astrobee_sim_lite/standin_settings.h"
#include "rattle_core/scenario.h"
#include "rattle_core/topics.h"

namespace astrobee_sim_lite {

namespace topics = rattle::topics;

namespace {
constexpr const char* kStateNames[] = {"INITIALIZING", "IDLE", "STOPPED", "IDLING", "STOPPING"};
}  // namespace

void FlightModeToMsg(const rattle::FlightModeSpec& mode, ff_msgs::FlightMode* msg) {
  msg->name = mode.name;
  msg->control_enabled = mode.control_enabled;
  msg->tolerance_pos_endpoint = static_cast<float>(mode.tolerance_pos);
  msg->tolerance_pos = static_cast<float>(mode.tolerance_pos);
  msg->tolerance_vel = static_cast<float>(mode.tolerance_vel);
  msg->tolerance_att = static_cast<float>(mode.tolerance_att);
  msg->tolerance_omega = static_cast<float>(mode.tolerance_omega);
  msg->tolerance_time = static_cast<float>(mode.tolerance_time);
  Vector3ToMsg(mode.att_kp, &msg->att_kp);
  Vector3ToMsg(mode.att_ki, &msg->att_ki);
  Vector3ToMsg(mode.omega_kd, &msg->omega_kd);
  Vector3ToMsg(mode.pos_kp, &msg->pos_kp);
  Vector3ToMsg(mode.pos_ki, &msg->pos_ki);
  Vector3ToMsg(mode.vel_kd, &msg->vel_kd);
  msg->hard_limit_vel = static_cast<float>(mode.hard_limit_vel);
  msg->hard_limit_accel = static_cast<float>(mode.hard_limit_accel);
  msg->hard_limit_omega = static_cast<float>(mode.hard_limit_omega);
  msg->hard_limit_alpha = static_cast<float>(mode.hard_limit_alpha);
  msg->speed = static_cast<std::uint8_t>(mode.speed);
}

void InertiaToMsg(const rattle::InertialParams& p, geometry_msgs::InertiaStamped* msg) {
  msg->header.frame_id = topics::kFrameBody;
  msg->inertia.m = p.mass;
  Vector3ToMsg(p.com_offset, &msg->inertia.com);
  msg->inertia.ixx = p.inertia.x();
  msg->inertia.iyy = p.inertia.y();
  msg->inertia.izz = p.inertia.z();
  msg->inertia.ixy = msg->inertia.ixz = msg->inertia.iyz = 0.0;
}

bool ChoreographerRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  pub_diag_ = nh.advertise<diagnostic_msgs::DiagnosticArray>(topics::kDiagnostics, 10, true);
  std::string scenario_path;
  rattle::Scenario scenario;
  const auto describe = [&](rattle::SettingsTable* t) {
    t->Add("scenario", &scenario_path);
    t->Add("stop_settle", &stop_settle_, rattle::Range::Positive());
  };
  const auto load_scenario = [&](const rattle::SettingsTable& t) {
    if (scenario_path.empty()) {
      throw rattle::SettingsError(t.Path("scenario"), "is required (path of the scenario YAML file)");
    }
    try {
      scenario = rattle::LoadScenarioFile(scenario_path);
    } catch (const rattle::ScenarioError& e) {
      throw rattle::SettingsError(scenario_path, e.what());
    }
  };
  if (!LoadStandInSettings(pnh, "choreographer", pub_diag_, describe, error, load_scenario)) return false;
  pub_mode_ = nh.advertise<ff_msgs::FlightMode>(topics::kMobFlightMode, 1, true);
  pub_inertia_ = nh.advertise<geometry_msgs::InertiaStamped>(topics::kMobInertia, 1, true);
  InertiaToMsg(scenario.fsw.inertia, &inertia_msg_);
  inertia_msg_.header.stamp = ros::Time::now();
  pub_inertia_.publish(inertia_msg_);
  PublishMode(*rattle::FindFlightMode(scenario.fsw.initial_flight_mode));
  srv_mode_ = nh.advertiseService(topics::kMobSetFlightMode, &ChoreographerRos::SetFlightMode, this);
  srv_inertia_ = nh.advertiseService(topics::kMobSetInertia, &ChoreographerRos::SetInertia, this);
  nh_ = nh;
  pub_state_ = nh.advertise<ff_msgs::MotionState>(topics::kMobState, 5, true);
  PublishState(ff_msgs::MotionState::IDLE, "READY");
  pub_ctl_stop_ = nh.advertise<std_msgs::Empty>(topics::kGncCtlStop, 5);
  srv_stop_ = nh.advertiseService(topics::kMobStop, &ChoreographerRos::Stop, this);
  return true;
}

void ChoreographerRos::PublishState(std::int8_t state, const std::string& event) {
  ff_msgs::MotionState msg;
  msg.header.stamp = ros::Time::now();
  msg.state = state;
  msg.fsm_event = event;
  msg.fsm_state = state >= 0 && state <= ff_msgs::MotionState::STOPPING ? kStateNames[state] : "UNKNOWN";
  pub_state_.publish(msg);
}

bool ChoreographerRos::Stop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  // As FSW's STOP transition: the flight mode again, the controller's STOP (one-way, as an action goal: a
  // blocking call from a callback of this manager could wait for a callback thread that never frees), then
  // STOPPING.
  const rattle::FlightModeSpec* mode = rattle::FindFlightMode(mode_name_);
  if (mode != nullptr) PublishMode(*mode);
  pub_ctl_stop_.publish(std_msgs::Empty());
  PublishState(ff_msgs::MotionState::STOPPING, "GOAL_STOP");
  stopped_timer_ = nh_.createTimer(
      ros::Duration(stop_settle_),
      [this](const ros::TimerEvent&) { PublishState(ff_msgs::MotionState::STOPPED, "CONTROL_SUCCESS"); }, true);
  ROS_INFO("choreographer: STOP (flight mode '%s' again, controller stopped)", mode_name_.c_str());
  res.success = true;
  res.message = "stopping";
  return true;
}

void ChoreographerRos::PublishMode(const rattle::FlightModeSpec& mode) {
  ff_msgs::FlightMode msg;
  FlightModeToMsg(mode, &msg);
  msg.header.stamp = ros::Time::now();
  pub_mode_.publish(msg);
  mode_name_ = mode.name;
  ROS_INFO_STREAM("choreographer: flight mode '" << mode.name << "' (speed gain " << mode.speed << ")");
}

bool ChoreographerRos::SetFlightMode(rattle_msgs::SetFlightMode::Request& req,
                                     rattle_msgs::SetFlightMode::Response& res) {
  const rattle::FlightModeSpec* mode = rattle::FindFlightMode(req.name);
  if (mode == nullptr) {
    res.success = false;
    res.message = "unknown flight mode '" + req.name + "' (known: " + rattle::FlightModeNames() + ")";
    return true;
  }
  PublishMode(*mode);
  res.success = true;
  res.message = "flight mode " + mode->name;
  return true;
}

bool ChoreographerRos::SetInertia(ff_msgs::SetInertia::Request& req, ff_msgs::SetInertia::Response& res) {
  const auto& i = req.inertia.inertia;
  const Eigen::Vector3d diag(i.ixx, i.iyy, i.izz);
  const Eigen::Vector3d com(i.com.x, i.com.y, i.com.z);
  res.success = std::isfinite(i.m) && i.m > 0.0 && diag.allFinite() && rattle::InertiaFeasible(diag) && com.allFinite();
  if (!res.success) {
    ROS_WARN_STREAM("choreographer: mob/set_inertia rejected: mass " << i.m << ", inertia " << diag.transpose()
                                                                     << ", com " << com.transpose());
    return true;
  }
  inertia_msg_ = req.inertia;
  inertia_msg_.header.stamp = ros::Time::now();
  pub_inertia_.publish(inertia_msg_);
  return true;
}

}  // namespace astrobee_sim_lite
