#include "astrobee_sim_lite/fam_ros.h"

#include <algorithm>

#include "astrobee_sim_lite/conversions.h"
#include "astrobee_sim_lite/standin_settings.h"
#include "rattle_core/topics.h"
#include "rattle_ros/ros_diagnostics.h"

namespace astrobee_sim_lite {

namespace fam = rattle::fam;
namespace topics = rattle::topics;
using rattle::KeyValue;

bool FamRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  pub_diag_ = nh.advertise<diagnostic_msgs::DiagnosticArray>(
      topics::kDiagnostics, 10, true);  // latched: a configuration error reaches late monitors
  double diagnostics_period = 1.0;
  const auto describe = [&](rattle::SettingsTable* t) {
    t->Add("diagnostics_period", &diagnostics_period, rattle::Range::Positive());
  };
  if (!LoadStandInSettings(pnh, "fam", pub_diag_, describe, error)) return false;
  pmc_msg_.header.frame_id = topics::kFrameBody;
  pmc_msg_.goals.resize(fam::kModules);
  pub_pmc_ = nh.advertise<ff_hw_msgs::PmcCommand>(topics::kHwPmcCommand, 5);
  sub_mode_ = nh.subscribe(topics::kMobFlightMode, 1, &FamRos::FlightModeCallback, this);
  sub_inertia_ = nh.subscribe(topics::kMobInertia, 1, &FamRos::InertiaCallback, this);
  sub_command_ =
      nh.subscribe(topics::kGncCtlCommand, 5, &FamRos::CommandCallback, this, ros::TransportHints().tcpNoDelay());
  diag_timer_ = nh.createTimer(ros::Duration(diagnostics_period), &FamRos::PublishDiagnostics, this);
  return true;
}

void FamRos::FlightModeCallback(const ff_msgs::FlightMode::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (msg->speed > ff_msgs::FlightMode::SPEED_MAX) {
    ++bad_speed_;  // FSW's FAM logs FATAL; the stand-in keeps the last good speed and reports it
    return;
  }
  speed_gain_ = msg->speed;
}

void FamRos::InertiaCallback(const geometry_msgs::InertiaStamped::ConstPtr& msg) {
  const Eigen::Vector3d com(msg->inertia.com.x, msg->inertia.com.y, msg->inertia.com.z);
  if (!com.allFinite()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  fam_.SetCenterOfMass(com);
  inertia_received_ = true;
}

void FamRos::CommandCallback(const ff_msgs::FamCommand::ConstPtr& msg) {
  rattle::Input wrench = WrenchFromMsg(*msg);
  PmcCommand command;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++commands_;
    if (!inertia_received_) {
      ++waiting_for_inertia_;
      return;
    }
    if (!wrench.allFinite()) {
      ++rejected_nonfinite_;
      wrench.setZero();
    }
    const double speed = fam::ImpellerSpeed(speed_gain_);
    const fam::Allocation a = fam_.Allocate(wrench, speed);
    if (a.clamped > 0) {
      ++saturated_;
      const fam::BlowerOutput got = fam::BlowerWrench(a.positions, Eigen::Vector2d(speed, speed));
      last_shortfall_ = (fam::ShiftWrench(got.wrench, Eigen::Vector3d::Zero(), fam_.center_of_mass()) - wrench).norm();
    }
    command.motor_speed = {fam::ImpellerSpeedToCommand(speed), fam::ImpellerSpeedToCommand(speed)};
    command.nozzle_positions = a.positions;
  }
  PmcCommandToMsg(command, &pmc_msg_);
  // Sent now; never stamped before the command it carries out (this node's sim clock, updated by /clock
  // messages, can lag the 4 ms sim step: stamped with it alone, 14 % of the PMC commands repeated the
  // stamp of the one before, and the estimator's result then depended on message arrival order).
  pmc_msg_.header.stamp = std::max(ros::Time::now(), msg->header.stamp);
  pub_pmc_.publish(pmc_msg_);
}

void FamRos::PublishDiagnostics(const ros::TimerEvent&) {
  diagnostic_msgs::DiagnosticArray array;
  diagnostic_msgs::DiagnosticStatus st;
  st.name = "fam";
  st.hardware_id = "sim";
  std::lock_guard<std::mutex> lock(mutex_);
  if (!inertia_received_) {
    st.level = diagnostic_msgs::DiagnosticStatus::WARN;
    st.message = "waiting for mob/inertia: no nozzle commands";
  } else if (rejected_nonfinite_ > 0 || bad_speed_ > 0) {
    st.level = diagnostic_msgs::DiagnosticStatus::WARN;
    st.message = rejected_nonfinite_ > 0 ? "non-finite commands replaced by zero" : "invalid flight mode speed ignored";
  } else {
    st.level = diagnostic_msgs::DiagnosticStatus::OK;
    st.message = saturated_ > 0 ? "running (some commands beyond the nozzles)" : "running";
  }
  st.values = {KeyValue("speed_gain", speed_gain_),
               KeyValue("commands", commands_),
               KeyValue("waiting_for_inertia", waiting_for_inertia_),
               KeyValue("rejected_nonfinite", rejected_nonfinite_),
               KeyValue("invalid_speed", bad_speed_),
               KeyValue("saturated", saturated_),
               KeyValue("last_shortfall", last_shortfall_)};
  array.header.stamp = ros::Time::now();
  array.status.push_back(st);
  pub_diag_.publish(array);
}

}  // namespace astrobee_sim_lite
