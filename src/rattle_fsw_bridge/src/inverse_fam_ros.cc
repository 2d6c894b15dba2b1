#include "rattle_fsw_bridge/inverse_fam_ros.h"

#include "rattle_core/fault_table.h"
#include "rattle_core/nozzle_trims.h"
#include "rattle_core/scenario.h"
#include "rattle_core/settings_table.h"
#include "rattle_core/topics.h"
#include "rattle_fsw_bridge/conversions.h"
#include "rattle_ros/ros_diagnostics.h"
#include "rattle_ros/ros_params.h"

namespace rattle_fsw_bridge {

namespace topics = rattle::topics;
using rattle::KeyValue;

bool InverseFamRos::Initialize(ros::NodeHandle nh, ros::NodeHandle pnh, std::string* error) {
  pub_diag_ = nh.advertise<diagnostic_msgs::DiagnosticArray>(topics::kDiagnostics, 10, true);
  double diagnostics_period = 1.0;
  bool shutdown_on_error = false;
  double ramp_rate = InverseFam::kFswImpellerRampRate;
  double pmc_timeout = InverseFam::kFswPmcTimeout;
  std::string robot_config, scenario_path;
  rattle::fam::NozzleTrims trims;
  try {
    rattle::SettingsTable table(rattle::ParamPrefix(pnh));
    table.Add("diagnostics_period", &diagnostics_period, rattle::Range::Positive());
    table.Add("impeller_ramp_rate", &ramp_rate, rattle::Range::Positive());
    table.Add("pmc_timeout", &pmc_timeout, rattle::Range::Positive());
    // The robot's nozzle trims: FSW's robot config file (on the robot), or the simulator's scenario's.
    table.Add("robot_config", &robot_config);
    table.Add("scenario", &scenario_path);
    table.Add("shutdown_on_error", &shutdown_on_error);
    table.Load(rattle::PrivateParams(pnh));
    if (!robot_config.empty()) {
      trims = rattle::fam::ReadFswNozzleTrims(robot_config);
      trims_source_ = robot_config;
    } else if (!scenario_path.empty()) {
      const rattle::Scenario scenario = rattle::LoadScenarioFile(scenario_path);
      trims = scenario.fsw.nozzle_trims;
      trims_source_ = scenario.fsw.robot_config.empty() ? "none (scenario)" : scenario.fsw.robot_config;
    }
  } catch (const rattle::SettingsError& e) {
    *error = config_error_ = e.what();
    PublishDiagnostics(ros::WallTimerEvent());
    return false;
  }
  fam_ = InverseFam(ramp_rate, InverseFam::kServoRate, pmc_timeout);
  fam_.SetNozzleTrims(trims);
  wrench_msg_.header.frame_id = topics::kFrameBody;
  // Every command changes the modelled PMC state and every wrench is a measurement: queues deep enough that a
  // busy machine or a bag replayed at 20x loses none (100 lost some in CI's replay).
  pub_wrench_ = nh.advertise<geometry_msgs::WrenchStamped>(topics::kAppliedWrench, 2000);
  deterministic_.Start(nh, "inverse_fam", false);  // a chain link: answers nozzle commands, no ready needed
  sub_mode_ = nh.subscribe(topics::kMobFlightMode, 10, &InverseFamRos::OnFlightMode, this);
  sub_inertia_ = nh.subscribe(topics::kMobInertia, 1, &InverseFamRos::OnInertia, this);
  sub_pmc_ =
      nh.subscribe(topics::kHwPmcCommand, 2000, &InverseFamRos::OnPmcCommand, this, ros::TransportHints().tcpNoDelay());
  sub_telemetry_ = nh.subscribe(topics::kHwPmcTelemetry, 2000, &InverseFamRos::OnPmcTelemetry, this,
                                ros::TransportHints().tcpNoDelay());
  diag_timer_ = nh.createWallTimer(ros::WallDuration(diagnostics_period), &InverseFamRos::PublishDiagnostics, this);
  return true;
}

void InverseFamRos::OnFlightMode(const ff_msgs::FlightMode::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fam_.SetSpeedGain(msg->speed)) ++bad_flight_modes_;
}

void InverseFamRos::OnInertia(const geometry_msgs::InertiaStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fam_.SetCenterOfMass(CenterOfMassFromMsg(*msg))) {
    ++bad_inertia_;
    return;
  }
  if (heartbeat_) heartbeat_->Clear(rattle::faults::kInverseFamStarved);
}

void InverseFamRos::OnPmcCommand(const ff_hw_msgs::PmcCommand::ConstPtr& msg) {
  int published = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    published = Reconstruct(*msg) ? 1 : 0;
    deterministic_.set_late_inputs(telemetry_inputs_.late());
  }
  deterministic_.Ack(msg->header.stamp, published);  // deterministic mode: the wrench (if any) is out
}

bool InverseFamRos::Reconstruct(const ff_hw_msgs::PmcCommand& msg) {
  ++commands_;
  NozzleCommand command;
  std::string reason;
  if (!NozzleCommandFromMsg(msg, &command, &reason)) {
    ++malformed_;
    last_malformed_ = reason;
    return false;
  }
  const double t = msg.header.stamp.toSec();
  // Telemetry is taken at a fixed lag behind the commands, paced or deterministic, as the offline replay
  // does: the correction it makes then depends on stamps only, not on how the two topics interleave (on
  // arrival, a replay's speeds differed from the live run's by a count and the estimate by 0.9 %).
  telemetry_inputs_.ApplyDue(t, [&](const Telemetry& m) { ObserveTelemetry(m.counts, m.t); });
  const InverseFamOutput out = fam_.Apply(command, t);
  if (out.status == InverseFamStatus::kNoInertia) {
    if (++without_inertia_ == 1 && heartbeat_) {
      heartbeat_->Raise(rattle::faults::kInverseFamStarved, "hw/pmc/command without mob/inertia: no applied wrench");
    }
    return false;
  }
  if (out.status == InverseFamStatus::kSpeedMismatch) ++speed_mismatch_;
  if (out.status == InverseFamStatus::kRamping) ++ramping_;
  wrench_msg_.header.stamp = msg.header.stamp;
  WrenchToMsg(out.wrench, &wrench_msg_.wrench);
  pub_wrench_.publish(wrench_msg_);
  ++published_;
  return true;
}

void InverseFamRos::OnPmcTelemetry(const ff_hw_msgs::PmcTelemetry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::array<std::uint8_t, rattle::fam::kModules> counts;
  std::string reason;
  if (!ImpellerCountsFromMsg(*msg, &counts, &reason)) {
    ++malformed_;
    last_malformed_ = reason;
    return;
  }
  ++telemetry_;
  const double t = msg->header.stamp.toSec();
  telemetry_inputs_.Push(t, Telemetry{counts, t});
  // What is due by this telemetry's own stamp too, so the queue stays one lag long while no commands come
  // (deterministic: the simulator steps past a command only once its wrench is out).
  telemetry_inputs_.ApplyDue(t, [&](const Telemetry& m) { ObserveTelemetry(m.counts, m.t); });
}

void InverseFamRos::ObserveTelemetry(const std::array<std::uint8_t, rattle::fam::kModules>& counts, double t) {
  const double correction = fam_.ObserveSpeeds(counts, t);
  if (correction > 0.0) ++speed_corrections_;
  max_speed_correction_ = std::max(max_speed_correction_, correction);
}

void InverseFamRos::PublishDiagnostics(const ros::WallTimerEvent&) {
  diagnostic_msgs::DiagnosticArray array;
  diagnostic_msgs::DiagnosticStatus st = rattle::ConfigErrorStatus("rattle_inverse_fam", config_error_);
  if (config_error_.empty()) {
    std::lock_guard<std::mutex> lock(mutex_);
    st.level = diagnostic_msgs::DiagnosticStatus::OK;
    st.message = "running";
    if (!fam_.has_inertia()) {
      st.level = diagnostic_msgs::DiagnosticStatus::WARN;
      st.message = "waiting for mob/inertia (centre of mass): no applied wrench";
    } else if (malformed_ > 0) {
      st.level = diagnostic_msgs::DiagnosticStatus::WARN;
      st.message = "malformed PMC message ignored: " + last_malformed_;
    } else if (telemetry_ > 0 && fam_.telemetry_convention() == TelemetryConvention::kUnknown) {
      st.message =
          "running; hw/pmc/telemetry's convention (counts or Gazebo rpm) not yet known: speeds from the ramp model";
    }
    st.values = {KeyValue("pmc_commands", commands_),
                 KeyValue("published", published_),
                 KeyValue("without_inertia", without_inertia_),
                 KeyValue("malformed", malformed_),
                 KeyValue("speed_mismatch", speed_mismatch_),
                 KeyValue("ramping", ramping_),
                 KeyValue("bad_flight_modes", bad_flight_modes_),
                 KeyValue("bad_inertia", bad_inertia_),
                 KeyValue("telemetry", telemetry_),
                 KeyValue("speed_corrections", speed_corrections_),
                 KeyValue("max_speed_correction_rad_s", max_speed_correction_),
                 KeyValue("telemetry_convention", TelemetryConventionName(fam_.telemetry_convention())),
                 KeyValue("pmc_timeouts", fam_.pmc_timeouts()),
                 KeyValue("nozzle_trims", trims_source_)};
  }
  array.header.stamp = ros::Time::now();
  array.status.push_back(st);
  pub_diag_.publish(array);
}

}  // namespace rattle_fsw_bridge
