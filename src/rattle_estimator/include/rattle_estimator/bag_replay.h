#pragma once
// Offline replay: reads gnc/ekf and the applied wrench straight from a bag into the estimator core, as fast
// as the disk allows. Same core, same ordering rules, so the same estimate as live. The wrench is the FSW
// bridge's rattle/applied_wrench when the bag has it, else computed from the robot's own hw/pmc/command,
// mob/flight_mode and mob/inertia through the bridge's inverse FAM (a bag from the robot), else the
// simulator's sim/applied_wrench.

#include <limits>
#include <string>

#include "rattle_core/nozzle_trims.h"
#include "rattle_estimator/param_estimator.h"

namespace rattle_estimator {

struct ReplayOptions {
  std::string ns;  // robot namespace the topics were recorded under ("" or e.g. "/queen")
  double until = std::numeric_limits<double>::infinity();  // use measurements stamped <= until only
  // The robot's nozzle trims for the inverse FAM (FSW's robot config, as the live bridge's ~robot_config or its
  // scenario's fsw.robot_config): without them a trimmed robot's replay from hw/pmc/command was 1.3 % off the
  // live mass (learning_fsw draw 16, Queen's trims).
  rattle::fam::NozzleTrims nozzle_trims;
};

enum class WrenchSource { kBridge, kInverseFam, kSimulatorTruth };
const char* WrenchSourceName(WrenchSource source);

struct ReplayResult {
  WrenchSource wrench_source = WrenchSource::kBridge;
  std::size_t wrenches_without_inertia = 0;  // PMC commands before the bag's first mob/inertia (no wrench)
  rattle::Theta theta = rattle::Theta::Zero();
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  double time = 0.0;         // stamp of the last measurement used
  double span = 0.0;         // stamp span of the measurements used [s]
  double wall_time = 0.0;    // replay wall-clock time [s]
  std::size_t messages = 0;  // messages read
  EstimatorCounters counters;
};

// Throws std::runtime_error when the bag cannot be read, holds no gnc/ekf, or no source of the applied
// wrench (the message names the missing topics).
ReplayResult ReplayBag(const std::string& path, const EstimatorSettings& settings, const ReplayOptions& options);

}  // namespace rattle_estimator
