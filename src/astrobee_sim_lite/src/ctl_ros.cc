#include "astrobee_sim_lite/ctl_ros.h"

#include <cmath>

#include "astrobee_sim_lite/conversions.h"
#include "astrobee_sim_lite/standin_settings.h"
#include "rattle_core/scenario.h"
#include "rattle_core/topics.h"
#include "rattle_ros/ros_diagnostics.h"

namespace astrobee_sim_lite {

namespace topics = rattle::topics;
using rattle::KeyValue;

namespace {

constexpr std::uint8_t kControlModeStopping = 1;  // ff_msgs/FamCommand control_mode: holding position

}  // namespace

bool CtlRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  pub_diag_ = nh.advertise<diagnostic_msgs::DiagnosticArray>(
      topics::kDiagnostics, 10, true);  // latched: a configuration error reaches late monitors
  double diagnostics_period = 1.0;
  std::string scenario_path;
  const auto describe = [&](rattle::SettingsTable* t) {
    t->Add("enabled", &enabled_);
    t->Add("diagnostics_period", &diagnostics_period, rattle::Range::Positive());
    t->Add("scenario", &scenario_path);  // optional: gnc/ekf's latency (nav.latency) for the command stamps
  };
  const auto load_scenario = [&](const rattle::SettingsTable&) {
    if (scenario_path.empty()) return;
    try {
      const rattle::Scenario scenario = rattle::LoadScenarioFile(scenario_path);
      state_latency_ = scenario.nav.latency;
      reenable_on_flight_mode_ = scenario.fsw.ctl_version == "old";
    } catch (const rattle::ScenarioError& e) {
      throw rattle::SettingsError(scenario_path, e.what());
    }
  };
  if (!LoadStandInSettings(pnh, "ctl", pub_diag_, describe, error, load_scenario)) return false;
  gains_ = *rattle::FindFlightMode("off");
  command_msg_.header.frame_id = topics::kFrameBody;
  command_msg_.control_mode = kControlModeStopping;
  pub_command_ = nh.advertise<ff_msgs::FamCommand>(topics::kGncCtlCommand, 5);
  // Deterministic mode: ready once the choreographer's latched flight mode and inertia are in (the sim
  // must not start before: the first hold would depend on when they arrived). Before the subscriptions:
  // their callbacks may run before Initialize returns.
  deterministic_.Start(nh, "ctl", false);
  sub_ekf_ = nh.subscribe(topics::kGncEkf, 1, &CtlRos::EkfCallback, this, ros::TransportHints().tcpNoDelay());
  sub_mode_ = nh.subscribe(topics::kMobFlightMode, 1, &CtlRos::FlightModeCallback, this);
  sub_inertia_ = nh.subscribe(topics::kMobInertia, 1, &CtlRos::InertiaCallback, this);
  srv_enable_ = nh.advertiseService(topics::kGncCtlEnable, &CtlRos::Enable, this);
  sub_stop_ = nh.subscribe(topics::kGncCtlStop, 5, &CtlRos::StopCallback, this);
  diag_timer_ = nh.createTimer(ros::Duration(diagnostics_period), &CtlRos::PublishDiagnostics, this);
  return true;
}

bool CtlRos::Enable(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (req.data == enabled_) {  // as FSW: asking for the current state is not a success
    res.success = false;
    res.message = "Requested current state.";
    return true;
  }
  enabled_ = req.data;
  ++(enabled_ ? enables_ : disables_);
  if (!enabled_) hold_.Release();
  res.success = true;
  res.message = enabled_ ? "Onboard controller enabled." : "Onboard controller disabled.";
  return true;
}

void CtlRos::StopCallback(const std_msgs::Empty::ConstPtr&) {
  std::lock_guard<std::mutex> lock(mutex_);
  // FSW's MODE_STOP: damp to rest, then hold where it stopped. Here: hold from the next gnc/ekf's pose.
  // It takes effect only while the controller runs (ctl_ros.cc steps only when enabled and flying).
  hold_.Release();
  ++stops_;
}

void CtlRos::FlightModeCallback(const ff_msgs::FlightMode::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  gains_.att_kp = Vector3FromMsg(msg->att_kp);
  gains_.omega_kd = Vector3FromMsg(msg->omega_kd);
  gains_.pos_kp = Vector3FromMsg(msg->pos_kp);
  gains_.vel_kd = Vector3FromMsg(msg->vel_kd);
  if (!gains_.att_kp.allFinite() || !gains_.omega_kd.allFinite() || !gains_.pos_kp.allFinite() ||
      !gains_.vel_kd.allFinite()) {
    gains_ = *rattle::FindFlightMode("off");
    ++rejected_nonfinite_;
  }
  mode_name_ = msg->name;
  flight_enabled_ = msg->speed > 0 && msg->control_enabled;
  if (reenable_on_flight_mode_) {  // the old ctl.cc: one flag, which every flight mode sets
    if (!enabled_) ++enables_;
    enabled_ = true;
  }
  if (!Active()) hold_.Release();
  heard_mode_ = true;
  if (heard_inertia_) deterministic_.Ready();
}

void CtlRos::InertiaCallback(const geometry_msgs::InertiaStamped::ConstPtr& msg) {
  const auto& i = msg->inertia;
  const Eigen::Vector3d diag(i.ixx, i.iyy, i.izz);
  if (!(i.m > 0.0) || !(diag.array() > 0.0).all() || !diag.allFinite()) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++rejected_nonfinite_;
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  inertia_.mass = i.m;
  inertia_.inertia = diag;
  heard_inertia_ = true;
  if (heard_mode_) deterministic_.Ready();
}

void CtlRos::EkfCallback(const ff_msgs::EkfState::ConstPtr& msg) {
  NavState now;
  now.position << msg->pose.position.x, msg->pose.position.y, msg->pose.position.z;
  now.velocity = Vector3FromMsg(msg->velocity);
  now.orientation << msg->pose.orientation.x, msg->pose.orientation.y, msg->pose.orientation.z, msg->pose.orientation.w;
  now.omega = Vector3FromMsg(msg->omega);
  const bool commanded = Answer(*msg, now);
  deterministic_.Ack(msg->header.stamp, commanded ? 1 : 0);
}

bool CtlRos::Answer(const ff_msgs::EkfState& ekf, const NavState& now) {
  const ff_msgs::EkfState* msg = &ekf;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!now.position.allFinite() || !now.velocity.allFinite() || !now.orientation.allFinite() ||
      !now.omega.allFinite() || now.orientation.norm() < 0.5) {
    ++rejected_nonfinite_;
    return false;
  }
  if (!Active()) return false;
  if (!hold_.holding()) hold_.Hold(now);  // holds the pose it had when it became active
  Eigen::Vector3d position_error, attitude_error;
  const rattle::Input w = hold_.Wrench(now, inertia_, gains_, &position_error, &attitude_error);
  WrenchToMsg(w, &command_msg_.wrench);
  Vector3ToMsg(w.head<3>() / inertia_.mass, &command_msg_.accel);
  Vector3ToMsg(w.tail<3>().cwiseQuotient(inertia_.inertia), &command_msg_.alpha);
  Vector3ToMsg(position_error, &command_msg_.position_error);
  Vector3ToMsg(attitude_error, &command_msg_.attitude_error);
  command_msg_.attitude_error_mag = static_cast<float>(attitude_error.norm());
  // Stamped when it acts: gnc/ekf's stamp is when its state was valid, nav.latency before publication.
  command_msg_.header.stamp = msg->header.stamp + ros::Duration(state_latency_);
  ++commands_;
  pub_command_.publish(command_msg_);
  return true;
}

void CtlRos::PublishDiagnostics(const ros::TimerEvent&) {
  diagnostic_msgs::DiagnosticArray array;
  diagnostic_msgs::DiagnosticStatus st;
  st.name = "ctl";
  st.hardware_id = "sim";
  std::lock_guard<std::mutex> lock(mutex_);
  st.level = rejected_nonfinite_ > 0 ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK;
  st.message =
      Active() ? "holding" : (enabled_ ? "enabled, flight mode '" + mode_name_ + "' does not fly" : "disabled");
  st.values = {KeyValue("enabled", enabled_ ? 1.0 : 0.0),
               KeyValue("active", Active() ? 1.0 : 0.0),
               KeyValue("commands", commands_),
               KeyValue("enables", enables_),
               KeyValue("disables", disables_),
               KeyValue("stops", stops_),
               KeyValue("version", reenable_on_flight_mode_ ? "old" : "new"),
               KeyValue("rejected_inputs", rejected_nonfinite_)};
  array.header.stamp = ros::Time::now();
  array.status.push_back(st);
  pub_diag_.publish(array);
}

}  // namespace astrobee_sim_lite
