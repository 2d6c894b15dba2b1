#pragma once
// Offline replay: reads gnc/ekf and rattle/applied_wrench (else the simulator's sim/applied_wrench) straight from a bag into the estimator
// core, as fast as the disk allows. Same core, same ordering rules, so the same estimate as live.

#include <limits>
#include <string>

#include "rattle_estimator/param_estimator.h"

namespace rattle_estimator {

struct ReplayOptions {
  std::string ns;  // robot namespace the topics were recorded under ("" or e.g. "/queen")
  double until = std::numeric_limits<double>::infinity();  // use measurements stamped <= until only
};

struct ReplayResult {
  rattle::Theta theta = rattle::Theta::Zero();
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  double time = 0.0;          // stamp of the last measurement used
  double span = 0.0;          // stamp span of the measurements used [s]
  double wall_time = 0.0;     // replay wall-clock time [s]
  std::size_t messages = 0;   // messages read
  EstimatorCounters counters;
};

// Throws std::runtime_error when the bag cannot be read or holds no gnc/ekf.
ReplayResult ReplayBag(const std::string& path, const EstimatorSettings& settings, const ReplayOptions& options);

}  // namespace rattle_estimator
