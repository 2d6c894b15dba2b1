#pragma once
// Thrust-scale calibration (issue 32). FSW's FAM, and RATTLE's inverse FAM after it, say what the nozzles
// blow by FSW's FAM model; the PMCs may blow k times that (FSW's own simulator's blower: k = 1.28, the
// x 1.25 of gnc/pmc/src/pmc_sim.cc and its leak areas; measured per PMC 1.249 and 1.316). With forces alone
// k is not separable from the parameters: v_dot = k F / m and omega_dot = k I^-1 tau, so the EKF learns
// theta_fam = theta / k, which is also what the planners fly with (their commands are in the FAM's units).
//
// The robot's own mass is known (FSW's configuration, mob/inertia): while the robot is that robot (from
// the start until the first model change, e.g. a grasp), k = m0 / m_fam. At the first model change k is
// frozen at its value from `lookback` before the detection (the detection lags the change by the test's
// window), and the robot's parameters are k theta_fam from then on. One scale for force and torque: the
// blower scales each nozzle's thrust, so both (iss_fsw_sim: force 1.281, inertias 1.276-1.280). Without a
// known mass (phase kWaiting at the change) there is no calibration: k = 1, relative to the FAM's model.
// ROS-free, no heap after construction.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "rattle_core/rigid_body_model.h"

namespace rattle_estimator {

enum class CalibrationPhase : std::uint8_t {
  kOff = 0,          // not asked for: k = 1 (the estimate is relative to the FAM's thrust model)
  kWaiting = 1,      // asked for, no known mass yet
  kCalibrating = 2,  // k = m0 / m_fam, the robot's mass m0
  kCalibrated = 3,   // k frozen at the first model change; theta = k theta_fam
  kUncalibrated = 4  // a model change came before a known mass: k = 1, relative to the FAM's model
};
const char* CalibrationPhaseName(CalibrationPhase phase);

class ThrustCalibration {
 public:
  // enabled: the robot starts as FSW's configuration knows it (mob/inertia's mass); known_mass_sigma:
  // that mass's relative standard deviation; lookback [s] (history kept for measurements up to 125 Hz).
  ThrustCalibration(bool enabled, double known_mass_sigma, double lookback);

  // mob/inertia's mass [kg]: the first one is the robot's (FSW's configuration at the start), later ones are
  // ignored (false, ignored, for a non-finite or non-positive one).
  bool SetKnownMass(double mass);
  // After each EKF update at t with the EKF's (FAM-relative) theta and covariance (a non-finite one or a
  // non-positive mass is ignored: the last result stays).
  void Update(double t, const rattle::Theta& theta_fam, const Eigen::Matrix4d& covariance_fam);
  // A model change detected at t: freezes k (or gives up the calibration).
  void OnModelChange(double t);

  CalibrationPhase phase() const { return phase_; }
  double known_mass() const { return known_mass_; }
  double scale() const { return k_; }
  double scale_sigma() const { return std::sqrt(var_k_); }
  // The robot's parameters and their covariance (first order), from the last Update.
  const rattle::Theta& theta() const { return theta_; }
  const Eigen::Matrix4d& covariance() const { return covariance_; }

 private:
  struct Sample {
    double t, k, var_k;
  };
  bool calibrating() const { return phase_ == CalibrationPhase::kCalibrating; }

  CalibrationPhase phase_;
  double known_mass_sigma_;
  double lookback_;
  double known_mass_ = 0.0;
  double k_ = 1.0, var_k_ = 0.0;
  rattle::Theta theta_ = rattle::Theta::Zero();
  Eigen::Matrix4d covariance_ = Eigen::Matrix4d::Zero();
  std::vector<Sample> history_;  // ring of (t, k, var k) while calibrating
  std::size_t next_ = 0, count_ = 0;
};

}  // namespace rattle_estimator
