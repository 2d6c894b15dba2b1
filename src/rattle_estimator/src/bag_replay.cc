#include "rattle_estimator/bag_replay.h"

#include <ff_hw_msgs/PmcCommand.h>
#include <ff_hw_msgs/PmcTelemetry.h>
#include <ff_msgs/EkfState.h>
#include <ff_msgs/FlightMode.h>
#include <geometry_msgs/InertiaStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <array>
#include <chrono>
#include <stdexcept>
#include <vector>

#include "rattle_core/lagged_input.h"
#include "rattle_core/topics.h"
#include "rattle_estimator/conversions.h"
#include "rattle_fsw_bridge/conversions.h"
#include "rattle_fsw_bridge/inverse_fam.h"

namespace rattle_estimator {

namespace {

std::size_t Count(const rosbag::Bag& bag, const std::string& topic) {
  return rosbag::View(bag, rosbag::TopicQuery(topic)).size();
}

}  // namespace

ReplayResult ReplayBag(const std::string& path, const EstimatorSettings& settings, const ReplayOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::string prefix = options.ns.empty() || options.ns == "/" ? "/" : options.ns + "/";
  const std::string ekf_topic = prefix + rattle::topics::kGncEkf;
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot read bag " + path + ": " + e.what());
  }
  // Where the applied wrench comes from, in order: the FSW bridge's rattle/applied_wrench (what the live
  // estimator read); the PMC commands through the inverse FAM (a bag holding only the robot's own topics);
  // the simulator's ground truth (bags of older simulated runs). None of them: refused, naming what is missing.
  const std::string bridge_topic = prefix + rattle::topics::kAppliedWrench;
  const std::string pmc_topic = prefix + rattle::topics::kHwPmcCommand;
  const std::string telemetry_topic = prefix + rattle::topics::kHwPmcTelemetry;
  const std::string mode_topic = prefix + rattle::topics::kMobFlightMode;
  const std::string inertia_topic = prefix + rattle::topics::kMobInertia;
  const std::string sim_topic = prefix + rattle::topics::kSimAppliedWrench;
  ReplayResult r;
  std::vector<std::string> topics{ekf_topic};
  if (Count(bag, ekf_topic) == 0) throw std::runtime_error("bag " + path + " holds no " + ekf_topic);
  if (Count(bag, bridge_topic) > 0) {
    r.wrench_source = WrenchSource::kBridge;
    topics.push_back(bridge_topic);
  } else if (Count(bag, pmc_topic) > 0) {
    if (Count(bag, inertia_topic) == 0) {
      throw std::runtime_error("bag " + path + " has " + pmc_topic + " but no " + inertia_topic +
                               " (the centre of mass the FAM was told): cannot compute the applied wrench");
    }
    r.wrench_source = WrenchSource::kInverseFam;
    topics.insert(topics.end(), {pmc_topic, mode_topic, inertia_topic, telemetry_topic});
  } else if (Count(bag, sim_topic) > 0) {
    r.wrench_source = WrenchSource::kSimulatorTruth;
    topics.push_back(sim_topic);
  } else {
    throw std::runtime_error("bag " + path + " holds no applied wrench: it needs " + pmc_topic + " with " +
                             inertia_topic + " (and " + mode_topic + "), or " + bridge_topic + ", or " + sim_topic);
  }
  // FSW's centre of mass, as the live estimator re-reads it from mob/inertia.
  if (r.wrench_source != WrenchSource::kInverseFam && Count(bag, inertia_topic) > 0) topics.push_back(inertia_topic);
  rosbag::View view(bag, rosbag::TopicQuery(topics));
  ParamEstimator est(settings);
  rattle_fsw_bridge::InverseFam inverse_fam;
  inverse_fam.SetNozzleTrims(options.nozzle_trims);
  using StampedCounts = std::pair<std::array<std::uint8_t, rattle::fam::kModules>, double>;
  rattle::LaggedInput<StampedCounts> telemetry;
  double first = std::numeric_limits<double>::infinity();
  for (const rosbag::MessageInstance& m : view) {
    ++r.messages;
    const std::string& topic = m.getTopic();
    if (topic == ekf_topic) {
      const ff_msgs::EkfState::ConstPtr msg = m.instantiate<ff_msgs::EkfState>();
      if (!msg || msg->header.stamp.toSec() > options.until) continue;
      if (msg->status == ff_msgs::EkfState::STATUS_INVALID || msg->confidence == ff_msgs::EkfState::CONFIDENCE_LOST) {
        continue;
      }
      first = std::min(first, msg->header.stamp.toSec());
      est.AddMeasurement(MeasurementFromMsg(*msg));
    } else if (topic == mode_topic) {
      const ff_msgs::FlightMode::ConstPtr msg = m.instantiate<ff_msgs::FlightMode>();
      if (msg) inverse_fam.SetSpeedGain(msg->speed);
      continue;
    } else if (topic == inertia_topic) {
      const geometry_msgs::InertiaStamped::ConstPtr msg = m.instantiate<geometry_msgs::InertiaStamped>();
      if (msg) {
        const Eigen::Vector3d com(msg->inertia.com.x, msg->inertia.com.y, msg->inertia.com.z);
        inverse_fam.SetCenterOfMass(com);
        est.SetComOffset(com);
        est.SetKnownMass(msg->inertia.m);  // the thrust-scale calibration's, as the live node
      }
      continue;
    } else if (topic == telemetry_topic) {
      const ff_hw_msgs::PmcTelemetry::ConstPtr msg = m.instantiate<ff_hw_msgs::PmcTelemetry>();
      std::array<std::uint8_t, rattle::fam::kModules> counts;
      std::string reason;
      if (msg && rattle_fsw_bridge::ImpellerCountsFromMsg(*msg, &counts, &reason)) {
        // Applied at the commands only: a bag is finite, and its recorder may store a later telemetry before an
        // earlier command (the live bridge, in deterministic mode, never sees it so).
        telemetry.Push(msg->header.stamp.toSec(), {counts, msg->header.stamp.toSec()});
      }
      continue;
    } else if (topic == pmc_topic) {
      const ff_hw_msgs::PmcCommand::ConstPtr msg = m.instantiate<ff_hw_msgs::PmcCommand>();
      rattle_fsw_bridge::NozzleCommand command;
      std::string reason;
      if (!msg || !rattle_fsw_bridge::NozzleCommandFromMsg(*msg, &command, &reason)) continue;
      // The telemetry due at this command, at the bridge's lag (InverseFamRos: the same corrections as live).
      telemetry.ApplyDue(msg->header.stamp.toSec(),
                         [&](const StampedCounts& c) { inverse_fam.ObserveSpeeds(c.first, c.second); });
      const rattle_fsw_bridge::InverseFamOutput out = inverse_fam.Apply(command, msg->header.stamp.toSec());
      if (out.status == rattle_fsw_bridge::InverseFamStatus::kNoInertia) {
        ++r.wrenches_without_inertia;
        continue;
      }
      WrenchSample w;
      w.t = msg->header.stamp.toSec();
      w.wrench = rattle_fsw_bridge::WrenchAboutOrigin(out.wrench, est.com_offset());
      est.AddWrench(w);
    } else {
      const geometry_msgs::WrenchStamped::ConstPtr msg = m.instantiate<geometry_msgs::WrenchStamped>();
      if (!msg) continue;
      WrenchSample w = WrenchFromMsg(*msg);
      if (r.wrench_source == WrenchSource::kBridge) {
        w.wrench = rattle_fsw_bridge::WrenchAboutOrigin(w.wrench, est.com_offset());
      }
      est.AddWrench(w);
    }
    est.Process();
  }
  est.Process(true);
  bag.close();
  if (!est.initialized()) throw std::runtime_error("bag " + path + " holds no usable " + ekf_topic);
  r.theta = est.theta();
  r.covariance = est.theta_covariance();
  r.time = est.time();
  r.span = est.time() - first;
  r.counters = est.counters();
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

const char* WrenchSourceName(WrenchSource source) {
  switch (source) {
    case WrenchSource::kBridge:
      return "rattle/applied_wrench";
    case WrenchSource::kInverseFam:
      return "hw/pmc/command (inverse FAM)";
    case WrenchSource::kSimulatorTruth:
      return "sim/applied_wrench";
  }
  return "unknown";
}

}  // namespace rattle_estimator
