#pragma once
// ROS-free core of astrobee_sim_lite: integrates the true 6-DOF dynamics (paper eq. 4) with RK4 under
// the wrench the actuator produces -- Astrobee's PMC nozzles (actuator: fam, commanded through
// hw/pmc/command) or an ideal per-axis clamp (actuator: ideal, commanded with a body wrench) -- plus a
// bounded random disturbance and air drag, runs the scenario's events, and produces navigation
// measurements with Astrobee-like errors (white noise, a slowly varying bias, latency, drops).

#include <cstdint>
#include <random>
#include <vector>

#include "astrobee_sim_lite/pmc_model.h"
#include "rattle_core/ellipsoid.h"
#include "rattle_core/rigid_body_model.h"
#include "rattle_core/scenario.h"

namespace astrobee_sim_lite {

using rattle::Input;
using rattle::State;

// What happened to a command handed to the simulator.
enum class CommandResult {
  kAccepted,       // applied as commanded
  kSaturated,      // at least one axis clamped to the FAM limit
  kNonFinite,      // NaN or Inf: ignored, the wrench is zeroed
  kWrongActuator,  // a wrench for the FAM actuator or a PMC command for the ideal one: ignored
};

// Counters reported on `diagnostics`.
struct SimCounters {
  std::uint64_t steps = 0;
  std::uint64_t commands = 0;
  std::uint64_t rejected_nonfinite = 0;
  std::uint64_t saturated = 0;
  std::uint64_t watchdog_trips = 0;
  std::uint64_t events_applied = 0;
  std::uint64_t state_faults = 0;    // non-finite state after a step (restored from the previous one)
  std::uint64_t wrong_actuator = 0;  // commands for the other actuator
  std::uint64_t nav_dropped = 0;     // gnc/ekf measurements dropped by the nav error model
};

// A navigation measurement in Astrobee's conventions (EkfState): world position and velocity,
// world <- body attitude, body rates and body linear acceleration.
struct NavMeasurement {
  double t = 0.0;  // time of the state described (and the stamp): now - nav.latency
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector4d orientation = Eigen::Vector4d(0, 0, 0, 1);
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
};

// An IMU sample: specific force (= inertial acceleration in free fall) and rate, body frame.
struct ImuSample {
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
};

class Simulator {
 public:
  // Starts at the scenario's start pose, at rest, at t = 0; events at t = 0 are applied at once.
  explicit Simulator(const rattle::Scenario& scenario);

  // Hands over a commanded body wrench [F; tau] received at the current sim time (actuator: ideal).
  CommandResult SetCommand(const Input& wrench);
  // Hands over a PMC command received at the current sim time (actuator: fam).
  CommandResult SetPmcCommand(const PmcCommand& command);

  // Advances one internal step of 1 / sim.rate seconds. Returns true when the obstacle set changed.
  bool Step();

  // The navigation measurement due now (errors from the scenario's noise and nav blocks); false when the
  // nav model drops it. Call once per publish tick.
  bool MeasureNav(NavMeasurement* m);
  // Standard deviations of the nav errors (white + bias): position, velocity, attitude, rate.
  Eigen::Vector4d NavSigma() const;
  ImuSample MeasureImu();

  double time() const { return t_; }
  double dt() const { return dt_; }
  const State& state() const { return x_; }
  const rattle::InertialParams& params() const { return params_; }
  const Input& applied_wrench() const { return applied_; }
  bool fam_actuator() const { return rattle::FliesThroughFam(scenario_.actuator); }
  const PmcActuator& pmc() const { return pmc_; }
  const Input& disturbance() const { return disturbance_; }
  const rattle::BodyAcceleration& body_acceleration() const { return accel_; }
  const std::vector<rattle::Ellipsoid>& obstacles() const { return obstacles_; }  // the truth
  // The obstacles as the robot knows them (rattle/obstacles): the module's own where they are, a perceived
  // one (Ellipsoid::perceived) where the robot's navigation frame puts it, its centre plus gnc/ekf's
  // position bias at its last detection. The robot re-detects perceived obstacles whenever the bias has
  // moved kRedetectShift since (a new revision), so what it was told stays within that of where it would
  // see them now (plus one navigation step's bias increment).
  std::vector<rattle::Ellipsoid> ReportedObstacles() const;
  static constexpr double kRedetectShift = 0.005;  // [m]
  // Changes with every change of the set and every re-detection.
  std::uint32_t obstacle_revision() const { return obstacle_revision_; }
  const SimCounters& counters() const { return counters_; }
  const Eigen::Vector3d& position_bias() const { return position_bias_; }  // gnc/ekf's, now
  const rattle::Scenario& scenario() const { return scenario_; }

 private:
  // Applies every event due at the current time; returns true when the obstacle set changed.
  bool ApplyDueEvents();
  Input SampleDisturbance();
  void RecordHistory();

  rattle::Scenario scenario_;
  double dt_;
  double t_ = 0.0;
  std::uint64_t step_index_ = 0;
  State x_;
  rattle::InertialParams params_;
  PmcActuator pmc_;
  Input commanded_ = Input::Zero();
  Input applied_ = Input::Zero();
  Input disturbance_ = Input::Zero();
  rattle::BodyAcceleration accel_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double last_command_time_ = -1.0;
  bool watchdog_tripped_ = false;
  std::vector<rattle::Ellipsoid> obstacles_;
  std::uint32_t obstacle_revision_ = 0;
  Eigen::Vector3d detected_bias_ = Eigen::Vector3d::Zero();  // position bias at the last detection
  std::size_t next_event_ = 0;
  SimCounters counters_;
  std::mt19937_64 process_rng_;
  std::mt19937_64 measurement_rng_;
  std::mt19937_64 nav_rng_;
  // Nav error model: bias state and a ring of past states (latency), one slot per step.
  Eigen::Vector3d position_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_bias_ = Eigen::Vector3d::Zero();
  double bias_time_ = 0.0;
  struct Snapshot {
    double t = 0.0;
    State x;
    Eigen::Vector3d accel;
  };
  std::vector<Snapshot> history_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{-1.0, 1.0};
};

}  // namespace astrobee_sim_lite
